#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Accuracy against samples on data we did not make: seven scenes (NOAA's Levitus climatology and
# monthly World Ocean Atlas, January; one with ETOPO5; Natural Earth land), across the
# antimeridian, over the North Pole and all the way round Antarctica, under four transfer
# functions (the default and three intervals), through both proxies, drawn at sf 1, 2, 4 and 8
# (the volume alone, 320x180) and compared with ocast-reference at 256 sub-steps (at 64, Fiji
# under 0.5-0.8:0.3 is 65.95 dB from 256, and the renderer at sf 16 and 64 was 71.0 and 71.8 dB
# from 256, 66.1 from 64: the table measured the reference). The per-sample
# cost is ocast-bench's (docs/bench/summary.md); samples per ray are this table's cost. This is
# the sweep that found the ray caster's misses at edges (docs/where-methods-fail.md) and what the
# default sf 4 buys over sf 1 and 2 on real data. For the interval functions, the reference
# against itself with the function's edges moved by 1e-4 of the value range: the PSNR a change in
# the fourth decimal of V makes, to read the renderer's against. Not part of CI (about 20 minutes here); its
# last results are committed.
#   tests/bench/real-data.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/real-data.md)
source "$(dirname "$0")/lib.sh" "$@"
sfs=(1 2 4 8)
substeps=256
tfs=(default 0.9-1:1 0.5-0.8:0.3 0-0.3:0.5)
rows=()
# name data variable region depth land [camera]; "etopo5" as data: Levitus with ETOPO5 (levitus.mk).
for scene in "${real_scenes[@]}"; do  # lib.sh's
  read -r name src var region depth land camera <<< "$scene"
  v=$work/$name
  echo "$name ..." >&2
  make_scene "$v" "$src" "$var" "$region" "$depth" "$land"
  data=Levitus
  [ "$src" = etopo5 ] && data="Levitus, ETOPO5"
  [ "$src" = "$A" ] && data="World Ocean Atlas, January"
  for tf in "${tfs[@]}"; do
    view=(--width 320 --height 180 --no-legend)
    [ "$camera" = - ] || view+=(--camera "$camera")
    [ "$tf" = default ] || view+=(--opacity "$tf")
    "$R/ocast-reference" "$v/scene.json" "${view[@]}" --substeps "$substeps" --out "$v/ref.png" 2> /dev/null
    # The reference's own conditioning under an interval function: the same with its inner edges
    # 1e-4 of the value range higher. Where the renderer's PSNR passes this, what is left lies on
    # rays that run along an edge's isovalue, within float rounding of it.
    floor=-
    if [ "$tf" != default ]; then
      moved=$(python3 -c "import re, sys; print(re.sub(r'[0-9.]+', lambda m: m[0] if float(m[0]) in (0, 1) else f'{float(m[0]) + 1e-4:g}', sys.argv[1].split(':')[0]) + ':' + sys.argv[1].split(':')[1])" "$tf")
      "$R/ocast-reference" "$v/scene.json" "${view[@]/#$tf/$moved}" --substeps "$substeps" --out "$v/moved.png" 2> /dev/null
      "$T/ocast-compare" "$v/moved.png" "$v/ref.png" --json-out "$v/c.json" > /dev/null
      floor=$(stat "$v/c.json" "'inf' if d['psnr'] > 900 else round(d['psnr'], 2)")
    fi
    for proxy in minimal shell; do
      row="| $name | $data, $var, $region, 0-$depth m | $tf | $proxy | $floor |"
      for sf in "${sfs[@]}"; do
        "$R/ocast-render" "$v/scene.json" "${view[@]}" --proxy "$proxy" --terrain off --globe off --sf "$sf" \
          --stats-json "$v/s.json" --out "$v/a.png" 2> /dev/null
        "$T/ocast-compare" "$v/a.png" "$v/ref.png" --json-out "$v/c.json" > /dev/null
        row+=" $(stat "$v/c.json" "'inf' if d['psnr'] > 900 else round(d['psnr'], 2)") / $(stat "$v/s.json" "round(d['samples_per_ray']['mean'], 1)") |"
        echo "$name $tf $proxy sf $sf $(stat "$v/c.json" "d['psnr']") $(stat "$v/s.json" "d['samples_per_ray']['mean']") $floor" >> "$work/all.txt"
      done
      rows+=("$row")
    done
  done
done
# The lowest and the median PSNR at each sf over the images that differ from the reference at
# some sf (those the same at every sf draw nothing: the function hides all the scene's values),
# and how many of the interval functions' fall short of the reference's own change with its
# edges moved (the column above).
summary=$(python3 - "$work/all.txt" "${sfs[@]}" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]  # name tf proxy sf SF psnr samples floor
same = {tuple(r[:3]) for r in rows if float(r[5]) > 900} - {tuple(r[:3]) for r in rows if float(r[5]) <= 900}
print("| sf | lowest PSNR (dB) | median PSNR (dB) | images under 50 dB | interval functions' images under the moved reference's PSNR | samples per ray, median |")
print("|---|---:|---:|---:|---:|---:|")
for sf in sys.argv[2:]:
    at = [r for r in rows if r[4] == sf and tuple(r[:3]) not in same]
    p = [float(r[5]) for r in at]
    edged = [r for r in at if r[7] not in ("-", "inf")]
    short = sum(float(r[5]) < float(r[7]) for r in edged)
    print(f"| {sf} | {min(p):.2f} | {statistics.median(p):.2f} | {sum(x < 50 for x in p)} of {len(p)} | {short} of {len(edged)} | {statistics.median(float(r[6]) for r in at):.1f} |")
PY
)
header="| scene | data, variable, region, depths | transfer function | proxy | reference, edges +1e-4 (dB) |"
rule="|---|---|---|---|---:|"
for sf in "${sfs[@]}"; do header+=" sf $sf: dB / samples per ray |"; rule+="---:|"; done
table=$(printf '%s\n' "$summary" "" "$header" "$rule" "${rows[@]}")
echo "$table"
write_doc real-data "Accuracy against samples on real data" "$(stat "$v/s.json" "d['gl']")" \
  "PSNR of \`ocast-render\` (adaptive sampling at each sf, the volume alone: \`--terrain off --globe off\`, 320x180) against \`ocast-reference\` at $substeps sub-steps, and the mean samples per ray. Scenes from \`ocast-pack\`, \`ocast-depthid\`, \`ocast-proxy\` (Natural Earth land, default coast margin) and \`ocast-manifest\`; the ETOPO5 one from \`examples/levitus.mk\`. The Arctic seen from over the pole (\`--camera 0,90,3000,0,0\`), Antarctica from 1500 km at pitch 45 (\`--camera 60,-65,1500,0,45\`), the others from the default camera. inf: the same image as the reference (the Arctic under 0.9-1:1 and Antarctica under the two lower bands draw nothing: the function hides every value there); the summary leaves those out. The moved reference: \`ocast-reference\` with the interval function's inner edges 1e-4 higher (0.9-1:1 as 0.9001-1:1), against the reference: where the renderer passes it, its error is less than what a change in V's fourth decimal makes (rays that run along an edge's isovalue, where float32 against double decides a pixel)." \
  "$table"
