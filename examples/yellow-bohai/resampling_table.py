#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Markdown table of how ocast-pack resampled curvilinear (ROMS) variables, with the error
# estimate from each descriptor and the volume-weighted statistics.
#   resampling_table.py T.png.json S.png.json T.stats.json S.stats.json
import json
import sys

packs, stats = sys.argv[1:3], sys.argv[3:5]
print("| variable | native grid | regular grid | resolution | levels | midpoint error p99 | max | weighted mean | cells |")
print("|---|---|---|---|---|---|---|---|---|")
for p, s in zip(packs, stats):
    d, st = json.load(open(p)), json.load(open(s))
    r, g, e = d["resampling"], d["grid"], d["resampling"]["error_estimate"]
    n = r["native"]
    print(f"| {d['variable']['name']} ({d['variable']['units'] or '-'}) | {n['nx']} x {n['ny']} x {n['nz']} ({n['vertical_coordinate']}) | "
          f"{g['lon']['count']} x {g['lat']['count']} x {len(g['depths_m'])} | {r['resolution_deg']} deg | "
          f"{g['depths_m'][0]}..{g['depths_m'][-1]} m | {e['p99']:.3g} | {e['max']:.3g} | {st['mean']:.3f} | {st['count']} |")
print()
print(f"Levels: {json.load(open(packs[0]))['resampling']['levels_rule']}.")
print(f"Statistics: {json.load(open(stats[0]))['weighting']}.")
