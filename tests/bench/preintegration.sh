#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Pre-integration against point sampling at equal samples (issue 15, item 4): the HYCOM-size
# synthetic scene (391 x 463 x 40, 0-5000 m, examples/synthetic-hycom) at 320x180, three
# transfer functions (the default 0-1:0.02, the warm pool 0.9-1:1 and two bands
# 0.55-0.6:0.6,0.85-0.9:0.6), adaptive sampling at sf 0.5 to 8: PSNR against ocast-reference (the
# volume alone), samples per ray and frame time with --preintegrate off and on, in one run.
# Not part of CI (about four minutes here); its last results are committed.
#   tests/bench/preintegration.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/preintegration.md)
source "$(dirname "$0")/lib.sh" "$@"
make -s -C "$here/examples/synthetic-hycom" OUT="$work/hycom" DEPTH=5000 BIN="$T" RBIN="$R" "$work/hycom/scene.json" > /dev/null 2>&1
S=$work/hycom/scene.json
view=(--width 320 --height 180 --no-legend --camera 112,14,2500,0,45)
rows=()
for tf in "0-1:0.02" "0.9-1:1" "0.55-0.6:0.6,0.85-0.9:0.6"; do
  "$R/ocast-reference" "$S" "${view[@]}" --opacity "$tf" --out "$work/ref.png" 2> /dev/null
  for sf in 0.5 1 2 4 8; do
    row="| \`$tf\` | $sf"
    for pre in off on; do
      "$R/ocast-render" "$S" "${view[@]}" --terrain off --globe off --opacity "$tf" --sf "$sf" --preintegrate $pre --frames 3 \
        --stats-json "$work/s.json" --out "$work/g.png" 2> /dev/null
      "$T/ocast-compare" "$work/g.png" "$work/ref.png" --json-out "$work/c.json" > /dev/null
      row+=" | $(stat "$work/c.json" "round(d['psnr'], 2)") | $(stat "$work/s.json" "round(d['samples_per_ray']['mean'], 1)") | $(stat "$work/s.json" "round(d['frame_ms'], 1)")"
    done
    rows+=("$row |")
  done
done
table=$(printf '%s\n' "| transfer function | sf | point: PSNR (dB) | samples/ray | ms | pre-integrated: PSNR (dB) | samples/ray | ms |" "|---|---:|---:|---:|---:|---:|---:|---:|" "${rows[@]}")
echo "$table"
write_doc preintegration "Pre-integration against point sampling" "$(stat "$work/s.json" "d['gl']")" \
  "The synthetic HYCOM-size scene (391 x 463 x 40 levels, 0-5000 m) at 320x180, camera 112,14,2500,0,45, the volume alone against \`ocast-reference\` (\`ocast-compare\`), adaptive sampling; frame time the median of 3 frames." \
  "$table"
