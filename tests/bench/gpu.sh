#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The renderer on a real GPU (issue 15, item 7), prepared to run whenever one is lent: on a
# machine with the project's packages (tools/install-deps.sh) and a build, through EGL's device
# platform (ocast-render picks the first non-software EGL device; render-stats name it).
#  1. The paper's DataSet2 shape (the South China Sea HYCOM grid, 391 x 463 x 40 levels,
#     examples/synthetic-hycom at 0-5000 m) at 1920x1080, adaptive sampling at sf 1, 2, 4, 8, 10,
#     16 and 20 (the paper's Fig 14: 35.4 FPS at sf 20 on an RTX 2060) and a uniform step of half
#     the smallest layer interval: median frame time of 20 frames, FPS, samples per ray.
#  2. The warm-pool transfer function (0.9-1:1, the skipping program) at sf 20.
#  3. VTK's GPU ray caster side by side at 1920x1080 (ocast-bench --peer-only), when python3-vtk9
#     and xvfb-run are there.
#  4. A 2400 x 2400 x 20 volume (ocast-synth) at 1920x1080: level of detail, texture bytes, the
#     GPU memory the renderer holds, time.
#  5. With OCAST_GPU_SWEEP=1, tests/bench/size-sweep.sh (1 M to 594 M cells at 1280x720, about
#     8 minutes on 2 cores, most of it packing the 4500 x 3298 x 40 volume; SIZES picks sizes).
# Refuses to time a software renderer (llvmpipe) unless OCAST_GPU_ALLOW_SOFTWARE=1 (for trying the
# script itself; then pass small FRAMES). Writes OUT/gpu.md and prints it.
#   tests/bench/gpu.sh [BUILD_DIR] [OUT] [FRAMES]     (defaults: build, gpu-bench, 20)
# On a machine without the preprocessing libraries, OCAST_GPU_BUNDLE=DIR takes the scenes and a
# stripped ocast-render from DIR (tests/bench/gpu-bundle.sh makes it) and BUILD_DIR is not read
# (pass -); steps 3 and 5 need the build and are left out. OCAST_GPU_SIZE=WxH draws at another
# size than 1920x1080.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bundle=${OCAST_GPU_BUNDLE:-}
[ -n "$bundle" ] && bundle=$(cd "$bundle" && pwd)
if [ -n "$bundle" ]; then build=$bundle; else build=$(cd "${1:-$here/build}" && pwd); fi
out=${2:-gpu-bench}
frames=${3:-20}
mkdir -p "$out"
out=$(cd "$out" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
T=$build/tools R=$build/renderer
if [ -n "$bundle" ]; then
  R=$bundle/bin
  export LD_LIBRARY_PATH=$bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
fi
size=${OCAST_GPU_SIZE:-1920x1080}  # WxH (cli.gpu_script checks the script at a small size)
W=${size%x*} H=${size#*x}
stat() { python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print($2)" "$1"; }
command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$out/gpu.txt" || echo "no nvidia-smi" > "$out/gpu.txt"
if [ -n "$bundle" ]; then
  S=$bundle/scenes/hycom/scene.json
else
  make -s -C "$here/examples/synthetic-hycom" OUT="$work/hycom" DEPTH=5000 BIN="$T" RBIN="$R" "$work/hycom/scene.json" > /dev/null 2>&1
  S=$work/hycom/scene.json
fi
"$R/ocast-render" "$S" --width 64 --height 36 --frames 1 --stats-json "$work/probe.json" --out "$work/probe.png" 2> /dev/null
gl=$(stat "$work/probe.json" "d['gl']") platform=$(stat "$work/probe.json" "d['platform']")
if [[ "$gl" == *llvmpipe* || "$gl" == *softpipe* || "$gl" == *SwiftShader* ]] && [ "${OCAST_GPU_ALLOW_SOFTWARE:-0}" != 1 ]; then
  echo "tests/bench/gpu.sh: the GL renderer is software ($gl, $platform): no GPU to time (OCAST_GPU_ALLOW_SOFTWARE=1 to try anyway)" >&2
  exit 2
fi
rows=()
run() {  # run LABEL ARGS...: one configuration at W x H, median of $frames frames
  local label=$1
  shift
  "$R/ocast-render" "$S" --width $W --height $H --frames "$frames" "$@" --stats-json "$work/s.json" --out "$work/s.png" 2> /dev/null
  local ms
  ms=$(stat "$work/s.json" "d['frame_ms']")
  rows+=("| $label | $(printf %.2f "$ms") | $(python3 -c "print(f'{1000 / $ms:.1f}')") | $(stat "$work/s.json" "round(d['samples_per_ray']['mean'], 1)") |")
}
for sf in 1 2 4 8 10 16 20; do run "adaptive sf $sf" --sf "$sf"; done
run "uniform, half the smallest interval" --sampling uniform --sf 2
run "warm pool 0.9-1:1, sf 20" --sf 20 --opacity 0.9-1:1
peer="(not run: python3-vtk9 or xvfb-run missing, or OCAST_GPU_BUNDLE)"
if [ -z "$bundle" ] && /usr/bin/python3 -c "import vtk" 2> /dev/null && command -v xvfb-run > /dev/null; then
  "$R/ocast-bench" --peer-only "$S" --peer ${W}x$H --frames "$frames" --out "$work/peer" > /dev/null 2>&1 && peer=$(cat "$work/peer/peer.md") || peer="(ocast-bench --peer-only failed)"
fi
if [ -n "$bundle" ]; then
  big=$bundle/scenes/big/scene.json
else
  mkdir -p "$work/big" && touch "$work/big/.dir"
  "$T/ocast-synth" --kind hycom --size 2400x2400x20 --out "$work/big/hycom.nc" > /dev/null
  make -s -C "$here/examples/synthetic-hycom" OUT="$work/big" DEPTH=100 BIN="$T" RBIN="$R" "$work/big/scene.json" > /dev/null 2>&1
  big=$work/big/scene.json
fi
"$R/ocast-render" "$big" --width $W --height $H --frames "$frames" --stats-json "$work/big.json" --out "$work/big.png" 2> /dev/null
sweep="(not run: OCAST_GPU_SWEEP=1 runs it, not with OCAST_GPU_BUNDLE)"
[ "${OCAST_GPU_SWEEP:-0}" = 1 ] && [ -z "$bundle" ] && sweep=$(bash "$here/tests/bench/size-sweep.sh" "$build" 2> /dev/null)
{
  echo "# ocast-render on a GPU at ${W}x$H: last results"
  echo
  echo "Written by \`tests/bench/gpu.sh\` on $(date -u +%Y-%m-%d) at commit $(git -C "$here" rev-parse --short HEAD 2> /dev/null || echo unknown)."
  echo "GL: $gl ($platform); GPU: $(cat "$out/gpu.txt"). Median of $frames frames per row."
  echo
  echo "DataSet2 shape (391 x 463 x 40 levels, 0-5000 m, minimal proxy, DEM, terrain and globe); the paper: 35.4 FPS at sf 20 on an RTX 2060."
  echo
  echo "| configuration | ms per frame | FPS | samples per ray |"
  echo "|---|---:|---:|---:|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "VTK side by side:"
  echo
  echo "$peer"
  echo
  echo "2400 x 2400 x 20 volume: level of detail $(stat "$work/big.json" "d['volume_texture']['lod']"), texture $(stat "$work/big.json" "round(d['volume_texture']['bytes'] / 2**20, 1)") MiB, GPU memory held $(stat "$work/big.json" "round(d['gpu_bytes']['total'] / 2**20, 1)") MiB, $(stat "$work/big.json" "round(d['frame_ms'], 1)") ms per frame."
  echo
  echo "Size sweep (1280x720):"
  echo
  echo "$sweep"
} > "$out/gpu.md"
cat "$out/gpu.md"
