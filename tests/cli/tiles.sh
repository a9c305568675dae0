# SPDX-License-Identifier: MIT
# ocast-tiles on real data (Levitus, ETOPO5, Natural Earth 10m through the South China Sea
# example's Makefile and a Bering Sea scene across the antimeridian through the same rules; time
# steps in tiles_steps.sh):
# the tileset and surface JSON against the vendored 3D Tiles schemas and CesiumJS's voxel
# provider's needs, the binary subtrees through our own reader, every .glb through Khronos'
# validator, byte-identical repeats, the octree levels, and the refusals.
source "$(dirname "$0")/lib.sh"
EX="$(cd "$(dirname "$0")/../../examples" && pwd)"
PY=/usr/bin/python3  # Debian's python3-jsonschema (tools/install-deps.sh)
VALIDATE="$OCAST_TESTS/web/validate_tileset.py"
make -s -C "$EX/south-china-sea" OUT="$T/scs" BIN="$OCAST_BIN" RBIN="$OCAST_RENDER_BIN" "$T/scs/scene.json" > make.log 2>&1 || fail "make: $(tail -3 make.log)"
S="$T/scs/scene.json"

glbs() {  # every .glb of a tileset folder through the glTF validator
  local n=0 f
  for f in $(find "$1" -name '*.glb' | sort); do
    local flag=()
    case $f in */tiles/*) flag=(--voxels) ;; esac
    node "$OCAST_TESTS/helpers/gltf_validate.js" "${flag[@]}" "$f" > gltf.json || fail "glTF validator on $f: $(cut -c1-600 gltf.json)"
    n=$((n + 1))
  done
  echo "$n"
}

ocast-tiles "$S" --out one 2> one.log
$PY "$VALIDATE" one > one.json || fail "validate one level"
[ -f one/surface/proxy.glb ] && [ -f one/surface/seabed.glb ] || fail "the surface tiles are missing"
echo "one level: $(cat one.json); $(glbs one) glb files valid"
json_get one/ocast-tiles.json "d['grid']['data_cells'] == [31, 37, 30] and d['variable']['property'] == 'TEMP' and d['files']['proxy'] == 'surface/proxy.json'" | grep -q True \
  || fail "descriptor: $(json_get one/ocast-tiles.json "d['grid'], d['variable'], d['files']")"
# Heights in metres x the exaggeration (100), negative below the sea surface; the region in radians.
json_get one/tileset.json "[round(x, 9) for x in d['root']['boundingVolume']['region']]" | grep -qF "[1.727875959, -0.157079633, 2.268928028, 0.488692191, -30000.0, 0.0]" \
  || fail "region: $(json_get one/tileset.json "d['root']['boundingVolume']['region']")"

ocast-tiles "$S" --out three --levels 3 --subdivide 2 --var SALT 2> three.log
$PY "$VALIDATE" three > three.json || fail "validate three levels"
json_get three.json "d['levels'] == 3 and 9 < d['tiles'] < 73" | grep -q True || fail "three levels: $(cat three.json)"
echo "three levels: $(cat three.json); $(glbs three) glb files valid"
ocast-tiles "$S" --out three-again --levels 3 --subdivide 2 --var SALT 2> /dev/null
diff -r three three-again > /dev/null || fail "two runs differ: $(diff -rq three three-again | head -3)"
# Written again over itself: replaced whole, nothing left beside it.
ocast-tiles "$S" --out three --levels 1 --var SALT 2> /dev/null
[ ! -d three/tiles/2 ] || fail "the old levels were left in the replaced folder"
if ls -a . | grep -q '\.tmp-\|\.old-'; then fail "a temporary folder was left: $(ls -a)"; fi

# The validator refuses broken folders (a tile removed, a subtree's magic changed).
cp -r one broken && rm broken/tiles/0/0/0/0.glb
if $PY "$VALIDATE" broken > /dev/null 2> broken.log; then fail "the validator accepted a missing tile"; fi
cp -r one broken2 && printf 'subx' | dd of=broken2/subtrees/0/0/0/0.subtree bs=1 count=4 conv=notrunc 2> /dev/null
if $PY "$VALIDATE" broken2 > /dev/null 2> broken2.log; then fail "the validator accepted a bad subtree magic"; fi
echo "validator refuses: $(cat broken.log); $(cat broken2.log)"

# Across the antimeridian: the Bering Sea, 160E-160W.
levitus_scene "$T/bering" 160,50,-160,66 500
ocast-tiles "$T/bering/scene.json" --out bering-tiles --levels 2 2> /dev/null
$PY "$VALIDATE" bering-tiles > bering.json || fail "validate bering"
# West 160E and east 160W in radians: west > east, as 3D Tiles regions cross the antimeridian.
json_get bering-tiles/tileset.json "abs(d['root']['boundingVolume']['region'][0] - 2.7925268) < 1e-6 and abs(d['root']['boundingVolume']['region'][2] + 2.7925268) < 1e-6" | grep -q True \
  || fail "bering region: $(json_get bering-tiles/tileset.json "d['root']['boundingVolume']['region']")"
echo "antimeridian: $(cat bering.json); $(glbs bering-tiles) glb files valid"

# Refusals: one line, a documented code, nothing left behind.
expect_fail 2 "--var NOPE: " nope -- ocast-tiles "$S" --out nope --var NOPE
touch afile
expect_fail 7 "is not a folder" afile/tiles -- ocast-tiles "$S" --out afile/tiles
expect_fail 7 "cannot create a folder" /proc/ocast-tiles -- ocast-tiles "$S" --out /proc/ocast-tiles
mkdir noproxy && (cd "$T/scs" && ocast-manifest temp.png.json salt.png.json depth.png.json dem.png.json temp.stats.json salt.stats.json --out "$T/noproxy/scene.json" > /dev/null)
cp "$T/scs"/*.png noproxy/
expect_fail 2 "no proxy mesh" np -- ocast-tiles noproxy/scene.json --out np
mkdir notiles && touch notiles/x
expect_fail 7 "not an ocast-tiles folder" notiles/none -- ocast-tiles "$S" --out notiles
[ -f notiles/x ] || fail "a folder that is not ocast-tiles' was replaced"
expect_fail 2 "more tiles than the 31 cells" toomany -- ocast-tiles "$S" --out toomany --levels 6
echo "ok: ocast-tiles"
