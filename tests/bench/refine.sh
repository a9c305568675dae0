#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# What the change-rate refinement (--refine on, the default: the step halves, down to a quarter,
# while V changes by more than 0.02 between samples; the paper's "data change rate") buys against
# a finer sf at the same samples per ray. Real data we did not make (NOAA's Levitus climatology,
# the monthly World Ocean Atlas's January, ETOPO5, Natural Earth land: five of real-data.sh's
# scenes, across the antimeridian and round Antarctica) and, for contrast, the synthetic
# 40-layer HYCOM-grid scene built as the benchmark builds hycom40 (ocast-synth through
# examples/synthetic-hycom at 0-5000 m, its three views). Each image drawn with refinement on
# and off at sf 0.25 to 8 (the volume alone, the minimal proxy, 320x180) against
# ocast-reference at 256 sub-steps; then at each sample count the "on" sweep took, the PSNR the
# "off" sweep gives there (interpolated in log samples): positive where a finer sf without
# refinement draws closer for the same samples.
# Not part of CI (about 15 minutes here alone); its last results are committed.
#   tests/bench/refine.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/refine.md)
source "$(dirname "$0")/lib.sh" "$@"
sfs=(0.25 0.5 1 2 4 8)
substeps=256
# name data variable region depth land camera(- for the default) transfer functions (the
# manifest's first variable is drawn: VAR for the real ones, water_temp for the synthetic);
# "etopo5": Levitus with ETOPO5 (levitus.mk); "synthetic": the benchmark's HYCOM-grid scene.
scenes=("fiji $L TEMP 175,-25,-175,-10 3000 $NE - default,0.5-0.8:0.3,0-0.3:0.5"
        "south-indian $L TEMP 20,-60,120,0 5000 $NE - default,0.5-0.8:0.3,0-0.3:0.5"
        "north-atlantic-etopo5 etopo5 TEMP -80,0,0,60 5000 $NE - default,0.5-0.8:0.3,0-0.3:0.5"
        "arabian $A TEMP 45,-5,80,28 1000 $NE110 - default,0.5-0.8:0.3,0-0.3:0.5"
        "antarctica $L SALT -180,-90,180,-50 2000 $NE110 60,-65,1500,0,45 default,0.9-1:1"
        "synthetic-top synthetic water_temp 98.8,-9,130,28 5000 - 114.4,9.5,6499.630578671909,20,0 default"
        "synthetic-oblique synthetic water_temp 98.8,-9,130,28 5000 - 114.4,9.5,6499.630578671909,20,45 default"
        "synthetic-grazing synthetic water_temp 98.8,-9,130,28 5000 - 114.4,9.5,6499.630578671909,20,80 default")
for scene in "${scenes[@]}"; do
  read -r name src var region depth land camera tfs <<< "$scene"
  v=$work/$name
  echo "$name ..." >&2
  [ "$src" = synthetic ] && v=$work/synthetic
  make_scene "$v" "$src" "$var" "$region" "$depth" "$land"
  for tf in ${tfs//,/ }; do
    view=(--width 320 --height 180 --no-legend)
    [ "$camera" = - ] || view+=(--camera "$camera")
    [ "$tf" = default ] || view+=(--opacity "$tf")
    "$R/ocast-reference" "$v/scene.json" "${view[@]}" --substeps "$substeps" --out "$v/ref.png" 2> /dev/null
    for refine in on off; do
      for sf in "${sfs[@]}"; do
        psnr_point "$v" "$name $tf $refine $sf" "${view[@]}" --sf "$sf" --refine "$refine"
      done
    done
  done
done
table=$(python3 - "$work/all.txt" "${sfs[@]}" <<'PY'
import math, statistics, sys
rows = [line.split() for line in open(sys.argv[1])]  # name tf refine sf psnr samples
sfs = sys.argv[2:]
images = list(dict.fromkeys((r[0], r[1]) for r in rows))
def curve(image, refine):
    return {r[3]: (float(r[5]), float(r[4])) for r in rows if (r[0], r[1]) == image and r[2] == refine}
def off_at(off, n):  # the off sweep's PSNR at n samples per ray, linear in log samples; None outside it
    pts = sorted(off.values())
    for (n0, d0), (n1, d1) in zip(pts, pts[1:]):
        if n0 <= n <= n1 and n1 > n0:
            return d0 + (d1 - d0) * (math.log(n) - math.log(n0)) / (math.log(n1) - math.log(n0))
    return None
gains = {sf: {"real": [], "synthetic": []} for sf in sfs}
lines = []
for image in images:
    on, off = curve(image, "on"), curve(image, "off")
    if all(d > 900 for _, d in on.values()): continue  # the function hides every value: the reference's image
    kind = "synthetic" if image[0].startswith("synthetic") else "real"
    cells = []
    for sf in sfs:
        n, d = on[sf]
        o = off_at(off, n)
        if o is not None and d < 900 and o < 900: gains[sf][kind].append(o - d)
        cells.append(f"{d:.2f} / {n:.1f} / {off[sf][1]:.2f} / {off[sf][0]:.1f} / {'-' if o is None else f'{o - d:+.2f}'}")
    lines.append(f"| {image[0]} | {image[1]} | " + " | ".join(cells) + " |")
def span(x): return f"{min(x):+.2f} to {max(x):+.2f}, median {statistics.median(x):+.2f} ({len(x)})" if x else "-"
print("| sf | real data: off's PSNR minus on's at on's samples (dB) | synthetic |")
print("|---|---|---|")
for sf in sfs: print(f"| {sf} | {span(gains[sf]['real'])} | {span(gains[sf]['synthetic'])} |")
print()
print("| image | transfer function | " + " | ".join(f"sf {sf}: on dB / samples, off dB / samples, off at on's samples" for sf in sfs) + " |")
print("|---|---|" + "---:|" * len(sfs))
print("\n".join(lines))
PY
)
echo "$table"
write_doc refine "The change-rate refinement against a finer sf" "$(stat "$v/s.json" "d['gl']")" \
  "PSNR of \`ocast-render\` (adaptive sampling, \`--refine on\` and \`off\` at each sf, the volume alone: \`--terrain off --globe off\`, the minimal proxy, 320x180) against \`ocast-reference\` at $substeps sub-steps, and the mean samples per ray. Real scenes as in \`real-data.sh\` (Antarctica from 1500 km at pitch 45); the synthetic one is \`examples/synthetic-hycom\` at 0-5000 m (40 layers: built as the benchmark's hycom40 is, from the same generator and region; its samples per ray within 0.5% of that scene's) from the benchmark's three cameras. The last figure in each cell: the PSNR the off sweep reaches at the samples per ray the on sweep took there, minus the on sweep's (log-interpolated; - outside the off sweep's range): positive where a finer sf without refinement draws closer to the reference for the same samples. Images the transfer function leaves empty (the reference's own) are left out." \
  "$table"
