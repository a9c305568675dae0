# SPDX-License-Identifier: MIT
# Shared by the benchmark scripts, sourced as `source "$(dirname "$0")/lib.sh" "$@"`: the source
# folder (here), the build folder (build, the first argument), the second argument (docs), a work
# folder removed at exit, a JSON field reader and the docs page writer.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
docs=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
T=$build/tools R=$build/renderer

# stat FILE EXPR: EXPR of the JSON document d in FILE, printed by Python.
stat() { python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print($2)" "$1"; }

# write_doc NAME TITLE GL ABOUT TABLE: docs/bench/NAME.md (with --docs only): the title, which
# script wrote it when, at which commit, on which GL, what the table holds, and the table.
write_doc() {
  [ "$docs" = --docs ] || return 0
  {
    echo "# $2: last results"
    echo
    echo "Written by \`tests/bench/$1.sh --docs\` on $(date -u +%Y-%m-%d) at commit $(git -C "$here" rev-parse --short HEAD), $3."
    echo "$4"
    echo
    echo "$5"
  } > "$here/docs/bench/$1.md"
}

# psnr_point DIR LABEL ARGS...: ocast-render DIR/scene.json with ARGS, the volume alone, against
# DIR/ref.png; appends "LABEL PSNR SAMPLES_PER_RAY" to $work/all.txt.
psnr_point() {
  local v=$1 label=$2
  shift 2
  "$R/ocast-render" "$v/scene.json" "$@" --terrain off --globe off --stats-json "$v/s.json" --out "$v/a.png" 2> /dev/null
  "$T/ocast-compare" "$v/a.png" "$v/ref.png" --json-out "$v/c.json" > /dev/null
  echo "$label $(stat "$v/c.json" "d['psnr']") $(stat "$v/s.json" "d['samples_per_ray']['mean']")" >> "$work/all.txt"
}

# nodem_scene DIR DATA VAR REGION DEPTH LAND: DIR/scene.json, DATA's VAR (the monthly atlas's
# January) over REGION (west,south,east,north) from 0 to DEPTH m, the proxy from LAND, no DEM
# (ocast-pack t.png, ocast-depthid d.png, ocast-proxy p.ply, ocast-manifest).
nodem_scene() {
  local time=()
  [ "$(basename "$2")" = ocean_atlas_subset.nc ] && time=(--time 0)
  mkdir -p "$1"
  "$T/ocast-pack" "$2" --var "$3" --region "$4" --depth-max "$5" "${time[@]}" --out "$1/t.png" 2> /dev/null
  "$T/ocast-depthid" "$2" --var "$3" --depth-max "$5" --out "$1/d.png" 2> /dev/null
  "$T/ocast-proxy" --land "$6" --region "$4" --depth-max "$5" --pack "$1/t.png.json" --out "$1/p.ply" 2> /dev/null
  "$T/ocast-manifest" "$1/t.png.json" "$1/d.png.json" "$1/p.ply.json" --out "$1/scene.json" > /dev/null 2>&1
}

# levitus_scene DIR REGION DEPTH: DIR/scene.json, Levitus (TEMP and SALT) with ETOPO5 and the
# Natural Earth 10m proxy over REGION from 0 to DEPTH m, by examples/levitus.mk's rules.
levitus_scene() {
  make -s -f "$here/examples/levitus.mk" HERE="$here/examples/south-china-sea" REGION="$2" DEPTH="$3" OUT="$1" \
    BIN="$T" RBIN="$R" "$1/scene.json" > /dev/null
}

# The seven scenes on data we did not make that the sweeps share: name, data ("etopo5": Levitus
# with ETOPO5 by levitus_scene), variable, region, depth (m), land, camera (- for the default):
# across the antimeridian, over the North Pole, all the way round Antarctica.
L=/usr/share/ferret-vis/data/levitus_climatology.cdf A=/usr/share/ferret-vis/data/ocean_atlas_subset.nc
NE=/usr/local/share/oceancast/world-atlas/land-10m.json NE110=/usr/local/share/oceancast/world-atlas/land-110m.json
real_scenes=("fiji $L TEMP 175,-25,-175,-10 3000 $NE -" "south-indian $L TEMP 20,-60,120,0 5000 $NE -"
             "arctic $L TEMP -180,60,180,90 1000 $NE110 0,90,3000,0,0" "arabian $A TEMP 45,-5,80,28 1000 $NE110 -"
             "north-atlantic $A TEMP -80,0,0,60 5000 $NE110 -" "north-atlantic-etopo5 etopo5 TEMP -80,0,0,60 5000 $NE -"
             "antarctica $L SALT -180,-90,180,-50 2000 $NE110 60,-65,1500,0,45")

# make_scene DIR DATA VAR REGION DEPTH LAND: DIR/scene.json from a scene's fields: DATA
# "synthetic" is the benchmark's HYCOM-grid scene (examples/synthetic-hycom from 0 to DEPTH m,
# made once), "etopo5" levitus_scene, anything else nodem_scene.
make_scene() {
  if [ "$2" = synthetic ]; then
    [ -f "$1/scene.json" ] || make -s -C "$here/examples/synthetic-hycom" OUT="$1" DEPTH="$5" BIN="$T" RBIN="$R" "$1/scene.json" > /dev/null 2>&1
  elif [ "$2" = etopo5 ]; then
    levitus_scene "$1" "$4" "$5"
  else
    nodem_scene "$@"
  fi
}
