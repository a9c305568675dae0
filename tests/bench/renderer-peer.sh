#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The renderer against VTK's GPU ray caster and at sizes beyond one 3D texture, on this
# machine's GL, in one run:
#  1. ocast-bench --peer-only at 1280x720 on the HYCOM-size synthetic scene (391 x 463 x 40,
#     0-5000 m, examples/synthetic-hycom): ms per frame, us per covered pixel, ns per sample for
#     ocast-render (the volume alone, and with terrain and globe) and vtkGPUVolumeRayCastMapper.
#     The same comparison on real data: Levitus with ETOPO5 and Natural Earth 10m in the North
#     Atlantic (80W-0, 0-60N, 0-5000 m) through examples/levitus.mk.
#  2. The same scene with the warm-pool transfer function (0.9-1:1): samples and frame time.
#  3. A 2400 x 2400 x 20 volume (ocast-synth --kind hycom --size, 0-100 m) at 1280x720: the
#     level of detail it is drawn at, its texture bytes and frame time.
# Not part of CI (about six minutes here); its last results are committed.
#   tests/bench/renderer-peer.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/renderer-peer.md
#   and docs/bench/peer_accuracy_synthetic.png, peer_accuracy_levitus.png)
source "$(dirname "$0")/lib.sh" "$@"
make -s -C "$here/examples/synthetic-hycom" OUT="$work/hycom" DEPTH=5000 BIN="$build/tools" RBIN="$build/renderer" "$work/hycom/scene.json" > /dev/null
"$build/renderer/ocast-bench" --peer-only "$work/hycom/scene.json" --out "$work/peer" --frames 5 > /dev/null
printf 'HERE := %s\nREGION := -80,0,0,60\nDEPTH := 5000\ninclude %s\n' "$here/examples/south-china-sea" "$here/examples/levitus.mk" > "$work/natl.mk"
make -s -f "$work/natl.mk" OUT="$work/natl" BIN="$build/tools" RBIN="$build/renderer" "$work/natl/scene.json" > /dev/null 2>&1
"$build/renderer/ocast-bench" --peer-only "$work/natl/scene.json" --out "$work/peer-natl" --frames 5 > /dev/null
feature=()
for tf in "0-1:0.02" "0.9-1:1"; do
  "$build/renderer/ocast-render" "$work/hycom/scene.json" --terrain off --globe off --no-legend --opacity "$tf" --frames 5 \
    --stats-json "$work/tf.json" --out "$work/tf.png" 2> /dev/null
  feature+=("| \`$tf\` | $(stat "$work/tf.json" "round(d['frame_ms'], 1)") | $(stat "$work/tf.json" "round(d['samples_per_ray']['mean'], 1)") |")
done
mkdir -p "$work/big" && touch "$work/big/.dir"
"$build/tools/ocast-synth" --kind hycom --size 2400x2400x20 --out "$work/big/hycom.nc" > /dev/null
make -s -C "$here/examples/synthetic-hycom" OUT="$work/big" DEPTH=100 BIN="$build/tools" RBIN="$build/renderer" "$work/big/scene.json" > /dev/null
"$build/renderer/ocast-render" "$work/big/scene.json" --frames 3 --stats-json "$work/big.json" --out "$work/big.png" 2> "$work/big.err"
big="| 2400 x 2400 x 20 | $(stat "$work/big.json" "'x'.join(map(str, d['volume_texture']['size']))") | $(stat "$work/big.json" "d['volume_texture']['lod']") | $(stat "$work/big.json" "round(d['volume_texture']['bytes'] / 2**20, 1)") | $(stat "$work/big.json" "round(d['frame_ms'], 1)") |"
report=$(cat <<MD
# Renderer against VTK, feature skipping and a large volume

\`tests/bench/renderer-peer.sh\` on $(stat "$work/big.json" "d['gl']"), $(nproc) cores, $(date -u +%Y-%m-%d). The
HYCOM-size synthetic scene (391 x 463 x 40 levels, 0-5000 m, examples/synthetic-hycom) but where said.

$(sed -n '/^## Against/,$p' "$work/peer/peer.md")

Chart: peer_accuracy_synthetic.png (microseconds per covered pixel against PSNR, both sweeps).

## Transfer-function skipping (the same scene, volume alone, 1280x720, median of 5)

| transfer function | ms per frame | samples per ray |
|---|---|---|
$(printf '%s\n' "${feature[@]}")

## Beyond one 3D texture (1280x720, defaults, median of 3)

| volume | texture texels | level (f x f cells) | MiB | ms per frame |
|---|---|---|---|---|
$big

## Real data: Levitus, ETOPO5 and Natural Earth 10m, North Atlantic 80W-0, 0-60N, 0-5000 m

$(sed -n '/^## Against/,$p' "$work/peer-natl/peer.md" | sed 's/^#/##/')

Chart: peer_accuracy_levitus.png.
MD
)
echo "$report"
if [[ $docs == --docs ]]; then
  printf '%s\n' "$report" > "$here/docs/bench/renderer-peer.md"
  cp "$work/peer/6_peer_accuracy.png" "$here/docs/bench/peer_accuracy_synthetic.png"
  cp "$work/peer-natl/6_peer_accuracy.png" "$here/docs/bench/peer_accuracy_levitus.png"
fi
exit 0
