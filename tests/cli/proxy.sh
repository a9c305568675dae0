# SPDX-License-Identifier: MIT
# ocast-proxy: closed, outward, bounding meshes; checked by ocast-test-proxy (CGAL
# Surface_mesh + GEOS on the source land), on synthetic and Natural Earth land.
source "$(dirname "$0")/lib.sh"
L="$SYNTH/land.geojson"
NE=/usr/local/share/oceancast/world-atlas/land-10m.json
[ -r "$NE" ] || fail "missing $NE (tools/install-deps.sh installs world-atlas)"
# Synthetic HYCOM scene: footprint clipped by the data's top layer, bottom from the DEM.
ocast-pack "$SYNTH/hycom.nc" --var water_temp --depth-max 300 --out t.png
ocast-dem "$SYNTH/gebco.nc" --region 98.8,-9,130,28 --max-size 1024 --out dem.png
ocast-proxy --land "$L" --region 98.8,-9,130,28 --pack t.png.json --dem dem.png.json --out scs.ply
ocast-test-validate scs.ply.json
ocast-test-proxy scs.ply.json "$L" t.png.json
python3 - scs.ply.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
r = d["mean_ray_length_m"]
print(f"synthetic SCS: {d['mesh']['triangles']} triangles, volume ratio {d['volume_ratio']:.3f}, "
      f"mean top-down ray {r['proxy']:.1f} m vs shell {r['shell']:.1f} m")
assert d["tolerance_m"]["reached"] <= d["tolerance_m"]["requested"]
assert d["volume_ratio"] < 0.8 and r["proxy"] < r["shell"]
# The coast is simplified by default to a quarter of the pack's 0.08 degree cell.
assert abs(d["land"]["simplify_deg"] - 0.02) < 1e-12, d["land"]
assert d["land"]["vertices_kept"] < d["land"]["vertices_in_region"], d["land"]
PY
ocast-proxy --land "$L" --region 98.8,-9,130,28 --pack t.png.json --dem dem.png.json --simplify 0 --out scs0.ply
[ "$(json_get scs0.ply.json 'd["land"]["vertices_kept"] == d["land"]["vertices_in_region"] and d["land"]["simplify_deg"] == 0')" = True ] || fail "--simplify 0 must keep every vertex"
ocast-test-proxy scs0.ply.json "$L" t.png.json >/dev/null
# A 0.04 degree pack's stair-step outline cut by the 10m coast of the Indonesian archipelago,
# unsimplified: the footprint is snap-rounded (GEOS) before meshing, where a 2400 x 2400 pack of
# 100,-40,196,56 crashed the mesher in star_hole.
python3 "$OCAST_TESTS/corpus/realworld/make_big_grid.py" indo.nc 100 -16 124 8 600 600 4 >/dev/null
ocast-pack indo.nc --var temp --out indo.png 2>/dev/null
ocast-proxy --land "$NE" --region 100,-16,124,8 --pack indo.png.json --simplify 0 --out indo.ply 2>/dev/null
ocast-test-proxy indo.ply.json "$NE" indo.png.json >/dev/null
echo "ok: 600 x 600 pack over Indonesia: $(json_get indo.ply.json 'd["mesh"]["triangles"]') triangles"
# Without a pack: the footprint area within 1% of GEOS' region - land on the sphere.
ocast-proxy --land "$L" --region 117.6,31.9,127.1,41 --depth-max 120 --out yb.ply
ocast-test-proxy yb.ply.json "$L"
# The region's south edge faces the equator, where a chord between two vertices on the parallel
# bows inside the region: every edge of the top along it is short enough to bow at most 2 m
# (1/50 of the tolerance). Unsplit, 16 edges there bowed up to 23.9 m.
python3 - yb.ply <<'PY'
import math, struct, sys
data = open(sys.argv[1], "rb").read()
head = data[:data.index(b"end_header\n") + 11]
nv = int(head.split(b"element vertex ")[1].split()[0]); nf = int(head.split(b"element face ")[1].split()[0])
v = [struct.unpack_from("<3d", data, len(head) + 24 * i) for i in range(nv)]
at, edges = len(head) + 24 * nv, {}
for _ in range(nf):
    n = data[at]; idx = struct.unpack_from(f"<{n}I", data, at + 1); at += 2 + 4 * n
    if all(v[i][2] < 0 for i in idx):  # a top face (lifted above the sea)
        for a, b in zip(idx, idx[1:] + idx[:1]):
            edges[frozenset((a, b))] = edges.get(frozenset((a, b)), 0) + 1
R, worst, count = 6371008.8, 0.0, 0
for e, uses in edges.items():
    a, b = (v[i] for i in e)
    if uses != 1 or abs(a[1] - 31.9) > 1e-6 or abs(b[1] - 31.9) > 1e-6:
        continue
    def ecef(lon, lat):
        lon, lat = math.radians(lon), math.radians(lat)
        return (math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat))
    m = [(x + y) / 2 for x, y in zip(ecef(a[0], a[1]), ecef(b[0], b[1]))]
    lat = math.degrees(math.atan2(m[2], math.hypot(m[0], m[1])))
    worst, count = max(worst, (lat - 31.9) * math.pi / 180 * R), count + 1
assert count >= 20 and worst <= 2.05, (count, worst)
print(f"ok: {count} top edges along 31.9N, the largest bowing {worst:.2f} m inside the region")
PY
# Any OGR source: the same polygons as Shapefile, GeoPackage and GMT give the same mesh.
for f in "ESRI Shapefile:land.shp" "GPKG:land.gpkg" "OGR_GMT:land.gmt"; do
  ogr2ogr -f "${f%%:*}" "${f##*:}" "$L"
  ocast-proxy --land "${f##*:}" --region 117.6,31.9,127.1,41 --depth-max 120 --out "yb_${f##*.}.ply"
  cmp yb.ply "yb_${f##*.}.ply" || fail "${f%%:*} gives another mesh than GeoJSON"
done
# A finer tolerance gives more triangles (the count follows the tolerance).
ocast-proxy --land "$L" --region 117.6,31.9,127.1,41 --depth-max 120 --tolerance 25 --out yb25.ply
[ "$(json_get yb25.ply.json 'd["mesh"]["top_triangles"] > 2 * json.load(open("yb.ply.json"))["mesh"]["top_triangles"]')" = True ] || fail "tolerance 25 m should need > 2x the triangles of 100 m"
# Natural Earth 10m: self-intersecting rings (one near 104.01E 10.44N) are repaired.
ocast-proxy --land "$NE" --region 98.8,-9,130,28 --depth-max 300 --out ne_scs.ply
ocast-test-proxy ne_scs.ply.json "$NE"
[ "$(json_get ne_scs.ply.json 'd["land"]["repaired"] >= 1')" = True ] || fail "expected repaired polygons"
# Regions where the mesher crashed in star_hole (100,-10,170,50) or split encroached edges
# without end, past 4 GB in a minute (165,-10,-170,30, across the antimeridian) or 17.8 GB in
# 200 s (100,-10,196,50), before the footprint was snapped (now snap-rounded by GEOS): each now
# finishes in seconds, under 3 GB.
for r in 100,-10,170,50 165,-10,-170,30 100,-10,196,50; do
  rc=0
  /usr/bin/time -f "%e s %M KB" -o time.txt timeout 120 ocast-proxy --land "$NE" --region $r --depth-max 100 --out big.ply 2>/dev/null || rc=$?
  [ "$rc" -eq 0 ] || fail "ocast-proxy --region $r: exit $rc (139: crashed, 124: still running after 120 s)"
  ocast-test-proxy big.ply.json "$NE" >/dev/null
  kb=$(awk '{print $3}' time.txt)
  [ "$kb" -lt $((3 * 1024 * 1024)) ] || fail "ocast-proxy --region $r: peak memory $kb KB above 3 GB"
  echo "ok: --region $r: $(cat time.txt), $(json_get big.ply.json 'd["mesh"]["triangles"]') triangles"
done
# Across the antimeridian (Fiji), and a region without land.
ocast-proxy --land "$NE" --region 175,-25,-175,-10 --depth-max 500 --out fiji.ply
ocast-test-proxy fiji.ply.json "$NE"
# The same with Levitus (1 degree, 0-3000 m) and no DEM: the bottom reaches where each column's
# water ends, a metre above the layer below its deepest valid one (at that layer itself, 14 of
# 298 data points lay outside the mesh).
ocast-pack "$OCAST_LEVITUS" --var TEMP --region 175,-25,-175,-10 --depth-max 3000 --out fiji_lev.png 2>/dev/null
ocast-proxy --land "$NE" --region 175,-25,-175,-10 --pack fiji_lev.png.json --out fiji_lev.ply 2>/dev/null
ocast-test-proxy fiji_lev.ply.json "$NE" fiji_lev.png.json
ocast-proxy --land "$L" --region 112,10,116,14 --depth-max 200 --out sea.ply
ocast-test-proxy sea.ply.json "$L"
[ "$(json_get sea.ply.json 'd["land"]["polygons"]')" = 0 ] || fail "no land expected"
# Coastlines as GMT -M writes them (closed LineStrings) give the mesh of the same land as
# polygons, a ring inside another (a lake) being land too; an open line is skipped with a warning
# that names it and the land it leaves out; a zero-area islet beside an island (with a lake, as
# a polygon hole) is dropped and named, and changes nothing.
fc() { printf '{"type":"FeatureCollection","features":[%s]}\n' "$1"; }
ft() { printf '{"type":"Feature","properties":{},"geometry":%s}' "$1"; }
island='[[108,8],[111,8],[111,11],[108,11],[108,8]]' lake='[[109,9],[110,9],[110,10],[109,10],[109,9]]'
fc "$(ft "{\"type\":\"Polygon\",\"coordinates\":[$island]}")" > poly.geojson
fc "$(ft "{\"type\":\"Polygon\",\"coordinates\":[$island,$lake]}")" > poly_lake.geojson
fc "$(ft "{\"type\":\"LineString\",\"coordinates\":$island}"),$(ft "{\"type\":\"LineString\",\"coordinates\":$lake}"),$(ft '{"type":"LineString","coordinates":[[112,5],[114,7],[112,9]]}')" > lines.geojson
fc "$(ft "{\"type\":\"Polygon\",\"coordinates\":[$island,$lake]}"),$(ft '{"type":"Polygon","coordinates":[[[112,12],[113,12],[114,12],[112,12]]]}')" > islet.geojson
ocast-proxy --land poly.geojson --region 105,5,115,15 --depth-max 100 --out poly.ply 2>/dev/null
ocast-proxy --land lines.geojson --region 105,5,115,15 --depth-max 100 --out lines.ply 2>lines.err
ocast-proxy --land islet.geojson --region 105,5,115,15 --depth-max 100 --out islet.ply 2>/dev/null
ocast-proxy --land poly_lake.geojson --region 105,5,115,15 --depth-max 100 --out poly_lake.ply 2>/dev/null
cmp -s poly.ply lines.ply || fail "closed LineStrings do not give the polygons' mesh"
cmp -s poly_lake.ply islet.ply || fail "a zero-area islet changed the mesh"
! cmp -s poly.ply poly_lake.ply || fail "a polygon's hole (a lake) should be water"
grep -q "warning: 1 open LineString(s) skipped (lines.geojson: layer 'lines' feature 2): about 4 square degrees" lines.err || fail "open line warning: $(cat lines.err)"
[ "$(json_get lines.ply.json '(d["land"]["closed_lines"], d["land"]["open_lines"]["count"], d["land"]["open_lines"]["area_deg2_if_closed"])')" = "(2, 1, 4.0)" ] \
  || fail "lines: $(json_get lines.ply.json 'd["land"]')"
[ "$(json_get islet.ply.json 'd["land"]["dropped_zero_area_names"]')" = "[\"islet.geojson: layer 'islet' feature 1\"]" ] || fail "islet: $(json_get islet.ply.json 'd["land"]')"
echo "ok: closed LineStrings as land rings, open line warned, zero-area islet dropped and named"
# A coast cut by the region's edge, as gmt coast -R -M -W writes it: a peninsula from the west
# edge (land on the line's left, in two pieces that continue one another) and a cape in the
# north-east corner give the mesh of the same land as polygons; written land-on-the-right in a
# file whose closed rings run clockwise, with --land-side right, the same again.
peninsula_a='[[105,7],[108,7]]' peninsula_b='[[108,7],[108,9],[105,9]]' cape='[[112,15],[112,13],[115,13]]'
fc "$(ft "{\"type\":\"LineString\",\"coordinates\":$peninsula_a}"),$(ft "{\"type\":\"LineString\",\"coordinates\":$peninsula_b}"),$(ft "{\"type\":\"LineString\",\"coordinates\":$cape}")" > edge_lines.geojson
fc "$(ft '{"type":"Polygon","coordinates":[[[105,7],[108,7],[108,9],[105,9],[105,7]]]}'),$(ft '{"type":"Polygon","coordinates":[[[112,13],[115,13],[115,15],[112,15],[112,13]]]}')" > edge_poly.geojson
fc "$(ft '{"type":"LineString","coordinates":[[105,9],[108,9],[108,7],[105,7]]}'),$(ft '{"type":"LineString","coordinates":[[115,13],[112,13],[112,15]]}'),$(ft '{"type":"LineString","coordinates":[[110,10],[110,11],[111,11],[110,10]]}')" > edge_cw.geojson
fc "$(ft '{"type":"Polygon","coordinates":[[[105,7],[108,7],[108,9],[105,9],[105,7]]]}'),$(ft '{"type":"Polygon","coordinates":[[[112,13],[115,13],[115,15],[112,15],[112,13]]]}'),$(ft '{"type":"Polygon","coordinates":[[[110,10],[111,11],[110,11],[110,10]]]}')" > edge_cw_poly.geojson
for f in edge_lines edge_poly edge_cw edge_cw_poly; do
  side=left; [ $f = edge_cw ] && side=right
  ocast-proxy --land $f.geojson --region 105,5,115,15 --depth-max 100 --land-side $side --out $f.ply 2>$f.err || fail "$f: $(cat $f.err)"
done
cmp -s edge_lines.ply edge_poly.ply || fail "lines cut at the region's edge do not give the polygons' mesh: $(json_get edge_lines.ply.json 'd["land"]')"
cmp -s edge_cw.ply edge_cw_poly.ply || fail "land-on-the-right lines do not give the polygons' mesh: $(json_get edge_cw.ply.json 'd["land"]')"
[ "$(json_get edge_lines.ply.json '(d["land"]["joined_lines"], d["land"]["edge_closed_lines"], d["land"]["open_lines"]["count"])')" = "(2, 2, 0)" ] \
  || fail "edge lines: $(json_get edge_lines.ply.json 'd["land"]')"
echo "ok: coast pieces joined and closed along the region's edge, land on the left (or right, with --land-side right)"
# glTF 2.0 binary when the name says .glb: the official validator finds no error or warning, and
# its positions taken back to the Earth (through extras.ocast.enu_to_ecef) are the PLY's
# vertices within float32 rounding; other extensions are refused, and a scene takes only PLY.
NE50=/usr/local/share/oceancast/world-atlas/land-50m.json
ocast-proxy --land "$NE50" --region 175,-25,-175,-10 --depth-max 500 --tolerance 1000 --out fiji1k.ply 2>/dev/null
ocast-proxy --land "$NE50" --region 175,-25,-175,-10 --depth-max 500 --tolerance 1000 --out fiji1k.glb 2>/dev/null
node "$OCAST_TESTS/helpers/gltf_validate.js" fiji1k.glb > gltf.json || fail "glTF validator: $(cat gltf.json)"
[ "$(json_get fiji1k.glb.json 'd["mesh"]["format"]')" = gltf-binary ] || fail "glb descriptor format"
python3 - fiji1k.ply fiji1k.glb <<'PY'
import json, math, struct, sys
ply = open(sys.argv[1], 'rb').read()
head = ply[:ply.index(b'end_header\n') + 11].decode()
nv = int(head.split('element vertex ')[1].split()[0])
verts = struct.unpack_from(f'<{3 * nv}d', ply, len(head))
glb = open(sys.argv[2], 'rb').read()
magic, version, length = struct.unpack_from('<III', glb, 0)
assert (magic, version, length) == (0x46546C67, 2, len(glb)), (magic, version, length)
jlen, = struct.unpack_from('<I', glb, 12)
doc = json.loads(glb[20:20 + jlen])
bin_ = glb[20 + jlen + 8:]
acc = doc['accessors'][0]
assert acc['count'] == nv, (acc['count'], nv)
pos = struct.unpack_from(f'<{3 * nv}f', bin_, doc['bufferViews'][acc['bufferView']]['byteOffset'])
o = doc['nodes'][0]['extras']['ocast']
m, R = o['enu_to_ecef'], o['earth_radius_m']
worst = 0
for v in range(nv):
    x, y, z = pos[3 * v:3 * v + 3]
    e = [m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13], m[2] * x + m[6] * y + m[10] * z + m[14]]
    lon, lat, depth = verts[3 * v:3 * v + 3]
    r = R - depth
    p = [r * math.cos(math.radians(lat)) * math.cos(math.radians(lon)), r * math.cos(math.radians(lat)) * math.sin(math.radians(lon)), r * math.sin(math.radians(lat))]
    worst = max(worst, math.dist(e, p))
assert worst < 0.5, f"glb vertex {worst} m from the PLY's"
print(f"ok: glb: {nv} vertices, largest distance from the PLY's {worst:.3f} m, validator clean")
PY
expect_fail 2 "--out fiji.obj: name a .ply" fiji.obj -- ocast-proxy --land "$NE" --region 175,-25,-175,-10 --depth-max 500 --out fiji.obj
# Deterministic.
ocast-proxy --land "$L" --region 98.8,-9,130,28 --pack t.png.json --dem dem.png.json --out scs2.ply 2>/dev/null
cmp scs.ply scs2.ply && cmp scs.ply.json <(sed 's/scs2.ply/scs.ply/' scs2.ply.json) || fail "not deterministic"
# Bad land inputs are in the corpus (tests/corpus/cases.txt).
expect_fail 2 "give --depth-max" o.ply -- ocast-proxy --land "$L" --region 112,10,116,14 --out o.ply
