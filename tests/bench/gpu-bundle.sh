#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# What tests/bench/gpu.sh needs on a GPU machine that has none of the preprocessing libraries
# (netCDF, GDAL, CGAL: a CUDA image with no package registry), made here: the two scenes it
# draws (the 391 x 463 x 40 HYCOM-size scene at 0-5000 m, and the 2400 x 2400 x 20 volume with
# its temperature alone), ocast-render stripped with the shared libraries it needs beyond the C
# library and GL (GLFW, libepoxy, libpng and X11's client libraries), and Debian's GL loader
# packages (libglvnd's libEGL and libGL, to unpack there over the driver's). About 50 MB.
#   tests/bench/gpu-bundle.sh [BUILD_DIR] [OUT]     (defaults: build, .gpu; OCAST_GPU_GL=0: no GL packages)
# Then, on the GPU machine, in a copy of this checkout with OUT in it (this workplace's device
# tool: carry [".gpu"], the 64 MiB it allows hold the checkout and the bundle's 55 MB), one call:
#   for f in .gpu/gl/*.deb; do dpkg -x $f /; done; ldconfig;
#   export __EGL_VENDOR_LIBRARY_FILENAMES=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json;
#   OCAST_GPU_BUNDLE=.gpu bash tests/bench/gpu.sh - $OUT 20
# Checked here on llvmpipe (OCAST_GPU_ALLOW_SOFTWARE=1, FRAMES 1, from a clone without a build):
# the same samples per ray in every row as gpu.sh with the build, 51 s.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
out=${2:-$here/.gpu}
T=$build/tools R=$build/renderer
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -rf "$out" && mkdir -p "$out/bin" "$out/lib" "$out/gl" "$out/scenes"
out=$(cd "$out" && pwd)
# scene DIR DEPTH VARS: the example's files for VARS (temp, salt) into DIR with a manifest of those.
scene() {
  local dir=$1 depth=$2
  shift 2
  local files=(depth.png.json dem.png.json proxy.ply.json)
  for v in "$@"; do files+=("$v.png.json" "$v.stats.json"); done
  make -s -C "$here/examples/synthetic-hycom" OUT="$work/$(basename "$dir")" DEPTH="$depth" BIN="$T" RBIN="$R" \
    "${files[@]/#/$work/$(basename "$dir")/}" > /dev/null 2>&1
  mkdir -p "$dir"
  for f in "${files[@]}"; do
    cp "$work/$(basename "$dir")/$f" "$dir/"
    case $f in *.png.json | *.ply.json) cp "$work/$(basename "$dir")/${f%.json}" "$dir/" ;; esac
  done
  (cd "$dir" && "$T/ocast-manifest" "${files[@]}" --out scene.json > /dev/null 2>&1)
}
scene "$out/scenes/hycom" 5000 temp salt
mkdir -p "$work/big" && touch "$work/big/.dir"
"$T/ocast-synth" --kind hycom --size 2400x2400x20 --out "$work/big/hycom.nc" > /dev/null
scene "$out/scenes/big" 100 temp
strip -o "$out/bin/ocast-render" "$R/ocast-render"
ldd "$R/ocast-render" | awk '$3 ~ /^\// {print $3}' | grep -Ev '/(libc|libm|libdl|libpthread|librt|libgcc_s|libstdc\+\+|ld-linux[^/]*)\.so' |
  while read -r lib; do cp -L "$lib" "$out/lib/"; done
if [ "${OCAST_GPU_GL:-1}" != 0 ]; then  # 0: no download (cli.gpu_script, which has no network)
  (cd "$out/gl" && apt-get download libegl1 libglvnd0 libopengl0 libgl1 libglx0 libgles2 > /dev/null 2>&1) ||
    echo "gpu-bundle.sh: apt-get download of the GL loaders failed; $out/gl is empty" >&2
fi
"$out/bin/ocast-render" --help > /dev/null  # the stripped binary runs
echo "gpu-bundle.sh: $out, $(du -sh "$out" | cut -f1) ($(ls "$out/lib" | wc -l) libraries, $(ls "$out/gl" | wc -l) GL packages)"
