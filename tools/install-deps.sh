#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian package that OceanCast's build, tests and examples need.
# Idempotent: skips apt when all packages are already installed.
#   --corpus  also the full and high resolution GSHHG coastlines (52 MB), which the real-world
#             corpus (tests/corpus/realworld/run.sh) reads; CI does not need them.
set -euo pipefail
CORPUS=0
for a in "$@"; do
  case $a in --corpus) CORPUS=1 ;; *) echo "install-deps: unknown option $a" >&2; exit 2 ;; esac
done

PKGS=(
  build-essential cmake pkg-config ninja-build
  libnetcdf-dev netcdf-bin
  libgdal-dev libgeos-dev gdal-bin
  libopenimageio-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libglfw3-dev libepoxy-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libpng-dev
  libcli11-dev nlohmann-json3-dev libvalijson-dev
  libssl-dev
  libgtest-dev
  glslang-tools xvfb xauth gnuplot-nox universal-ctags time
  clang-14 libclang-rt-14-dev
  ferret-datasets
  gmt gmt-dcw gmt-gshhg-low
  ffmpeg snakemake slurm-wlm munge
  python3 python3-vtk9 python3-jsonschema
  chromium
)
[ "$CORPUS" = 0 ] || PKGS+=(gmt-gshhg-full gmt-gshhg-high)

# npm_unpack PACKAGE VERSION: a temporary folder holding the package's tarball unpacked (package/).
npm_unpack() {
  local tmp
  tmp=$(mktemp -d)
  (cd "$tmp" && npm pack --silent "$1@$2" >/dev/null && tar xzf "$(basename "$1")-$2.tgz")
  echo "$tmp"
}

# Natural Earth land polygons (TopoJSON) from the npm package world-atlas, for the proxy tests
# and the examples: installed under /usr/local/share/oceancast/world-atlas.
WORLD_ATLAS_VERSION=2.0.2
WORLD_ATLAS_DIR=/usr/local/share/oceancast/world-atlas
install_world_atlas() {
  [ -f "$WORLD_ATLAS_DIR/land-110m.json" ] && return 0
  command -v npm >/dev/null || { echo "install-deps: npm is needed for world-atlas" >&2; return 1; }
  local tmp
  tmp=$(npm_unpack world-atlas "$WORLD_ATLAS_VERSION")
  $SUDO mkdir -p "$WORLD_ATLAS_DIR"
  $SUDO cp "$tmp/package/land-10m.json" "$tmp/package/land-50m.json" "$tmp/package/land-110m.json" "$tmp/package/LICENSE" "$WORLD_ATLAS_DIR/"
  rm -rf "$tmp"
  echo "install-deps: world-atlas $WORLD_ATLAS_VERSION in $WORLD_ATLAS_DIR"
}

# Khronos' glTF validator (npm package gltf-validator, the official validator compiled to JS; no
# dependencies), for the tests of ocast-proxy's .glb output: /usr/local/share/oceancast/gltf-validator.
GLTF_VALIDATOR_VERSION=2.0.0-dev.3.10
GLTF_VALIDATOR_DIR=/usr/local/share/oceancast/gltf-validator
install_gltf_validator() {
  [ -f "$GLTF_VALIDATOR_DIR/package.json" ] && grep -q "\"$GLTF_VALIDATOR_VERSION\"" "$GLTF_VALIDATOR_DIR/package.json" && return 0
  local tmp
  tmp=$(npm_unpack gltf-validator "$GLTF_VALIDATOR_VERSION")
  $SUDO rm -rf "$GLTF_VALIDATOR_DIR"
  $SUDO mkdir -p "$(dirname "$GLTF_VALIDATOR_DIR")"
  $SUDO cp -r "$tmp/package" "$GLTF_VALIDATOR_DIR"
  rm -rf "$tmp"
  echo "install-deps: gltf-validator $GLTF_VALIDATOR_VERSION in $GLTF_VALIDATOR_DIR"
}

# The web viewer's and its test's npm packages (examples/web-viewer, tests/web):
#   CesiumJS's prebuilt bundle (Build/Cesium of npm cesium, no dependencies needed at use time) in
#   /usr/local/share/oceancast/cesium, and puppeteer-core (drives Debian's chromium; it downloads
#   no browser) in /usr/local/share/oceancast/web-test/node_modules.
CESIUM_VERSION=1.145.0
CESIUM_DIR=/usr/local/share/oceancast/cesium
PUPPETEER_VERSION=26.1.0
WEB_TEST_DIR=/usr/local/share/oceancast/web-test
install_web() {
  if ! { [ -f "$CESIUM_DIR/Cesium.js" ] && grep -q "$CESIUM_VERSION" "$CESIUM_DIR/VERSION" 2>/dev/null; }; then
    local tmp
    tmp=$(npm_unpack cesium "$CESIUM_VERSION")
    $SUDO rm -rf "$CESIUM_DIR"
    $SUDO mkdir -p "$(dirname "$CESIUM_DIR")"
    $SUDO cp -r "$tmp/package/Build/Cesium" "$CESIUM_DIR"
    $SUDO cp "$tmp/package/LICENSE.md" "$CESIUM_DIR/"
    echo "$CESIUM_VERSION" | $SUDO tee "$CESIUM_DIR/VERSION" >/dev/null
    rm -rf "$tmp"
    echo "install-deps: CesiumJS $CESIUM_VERSION in $CESIUM_DIR"
  fi
  if ! grep -q "\"version\": \"$PUPPETEER_VERSION\"" "$WEB_TEST_DIR/node_modules/puppeteer-core/package.json" 2>/dev/null; then
    $SUDO mkdir -p "$WEB_TEST_DIR"
    (cd "$WEB_TEST_DIR" && $SUDO env PUPPETEER_SKIP_DOWNLOAD=1 npm install --silent --no-audit --no-fund --prefix "$WEB_TEST_DIR" "puppeteer-core@$PUPPETEER_VERSION" >/dev/null)
    echo "install-deps: puppeteer-core $PUPPETEER_VERSION in $WEB_TEST_DIR"
  fi
}

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
command -v npm >/dev/null || missing+=(npm)
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
install_world_atlas
install_gltf_validator
install_web
