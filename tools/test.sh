#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test command. Installs what the build needs (if missing), builds everything and runs the
# whole test suite with ctest.
#   tools/test.sh [BUILD_DIR]   the test suite (default build dir: build)
#   tools/test.sh --sanitizers  the same suite built with AddressSanitizer + UBSan (build-asan)
#   tools/test.sh --fuzz        the libFuzzer targets for a few seconds each on the saved corpus (build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
case "${1:-}" in
  --sanitizers)
    cmake --preset asan
    cmake --build build-asan -j "$(nproc)"
    ctest --preset asan
    ;;
  --fuzz)
    cmake --preset fuzz
    cmake --build build-fuzz -j "$(nproc)"
    ctest --preset fuzz
    ;;
  *)
    build=${1:-build}
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
    cmake --build "$build" -j "$(nproc)"
    ctest --test-dir "$build" -j "$(nproc)" --output-on-failure
    ;;
esac
