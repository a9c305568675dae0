# SPDX-License-Identifier: MIT
# ROMS history files as ROMS writes them (issue 16): ocast-synth --kind roms-native (rotated,
# curved rho grid, Vtransform 2 s-levels with formula_terms, zeta, mask_rho, h from ETOPO5)
# through pack, depthid, dem, stats, proxy, manifest and render with no manual step, over the
# Yellow Sea and across the antimeridian (Fiji); determinism; the variants refused. The values
# against the analytic field: NativeGrid unit tests.
source "$(dirname "$0")/lib.sh"
LAND=/usr/local/share/oceancast/world-atlas/land-10m.json
region_of() { json_get "$1" "','.join(str(d['region'][k]) for k in ('west','south','east','north'))"; }

chain() {  # NAME CENTRE: synth, then every tool; leaves NAME/scene.json and NAME/render.png
  local name=$1 centre=$2
  mkdir -p "$name" && cd "$name"
  ocast-synth --kind roms-native --size 120x100x12 --centre "$centre" --out roms.nc 2>/dev/null
  ocast-pack roms.nc --var temp --time all --out temp.png 2>/dev/null
  local reg
  reg=$(region_of temp.png.json)
  ocast-depthid roms.nc --var temp --out depth.png 2>/dev/null
  ocast-dem roms.nc --region "$reg" --out dem.png 2>/dev/null
  ocast-stats roms.nc --var temp --time all --out temp.stats.json 2>/dev/null
  ocast-proxy --land "$LAND" --region "$reg" --pack temp.png.json --dem dem.png.json --out proxy.ply 2>/dev/null
  ocast-manifest temp.png.json depth.png.json dem.png.json temp.stats.json proxy.ply.json --out scene.json 2>/dev/null
  ocast-render scene.json --var temp --time 1 --width 320 --height 180 --out render.png 2>/dev/null
  cd ..
}

# 1. The Yellow Sea: the resampling recorded, one set of levels for pack and depthid, h as the DEM.
chain yellow 122.3,36.4
cd yellow
[ "$(json_get temp.png.json "d['resampling']['source_grid']")" = curvilinear ] || fail "no resampling record"
[ "$(json_get temp.png.json "d['resampling']['native']['vertical_coordinate']")" = ocean_s_coordinate_g2 ] || fail "vertical coordinate"
[ "$(json_get temp.png.json "(d['resampling']['native']['nx'], d['resampling']['native']['ny'], d['resampling']['native']['nz'])")" = "(120, 100, 12)" ] || fail "native size"
[ "$(json_get temp.png.json "len(d['time']['steps'])")" = 2 ] || fail "two time steps"
[ "$(json_get temp.png.json "d['grid']['depths_m']")" = "$(json_get depth.png.json "d['depths_m']")" ] || fail "depthid levels differ from the pack's"
python3 - <<'PY' || fail "resampling record"
import json
d = json.load(open('temp.png.json'))
r = d['resampling']
assert 0 < r['error_estimate']['p99'] < 0.2 and r['error_estimate']['samples'] > 10000, r['error_estimate']
z = d['grid']['depths_m']
assert z == sorted(z) and z[1] - z[0] < z[-1] - z[-2], f"levels not denser near the surface: {z}"
dem = json.load(open('dem.png.json'))
assert dem['curvilinear']['native']['seabed'] == 'h', dem.get('curvilinear')
assert -200 < dem['texture']['min'] < -z[-1] and dem['texture']['max'] <= -5 + 1e-6, dem['texture']  # h from ETOPO5, at least 5 m
s = json.load(open('temp.stats.json'))
assert 'volume' in s['weighting'], s.get('weighting')
assert s['count'] + s['missing'] == 2 * 120 * 100 * 12, (s['count'], s['missing'])
assert s['source']['time_steps'] == [0, 1]
PY
PYTHONPATH="$OCAST_TESTS/cli" python3 - render.png <<'PY' || fail "the render shows no volume"
import sys
from png import read_png
w, h, ch, rows = read_png(sys.argv[1])
colours = {bytes(r[i:i + 3]) for r in rows for i in range(0, w * ch, ch)}
assert len(colours) > 200, f"{len(colours)} colours: no volume drawn?"
PY
echo "ok: Yellow Sea chain, levels shared, h as DEM, volume-weighted stats, render"

# 2. Determinism: the same file gives the same bytes.
ocast-pack roms.nc --var temp --time 1 --out again.png 2>/dev/null
ocast-pack roms.nc --var temp --time 1 --out again2.png 2>/dev/null
cmp -s again.png again2.png || fail "pack is not deterministic"
echo "ok: deterministic"

# 3. Refused: staggered u, --resolution on a regular grid, bad --levels, a region off the grid, memory.
expect_fail 4 "staggered ROMS u points" u.png -- ocast-pack roms.nc --var u --out u.png
expect_fail 2 "curvilinear (ROMS) grids only" l.png -- ocast-pack /usr/share/ferret-vis/data/levitus_climatology.cdf --var TEMP --resolution 0.5 --out l.png
expect_fail 2 "--levels" b.png -- ocast-pack roms.nc --var temp --levels 0,10,5 --out b.png
expect_fail 5 "does not overlap the grid" o.png -- ocast-pack roms.nc --var temp --region 10,10,20,20 --out o.png
expect_fail 6 "memory limit" m.png -- ocast-pack roms.nc --var temp --memory-limit 1M --out m.png
cd ..

# 4. Across the antimeridian (stored longitudes jump from 180 to -180): continuous regular grid.
chain fiji 179,-17.5
cd fiji
python3 - <<'PY' || fail "Fiji: the grid does not cross the antimeridian continuously"
import json
d = json.load(open('temp.png.json'))
lon = d['grid']['lon']
last = lon['first'] + (lon['count'] - 1) * lon['step']
assert lon['first'] < 180 < last, lon
PY
[ -s render.png ] || fail "Fiji: no render"
echo "ok: Fiji across the antimeridian, every tool"
