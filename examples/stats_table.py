#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Markdown table of ocast-stats documents next to the paper's values (Li et al. 2023, HYCOM
# 0.08 degrees, South China Sea 0-300 m: temperature skewness -1.64 with L = 4.0, salinity
# -3.0 with L = 6.0).   stats_table.py T.stats.json S.stats.json
import json
import sys

PAPER = {0: (-1.64, 4.0), 1: (-3.0, 6.0)}
print("| variable | cells | mean | std | skewness | L (ours) | paper skewness | paper L |")
print("|---|---|---|---|---|---|---|---|")
for i, path in enumerate(sys.argv[1:]):
    d = json.load(open(path))
    ps, pl = PAPER.get(i, (float("nan"), float("nan")))
    print(f"| {d['variable']['name']} ({d['variable']['units']}) | {d['count']} | {d['mean']:.3f} | {d['std']:.3f} | "
          f"{d['skewness']:.3f} | {d['nonlinear']['L']:.2f} | {ps} | {pl} |")
