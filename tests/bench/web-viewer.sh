#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CesiumJS's voxel renderer (the web viewer, examples/web-viewer, in Debian's headless Chromium on
# SwiftShader) against ocast-render (EGL, Mesa llvmpipe) and ocast-reference on the South China
# Sea example (Levitus, ETOPO5, Natural Earth 10m), at ocast-render's default camera: the volume
# alone (globe and seabed off), PSNR against ocast-reference at 640x360, the footprint's
# intersection over union with ocast-render's, tile size, and frame time at 1280x720, for
# ocast-tiles --subdivide 1, 2 and 4 and Cesium's step size factor 0.5 to 2; the default
# transfer function and the warm pool. Not part of CI (5 to 23 minutes here: 22.5 on
# 2026-12-17, cause not found); its last results are committed, and with --docs the page as
# opened (globe, seabed, legend) as docs/web-viewer.png.
#   tests/bench/web-viewer.sh [BUILD_DIR] [--docs]
source "$(dirname "$0")/lib.sh" "$@"
W=$here/tests/web
make -s -C "$here/examples/south-china-sea" OUT="$work/scs" BIN="$T" RBIN="$R" "$work/scs/scene.json" > /dev/null 2>&1
S=$work/scs/scene.json
pid=""
trap '[ -z "$pid" ] || kill "$pid" 2> /dev/null; rm -rf "$work"' EXIT
serve() {
  [ -z "$pid" ] || kill "$pid" 2> /dev/null || true
  python3 "$here/examples/web-viewer/serve.py" "$1" --port 0 > "$work/serve.log" 2>&1 &
  pid=$!
  for _ in $(seq 50); do grep -q '^serve.py: http' "$work/serve.log" && break; sleep 0.1; done
  url=$(sed -n 's/^serve.py: \(http:[^?]*\).*/\1/p' "$work/serve.log")
}
psnr() { "$T/ocast-compare" "$1" "$2" --json-out "$work/cmp.json" > /dev/null && stat "$work/cmp.json" "round(d['psnr'], 2)"; }
rows=()
for tf in "0-1:0.02" "0.9-1:1"; do
  "$R/ocast-reference" "$S" --width 640 --height 360 --no-legend --opacity "$tf" --out "$work/ref.png" 2> /dev/null
  "$R/ocast-render" "$S" --width 640 --height 360 --terrain off --globe off --no-legend --opacity "$tf" --out "$work/render.png" 2> /dev/null
  "$R/ocast-render" "$S" --width 1280 --height 720 --terrain off --globe off --no-legend --opacity "$tf" --frames 5 \
    --stats-json "$work/rs.json" --out "$work/render-big.png" 2> /dev/null
  rows+=("| \`$tf\` | ocast-render (llvmpipe), adaptive sf 4 | - | - | $(psnr "$work/render.png" "$work/ref.png") | 1 | $(stat "$work/rs.json" "round(d['frame_ms'])") |")
  for case in 1:1 2:1 4:0.5 4:1 4:2; do
    k=${case%%:*} step=${case#*:}
    "$R/ocast-tiles" "$S" --out "$work/t$k" --subdivide "$k" --opacity "$tf" 2> /dev/null
    serve "$work/t$k"
    q="tiles=tiles/&globe=off&surface=off&legend=off&step=$step"
    node "$W/shot.js" "$url?$q" "$work/c.png" 640 360 > "$work/c.json"
    node "$W/shot.js" "$url?$q" "$work/c-big.png" 1280 720 5 > "$work/cb.json"
    python3 "$W/footprint.py" "$work/c.png" "$work/render.png" > "$work/fp.json"
    kib=$(( $(du -sk "$work/t$k/tiles" | cut -f1) ))
    rows+=("| \`$tf\` | CesiumJS 1.145 (SwiftShader), --subdivide $k, step $step | $(stat "$work/t$k/ocast-tiles.json" "'x'.join(str(v) for v in d['grid']['data_cells'])") | $kib | $(psnr "$work/c.png" "$work/ref.png") | $(stat "$work/fp.json" "d['iou']") | $(stat "$work/cb.json" "round(d['frame_ms'])") |")
  done
done
table=$(printf '%s\n' "| transfer function | renderer | voxels | tiles (KiB) | PSNR vs ocast-reference (dB) | footprint IoU vs ocast-render | 1280x720 ms |" "|---|---|---|---:|---:|---:|---:|" "${rows[@]}")
echo "$table"
write_doc web-viewer "CesiumJS voxels against ocast-render" "Chromium $(chromium --version 2>/dev/null | awk '{print $2}') with SwiftShader for CesiumJS, Mesa llvmpipe for ocast-render, on this machine's 2 cores" \
  "The South China Sea example at ocast-render's default camera, the volume alone. PSNR at 640x360 against \`ocast-reference\` (CPU, double); IoU of the volume's footprint on screen against ocast-render's; frame time the median of 5 frames at 1280x720 (CesiumJS: each frame finished by a one-pixel read). Cesium's step size factor scales its step (one voxel along the ray's shortest axis at 1)." "$table"
if [ "$docs" = --docs ]; then
  "$R/ocast-tiles" "$S" --out "$work/page" --subdivide 4 2> /dev/null
  serve "$work/page"
  node "$W/shot.js" "$url?tiles=tiles/" "$here/docs/web-viewer.png" 1280 720 > /dev/null
fi
