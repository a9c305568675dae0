#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian packages OceanCast needs and builds the tools into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j "$(nproc)"
echo "OceanCast tools built in $(pwd)/build/tools"
