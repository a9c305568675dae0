#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Pre-integration against point sampling at equal samples (issue 15, item 4), adaptive sampling
# at sf 0.5 to 8, 320x180, the volume alone against ocast-reference: PSNR, samples per ray and
# frame time with --preintegrate off and on, in one run.
# - The HYCOM-size synthetic scene (391 x 463 x 40, 0-5000 m, examples/synthetic-hycom) under
#   three transfer functions: the default 0-1:0.02, the warm pool 0.9-1:1 and two bands
#   0.55-0.6:0.6,0.85-0.9:0.6.
# - lib.sh's seven scenes on data we did not make (Levitus, the monthly World Ocean Atlas,
#   ETOPO5, Natural Earth; across the antimeridian, over the pole, round Antarctica) under the
#   default function, and two of them under an interval function: Fiji under the band
#   0.5-0.8:0.3 and Antarctica under the warm pool (references at 256 sub-steps, as
#   real-data.sh's; 64 for the default function, whose 64 and 256 differ by 79.5 dB over the
#   North Atlantic with ETOPO5).
# Not part of CI (about eight minutes here); its last results are committed.
#   tests/bench/preintegration.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/preintegration.md)
source "$(dirname "$0")/lib.sh" "$@"
sfs=(0.5 1 2 4 8)

# compare_row SCENE LABEL ARGS...: for each sf, ocast-render SCENE with ARGS point-sampled and
# pre-integrated against $work/ref.png; prints one table row per sf and appends
# "LABEL SF POINT_DB POINT_MS PRE_DB PRE_MS" to the file $gains.
compare_row() {
  local scene=$1 label=$2
  shift 2
  for sf in "${sfs[@]}"; do
    local row="| $label | $sf" line="${label// /_} $sf"
    for pre in off on; do
      "$R/ocast-render" "$scene" "$@" --terrain off --globe off --sf "$sf" --preintegrate $pre --frames 3 \
        --stats-json "$work/s.json" --out "$work/g.png" 2> /dev/null
      "$T/ocast-compare" "$work/g.png" "$work/ref.png" --json-out "$work/c.json" > /dev/null
      row+=" | $(stat "$work/c.json" "round(d['psnr'], 2)") | $(stat "$work/s.json" "round(d['samples_per_ray']['mean'], 1)") | $(stat "$work/s.json" "round(d['frame_ms'], 1)")"
      line+=" $(stat "$work/c.json" "d['psnr']") $(stat "$work/s.json" "d['frame_ms']")"
    done
    echo "$row |"
    echo "$line" >> "$gains"
  done
}
columns="| point: PSNR (dB) | samples/ray | ms | pre-integrated: PSNR (dB) | samples/ray | ms |"
rules="---:|---:|---:|---:|---:|---:|---:|"

make -s -C "$here/examples/synthetic-hycom" OUT="$work/hycom" DEPTH=5000 BIN="$T" RBIN="$R" "$work/hycom/scene.json" > /dev/null 2>&1
S=$work/hycom/scene.json
view=(--width 320 --height 180 --no-legend --camera 112,14,2500,0,45)
synthetic=()
gains=/dev/null
for tf in "0-1:0.02" "0.9-1:1" "0.55-0.6:0.6,0.85-0.9:0.6"; do
  "$R/ocast-reference" "$S" "${view[@]}" --opacity "$tf" --out "$work/ref.png" 2> /dev/null
  mapfile -t -O "${#synthetic[@]}" synthetic < <(compare_row "$S" "\`$tf\`" "${view[@]}" --opacity "$tf")
done
synthetic_table=$(printf '%s\n' "| transfer function | sf $columns" "|---|$rules" "${synthetic[@]}")
echo "$synthetic_table"

real=()
for scene in "${real_scenes[@]}"; do
  read -r name src var region depth land camera <<< "$scene"
  echo "$name ..." >&2
  v=$work/$name
  make_scene "$v" "$src" "$var" "$region" "$depth" "$land"
  view=(--width 320 --height 180 --no-legend)
  [ "$camera" = - ] || view+=(--camera "$camera")
  tfs=(default)
  [ "$name" = fiji ] && tfs+=(0.5-0.8:0.3)
  [ "$name" = antarctica ] && tfs+=(0.9-1:1)
  for tf in "${tfs[@]}"; do
    opacity=()
    substeps=64
    gains=$work/gain.txt  # the summary is over the default function's rows
    [ "$tf" = default ] || { opacity=(--opacity "$tf"); substeps=256; gains=/dev/null; }
    "$R/ocast-reference" "$v/scene.json" "${view[@]}" "${opacity[@]}" --substeps $substeps --out "$work/ref.png" 2> /dev/null
    mapfile -t -O "${#real[@]}" real < <(compare_row "$v/scene.json" "$name $tf" "${view[@]}" "${opacity[@]}")
  done
done
summary=$(python3 - "$work/gain.txt" "${sfs[@]}" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]  # label sf point_db point_ms pre_db pre_ms
print("| sf | pre-integrated minus point (dB): lowest, median, highest | scenes ahead | frame time, pre-integrated / point: median |")
print("|---|---:|---:|---:|")
for sf in sys.argv[2:]:
    at = [r for r in rows if r[1] == sf]
    gain = [float(r[4]) - float(r[2]) for r in at]
    time = [float(r[5]) / float(r[3]) for r in at]
    print(f"| {sf} | {min(gain):+.2f}, {statistics.median(gain):+.2f}, {max(gain):+.2f} | {sum(g > 0 for g in gain)} of {len(gain)} | {statistics.median(time):.2f} |")
PY
)
real_table=$(printf '%s\n' "$summary" "" "| scene, transfer function | sf $columns" "|---|$rules" "${real[@]}")
echo "$real_table"
write_doc preintegration "Pre-integration against point sampling" "$(stat "$work/s.json" "d['gl']")" \
  "At 320x180, the volume alone against \`ocast-reference\` (\`ocast-compare\`), adaptive sampling (the default layer step); frame time the median of 3 frames, both columns from one run. Pre-integration takes the same samples as point sampling at each sf: a column's PSNR difference is at equal samples.

## The synthetic HYCOM-size scene

391 x 463 x 40 levels, 0-5000 m, camera 112,14,2500,0,45." \
  "$synthetic_table

## Data we did not make

\`tests/bench/lib.sh\`'s seven scenes (those of \`docs/bench/real-data.md\`): the summary is over their default-function rows (the reference at 64 sub-steps); the two interval rows' references are at 256.

$real_table"
