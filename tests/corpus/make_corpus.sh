#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Generates the bad-input corpus into $1 from the synthetic inputs in $2. Deterministic.
set -euo pipefail
C=$1 S=$2
rm -rf "$C" && mkdir -p "$C" && cd "$C"
export PATH="$OCAST_BIN:$PATH"

# --- NetCDF ---
head -c 200000 "$S/hycom.nc" > truncated.nc
head -c $(( $(stat -c %s "$S/hycom.nc") - 100 )) "$S/hycom.nc" > truncated_tail.nc
python3 -c "import random,sys; r=random.Random(7); sys.stdout.buffer.write(bytes(r.randrange(256) for _ in range(5000)))" > garbage.nc
{ printf '\211HDF\r\n\032\n'; head -c 4000 garbage.nc; } > hdf5_garbage.nc
: > empty.nc
grid() {  # grid NAME TYPE LATS VALUES [ATTRS]: a 2-D (lat, lon=3) variable v written with ncgen
  local name=$1 type=$2 lats=$3 values=$4 attrs=${5:-}
  local nlat; nlat=$(echo "$lats" | tr ',' '\n' | wc -l)
  cat > "$name.cdl" <<CDL
netcdf $name {
dimensions: lat = $nlat ; lon = 3 ;
variables:
  double lat(lat) ; lat:units = "degrees_north" ;
  double lon(lon) ; lon:units = "degrees_east" ;
  $type v(lat, lon) ; $attrs
data:
  lat = $lats ; lon = 10, 11, 12 ; v = $values ;
}
CDL
  ncgen -o "$name.nc" "$name.cdl"
}
grid chartype char "0, 1" '"abcdef"'
grid allfill float "0, 1" "-9, -9, -9, -9, -9, -9" 'v:_FillValue = -9.f ;'
grid nan_inf float "0, 1" "NaN, Infinity, -Infinity, NaN, NaN, NaN"
grid nonmono float "0, 1, 3, 2" "1,2,3,4,5,6,7,8,9,10,11,12"
grid duplicate float "0, 1, 1, 2" "1,2,3,4,5,6,7,8,9,10,11,12"
grid onepoint float "5" "1, 2, 3"
# Declared 200000 x 200000 floats (298 GiB as doubles, plus as much again for the read buffer), never written: netCDF-4
# leaves unwritten chunks unallocated, so the file is small.
python3 - <<'PY'
n = 200000
lat = ", ".join(f"{-89.9995 + 0.0009 * i:.4f}" for i in range(n))
lon = ", ".join(f"{-179.9995 + 0.0018 * i:.4f}" for i in range(n))
open("huge.cdl", "w").write(f"""netcdf huge {{
dimensions: lat = {n} ; lon = {n} ;
variables:
  double lat(lat) ; lat:units = "degrees_north" ;
  double lon(lon) ; lon:units = "degrees_east" ;
  float v(lat, lon) ; v:_ChunkSizes = 1000, 1000 ;
data:
  lat = {lat} ;
  lon = {lon} ;
}}
""")
PY
ncgen -k nc4 -o huge.nc huge.cdl && rm huge.cdl

# --- Vector (land) ---
feature() { printf '{"type":"FeatureCollection","features":[{"type":"Feature","properties":{},"geometry":%s}]}\n' "$1"; }
echo '{"type":"FeatureCollection","features":[]}' > empty.geojson
: > zero_bytes.geojson
feature '{"type":"LineString","coordinates":[[110,10],[112,10]]}' > line.geojson
feature '{"type":"Polygon","coordinates":[[[110,10],[112,10],[112,12],[110,12]]]}' > unclosed.geojson
feature '{"type":"Polygon","coordinates":[[[110,10],[112,10],[114,10],[110,10]]]}' > zero_area.geojson
feature '{"type":"Polygon","coordinates":[[[110,10],[112,12],[112,10],[110,12],[110,10]]]}' > self_intersecting.geojson
feature '{"type":"Polygon","coordinates":[[[110,10],[112,10],[112,10],[112,12],[110,12],[110,12],[110,10]]]}' > duplicate_points.geojson
feature '{"type":"Polygon","coordinates":[[[100,0],[130,0],[130,20],[100,20],[100,0]]]}' > all_land.geojson
# Two features: an island and a degenerate 4-point islet (zero area), as in GMT's DCW.
features() { printf '{"type":"FeatureCollection","features":[%s]}\n' "$1"; }
f() { printf '{"type":"Feature","properties":{},"geometry":%s}' "$1"; }
features "$(f '{"type":"Polygon","coordinates":[[[108,8],[111,8],[111,11],[108,11],[108,8]]]}'),$(f '{"type":"Polygon","coordinates":[[[112,12],[113,12],[114,12],[112,12]]]}')" > islet.geojson
# The island as a closed LineString (GMT -M) with a lake ring inside it, and an open line (a coast clipped at the edge).
features "$(f '{"type":"LineString","coordinates":[[108,8],[111,8],[111,11],[108,11],[108,8]]}'),$(f '{"type":"LineString","coordinates":[[109,9],[110,9],[110,10],[109,10],[109,9]]}'),$(f '{"type":"LineString","coordinates":[[112,5],[114,7],[112,9]]}')" > lines.geojson

# --- Descriptors and manifests ---
ocast-pack "$S/roms.nc" --var temp --out t.png 2>/dev/null
ocast-depthid "$S/roms.nc" --out d.png 2>/dev/null
python3 - <<'PY'
import json
d = json.load(open("t.png.json"))
open("malformed.json", "w").write(json.dumps(d)[:-40])
v = dict(d, format_version="2.0.0"); json.dump(v, open("v2.json", "w"))
s = json.loads(json.dumps(d)); s["texture"]["min"] = "cold"; json.dump(s, open("schema_violation.json", "w"))
x = json.loads(json.dumps(d)); x["texture"]["colour"] = "blue"; json.dump(x, open("extra_key.json", "w"))
m = json.loads(json.dumps(d)); m["texture"]["path"] = "nothere.png"; json.dump(m, open("missing_png.json", "w"))
w = json.loads(json.dumps(d)); w["texture"]["width"] += 1; json.dump(w, open("wrong_size.json", "w"))
PY
cp t.png tampered.png && printf 'x' >> tampered.png
python3 -c "import json; d=json.load(open('t.png.json')); d['texture']['path']='tampered.png'; json.dump(d, open('tampered.json','w'))"
echo "corpus: $(ls | wc -l) files in $C"
