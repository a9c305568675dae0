# SPDX-License-Identifier: MIT
# Inputs users bring that the toolchain was not built with (issue 14, items 1, 7 and 8):
# float32 coordinate axes, a DEM from real 1/12 degree relief (ETOPO5, NOAA) covering the region
# it was asked for (also across the antimeridian), and a volume wider than the GL's largest 3D
# texture, refused with the limit named.
source "$(dirname "$0")/lib.sh"
: "${OCAST_ETOPO5:?}"

# float32 axes: a HYCOM-shaped 0.08 degree grid packs like the same grid in double.
ocast-synth --kind hycom --float-axes --out hycom_f32.nc 2>/dev/null
ocast-pack hycom_f32.nc --var water_temp --depth-max 100 --out f32.png
ocast-pack "$SYNTH/hycom.nc" --var water_temp --depth-max 100 --out f64.png
ocast-test-validate f32.png.json f64.png.json
PYTHONPATH="$OCAST_TESTS/cli" python3 - <<'PY'
import json
from png import read_png
f, d = json.load(open("f32.png.json")), json.load(open("f64.png.json"))
lon, lat = f["grid_fit"]["lon"], f["grid_fit"]["lat"]
assert lon["stored_type"] == "float" and lat["stored_type"] == "float", f["grid_fit"]
assert 1e-7 < lon["max_deviation_deg"] < 1.6e-5, lon  # float32 rounding, within two units at 130 E
assert d["grid_fit"]["lon"]["stored_type"] == "double" and d["grid_fit"]["lon"]["max_deviation_deg"] < 1e-9, d["grid_fit"]
for ax in ("lon", "lat"):
    a, b = f["grid"][ax], d["grid"][ax]
    assert a["count"] == b["count"] and abs(a["first"] - b["first"]) < 1e-5 and abs(a["step"] - b["step"]) < 1e-9, (a, b)
assert read_png("f32.png") == read_png("f64.png"), "the float32-axis file packs to other values"
print("float32 axes: max deviation", lon["max_deviation_deg"], "deg (lon),", lat["max_deviation_deg"], "deg (lat)")
PY

# The DEM covers its own region: ETOPO5 over the HYCOM region, then one region for pack, dem and manifest.
ocast-dem "$OCAST_ETOPO5" --region 98.8,-9,130,28 --max-size 4096 --out e5.png
ocast-depthid "$SYNTH/hycom.nc" --depth-max 100 --out d.png
ocast-manifest f64.png.json d.png.json e5.png.json --out scene.json
ocast-dem "$OCAST_ETOPO5" --region 175,-25,-175,-10 --out fiji.png
# Regions across a global raster's own seam: ETOPO5 starts at 0E; Ferret's ETOPO20 runs from 20E
# to 380E in 1081 columns (a cyclic column repeats the first) of 0.3333333 degrees, so its
# wrapped columns sat 3.6e-5 degrees off the others and the crop was refused as irregular.
ocast-dem "$OCAST_ETOPO5" --region -6,30,37,46 --out med5.png
ocast-dem "$OCAST_ETOPO20" --region -6,30,37,46 --out med20.png
# A proxy from that DEM alone follows the seabed (its first column lies west of the region: the
# proxy once read it 360 degrees away and fell back to a 1 m floor).
ocast-dem "$OCAST_ETOPO5" --region 117.6,31.9,127.1,41 --out yb.png
ocast-proxy --land "$SYNTH/land.geojson" --region 117.6,31.9,127.1,41 --dem yb.png.json --depth-max 100 --out yb.ply
python3 - <<'PY'
import json, struct
d = json.load(open("yb.ply.json"))
data = open("yb.ply", "rb").read()
start = data.index(b"end_header\n") + len(b"end_header\n")
nv = d["mesh"]["vertices"]
depth = [struct.unpack_from("<3d", data, start + 24 * v)[2] for v in range(nv // 2, nv)]  # the bottom copies
depth.sort()
median = depth[len(depth) // 2]
assert 20 < median < 100, median  # the Yellow Sea and Bohai shelf: tens of metres, not a 1 m floor
print("Yellow/Bohai proxy from the ETOPO5 DEM alone: median bottom", median, "m over", len(depth), "vertices")
PY
python3 - <<'PY'
import json
for f, w, s, e, n in (("e5.png.json", 98.8, -9, 130, 28), ("fiji.png.json", 175, -25, 185, -10),
                      ("med5.png.json", -6, 30, 37, 46), ("med20.png.json", -6, 30, 37, 46)):
    g = json.load(open(f))["grid"]
    lon, lat = g["lon"], g["lat"]
    x0, x1 = lon["first"] % 360, (lon["first"] + lon["step"] * (lon["count"] - 1)) % 360
    if x1 < x0: x1 += 360
    if x0 > w: x0 -= 360; x1 -= 360
    y = sorted([lat["first"], lat["first"] + lat["step"] * (lat["count"] - 1)])
    dx, dy = abs(lon["step"]), abs(lat["step"])
    # pixel extents reach past every edge, with one neighbour for bilinear filtering
    assert x0 <= w - dx / 2 and x1 >= e + dx / 2 and y[0] <= s - dy / 2 and y[1] >= n + dy / 2, (f, x0, x1, y)
    assert x0 > w - 1.5 * dx - 1e-9 and x1 < e + 1.5 * dx + 1e-9, (f, x0, x1)  # and no further
    print(f, "covers", round(x0, 4), "..", round(x1, 4), "E,", round(y[0], 4), "..", round(y[1], 4), "N")
PY

# GMT's coastlines as users get them (gmt-dcw, gmt-gshhg-low): DCW country outlines of Malaysia
# and Brunei written with -M are closed LineStrings, and give the land of the same outlines
# closed into polygons by ogr2ogr; GSHHG's crude shoreline, cut into open pieces at GMT's bins
# and at the region's edge, is joined and closed along the edge into the land Natural Earth has.
command -v gmt >/dev/null || fail "gmt not found (tools/install-deps.sh installs gmt, gmt-dcw, gmt-gshhg-low)"
gmt coast -R109/120/0/8 -EMY,BN -M > dcw.txt
n=$(python3 "$OCAST_TESTS/cli/gmt_segments.py" dcw.txt dcw_lines.geojson)
ogr2ogr -f GeoJSON -nlt MULTIPOLYGON dcw_poly.geojson dcw_lines.geojson
ocast-proxy --land dcw_lines.geojson --region 109,0,120,8 --depth-max 200 --tolerance 1000 --out dcw_lines.ply 2>/dev/null
ocast-proxy --land dcw_poly.geojson --region 109,0,120,8 --depth-max 200 --tolerance 1000 --out dcw_poly.ply 2>/dev/null
python3 - dcw_lines.ply.json dcw_poly.ply.json "$n" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["land"]["closed_lines"] == int(sys.argv[3]) > 0, (a["land"], sys.argv[3])
fa, fb = a["footprint_area_km2"], b["footprint_area_km2"]
assert abs(fa - fb) <= 1e-5 * fb, (fa, fb)
print(f"ok: DCW MY+BN: {sys.argv[3]} closed LineStrings, footprint {fa:.0f} km2 against {fb:.0f} km2 from polygons")
PY
gmt coast -R99/130/-9/28 -W1 -M -Dc > gshhg.txt
python3 "$OCAST_TESTS/cli/gmt_segments.py" gshhg.txt gshhg.geojson >/dev/null
ocast-proxy --land gshhg.geojson --region 99,-9,130,28 --depth-max 200 --tolerance 1000 --out gshhg.ply 2> gshhg.err
! grep -q "open LineString(s) skipped (" gshhg.err || fail "GSHHG crude: pieces left open: $(cat gshhg.err)"
ocast-proxy --land /usr/local/share/oceancast/world-atlas/land-50m.json --region 99,-9,130,28 --depth-max 200 --tolerance 1000 --out ne50.ply 2>/dev/null
python3 - gshhg.ply.json ne50.ply.json <<'PY'
import json, sys
g, n = (json.load(open(p)) for p in sys.argv[1:3])
land = g["land"]
# Asia and Australia leave the region: their shoreline pieces end on its edge and are
# closed along it; the pieces GMT cut at its bins are joined end to start.
assert land["edge_closed_lines"] > 0 and land["joined_lines"] > 0 and land["open_lines"]["count"] == 0, land
fg, fn = g["footprint_area_km2"], n["footprint_area_km2"]
# Crude GSHHG (25 km) and Natural Earth 50m agree on the sea to 2% (measured: 1.0%).
assert abs(fg - fn) <= 0.02 * fn, (fg, fn)
print(f"ok: GSHHG crude: {land['closed_lines']} closed rings, {land['joined_lines']} pieces joined, "
      f"{land['edge_closed_lines']} closed along the edge; sea {fg:.0f} km2 against Natural Earth 50m {fn:.0f} km2")
PY

# A volume wider than the GL's largest 3D texture (llvmpipe: 2048) draws as blocks of f x f cells,
# f the smallest factor that fits, and says so in one line naming the sizes; --max-texture
# lowers the limit on any GL.
ocast-pack "$OCAST_ETOPO5" --var ROSE --region 0,0,180,1 --out wide.png
ocast-synth --kind probe --out probe.nc
ocast-depthid probe.nc --depth-max 0 --out d0.png
ocast-manifest wide.png.json d0.png.json --out wide.json
nx=$(json_get wide.png.json 'd["grid"]["lon"]["count"]')
ocast-render wide.json --proxy shell --width 64 --height 36 --out wide_render.png --stats-json wide_stats.json 2> err.txt ||
  fail "the $nx-wide volume did not render: $(cat err.txt)"
lod=$(json_get wide_stats.json 'd["volume_texture"]["lod"]')
if grep -q llvmpipe wide_stats.json; then [ "$lod" -eq 2 ] || fail "llvmpipe (largest 3D texture 2048): level $lod for $nx cells, expected 2"; fi
if [ "$lod" -gt 1 ]; then
  grep -q "the volume's $nx x 13 cells exceed the largest 3D texture side" err.txt || fail "no level-of-detail line: $(cat err.txt)"
fi
ocast-render wide.json --proxy shell --width 64 --height 36 --max-texture 1000 --out wide3.png --stats-json wide3.json 2> err3.txt
grep -q "the volume's $nx x 13 cells exceed the largest 3D texture side (1000): drawn as 720 x 5 blocks of 3 x 3" err3.txt ||
  fail "--max-texture 1000: $(cat err3.txt)"
[ "$(json_get wide3.json 'd["volume_texture"]["size"]')" = "[720, 5, 1]" ] || fail "texture size: $(json_get wide3.json 'd["volume_texture"]')"
echo "ok: $nx x 13 cells drawn at level $lod here; $(cat err3.txt)"
