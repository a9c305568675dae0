#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Adaptive sampling's layer interval, the paper's D_n against the root step's sqrt(D_n) * M
# (--layer-step paper / root), under the default transfer function: seven real scenes (Levitus,
# the monthly World Ocean Atlas, one with ETOPO5; Natural Earth land) through both proxies and
# the synthetic 40-layer HYCOM-size scene from above, at 45 and at 80 degrees, 320x180, the
# volume alone, against ocast-reference at 64 sub-steps, sf 0.5 to 4. For each image and sf: the
# PSNR and samples per ray of both, and the root step's PSNR minus the paper's at the root
# step's samples (log-interpolated along the paper's sweep; - outside it).
# Not part of CI (about 8 minutes here); its last results are committed.
#   tests/bench/layer-step.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/layer-step.md)
source "$(dirname "$0")/lib.sh" "$@"
sfs=(0.5 1 2 4)
synthetic=114.4,9.5,6499.630578671909,20
rows=()
for scene in "${real_scenes[@]}" "synthetic-top synthetic - - 5000 - $synthetic,0" "synthetic-45 synthetic - - 5000 - $synthetic,45" \
             "synthetic-80 synthetic - - 5000 - $synthetic,80"; do
  read -r name src var region depth land camera <<< "$scene"
  v=$work/$name
  echo "$name ..." >&2
  proxies=(minimal shell)
  if [ "$src" = synthetic ]; then
    v=$work/synthetic
    proxies=(minimal)
  fi
  make_scene "$v" "$src" "$var" "$region" "$depth" "$land"
  view=(--width 320 --height 180 --no-legend)
  [ "$camera" = - ] || view+=(--camera "$camera")
  "$R/ocast-reference" "$v/scene.json" "${view[@]}" --substeps 64 --out "$v/ref.png" 2> /dev/null
  for proxy in "${proxies[@]}"; do
    for step in paper root; do
      for sf in "${sfs[@]}"; do
        psnr_point "$v" "$name $proxy $step $sf" "${view[@]}" --proxy "$proxy" --sf "$sf" --layer-step "$step"
      done
    done
  done
done
table=$(python3 - "$work/all.txt" <<'PY'
import collections, math, sys
runs = collections.defaultdict(dict)  # (name, proxy, step) -> sf -> (samples, psnr)
for line in open(sys.argv[1]):
    name, proxy, step, sf, psnr, samples = line.split()
    runs[(name, proxy, step)][sf] = (float(samples), float(psnr))

def at(curve, x):  # the PSNR along a sweep at x samples per ray, log-interpolated; None outside
    c = sorted(curve.values())
    for (x0, y0), (x1, y1) in zip(c, c[1:]):
        if x0 <= x <= x1:
            return y0 + (y1 - y0) * math.log(x / x0) / math.log(x1 / x0)
    return None

sfs = sorted({sf for r in runs.values() for sf in r}, key=float)
print("| image | proxy | " + " | ".join(f"sf {sf}: paper dB / samples, root dB / samples, root - paper at equal samples (dB)" for sf in sfs) + " |")
print("|---|---|" + "---:|" * len(sfs))
for (name, proxy, step), paper in runs.items():
    if step != "paper":
        continue
    root = runs[(name, proxy, "root")]
    cells = []
    for sf in sfs:
        d = at(paper, root[sf][0])
        cells.append(f"{paper[sf][1]:.2f} / {paper[sf][0]:.1f}, {root[sf][1]:.2f} / {root[sf][0]:.1f}, " + (f"{root[sf][1] - d:+.2f}" if d is not None else "-"))
    print(f"| {name} | {proxy} | " + " | ".join(cells) + " |")
PY
)
echo "$table"
write_doc layer-step "The layer interval of the adaptive step, paper against root" "$(stat "$v/s.json" "d['gl']")" \
  "PSNR of \`ocast-render\` (adaptive sampling, the default transfer function 0-1:0.02, refinement on, the volume alone: \`--terrain off --globe off\`, 320x180) against \`ocast-reference\` at 64 sub-steps, and the mean samples per ray, with \`--layer-step paper\` (the step's D_n, formula 2) and \`--layer-step root\` (sqrt(D_n) times the mean of the intervals' square roots; the default under this function). Scenes as \`tests/bench/real-data.sh\` makes them (the Arctic from over the pole, Antarctica from 1500 km at pitch 45, the others from the default camera) and the synthetic scene of \`examples/synthetic-hycom\` (391 x 463 x 40 levels to 5000 m, the benchmark's three views). The last column of each sf: the root step's PSNR minus the paper's sweep's at the root step's samples per ray (log-interpolated; - where those lie outside the paper's sweep)." \
  "$table"
