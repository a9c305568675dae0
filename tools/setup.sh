#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sets everything up and runs the main job: installs the Debian packages (and the npm package
# world-atlas) OceanCast needs, builds the tools and the renderer into build/, then runs the
# South China Sea example (Levitus + ETOPO5 + Natural Earth) and prints where its images are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j "$(nproc)"
echo "setup: built the tools in $(pwd)/build/tools and the renderer in $(pwd)/build/renderer"
make -C examples/south-china-sea -j "$(nproc)" OUT="$(pwd)/examples/south-china-sea/out"
echo "setup: the South China Sea temperature image: $(pwd)/examples/south-china-sea/out/fig11-temp-nonlinear.png"
echo "setup: every figure of the example: $(pwd)/examples/south-china-sea/out/*.png (statistics: out/stats.md)"
