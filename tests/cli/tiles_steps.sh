# SPDX-License-Identifier: MIT
# ocast-tiles on the monthly World Ocean Atlas (Arabian Sea, Natural Earth 110m proxy): one
# tileset per time step on one colour range, three octree levels, validated, and --time all
# refused. Small enough to run under the sanitizers (cli.tiles builds its scenes with Natural
# Earth 10m, which GEOS repairs a hundred times slower there).
source "$(dirname "$0")/lib.sh"
PY=/usr/bin/python3  # Debian's python3-jsonschema (tools/install-deps.sh)
VALIDATE="$OCAST_TESTS/web/validate_tileset.py"
# Time steps: one tileset per step of the monthly World Ocean Atlas (Arabian Sea, Natural Earth
# 110m proxy), on one colour range so that a series of tilesets shares its colours.
A=/usr/share/ferret-vis/data/ocean_atlas_subset.nc
mkdir woa
ocast-pack "$A" --var TEMP --region 45,-5,80,28 --depth-max 300 --time all --out woa/temp.png 2> /dev/null
ocast-depthid "$A" --var TEMP --depth-max 300 --out woa/depth.png 2> /dev/null
ocast-proxy --land /usr/local/share/oceancast/world-atlas/land-110m.json --region 45,-5,80,28 --pack woa/temp.png.json --out woa/proxy.ply 2> /dev/null
ocast-manifest woa/temp.png.json woa/depth.png.json woa/proxy.ply.json --out woa/scene.json > /dev/null 2>&1
ocast-tiles woa/scene.json --out jan --time 0 2> /dev/null
ocast-tiles woa/scene.json --out jul --time 0000-07-16 2> /dev/null
[ "$(json_get jan/ocast-tiles.json "d['time']")/$(json_get jul/ocast-tiles.json "d['time']")" = "Jan 16/Jul 16" ] || fail "time steps: $(json_get jul/ocast-tiles.json "d['time']")"
[ "$(json_get jan/ocast-tiles.json "d['range']")" = "$(json_get jul/ocast-tiles.json "d['range']")" ] || fail "the steps' colour ranges differ"
cmp -s jan/tiles/0/0/0/0.glb jul/tiles/0/0/0/0.glb && fail "January's and July's voxels are the same"
$PY "$VALIDATE" jul > /dev/null || fail "validate jul"
expect_fail 2 "one step per tileset" steps -- ocast-tiles woa/scene.json --out steps --time all

ocast-tiles woa/scene.json --out levels --time 6 --levels 3 2> /dev/null
$PY "$VALIDATE" levels > levels.json || fail "validate three levels"
for f in $(find levels -name '*.glb' | sort); do
  node "$OCAST_TESTS/helpers/gltf_validate.js" --voxels "$f" > gltf.json || fail "glTF validator on $f: $(cut -c1-600 gltf.json)"
done
echo "ok: time steps as tilesets; $(cat levels.json)"
