#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian package that OceanCast's build, tests and examples need.
# Idempotent: skips apt when all packages are already installed.
set -euo pipefail

PKGS=(
  build-essential cmake pkg-config ninja-build
  libnetcdf-dev netcdf-bin
  libgdal-dev gdal-bin
  libopenimageio-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libglfw3-dev libepoxy-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libpng-dev
  libcli11-dev nlohmann-json3-dev libvalijson-dev
  libssl-dev
  libgtest-dev
  glslang-tools
  ferret-datasets
  python3
)

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
