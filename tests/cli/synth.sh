# SPDX-License-Identifier: MIT
# Fixture: the synthetic inputs every other integration test reads, and their agreement.
source "$(dirname "$0")/lib.sh"
mkdir -p "$SYNTH"
cd "$SYNTH"
ocast-synth --kind hycom --out hycom.nc
ocast-synth --kind roms --out roms.nc
ocast-synth --kind gebco --out gebco.nc
ocast-synth --kind gebco --region 117.6,31.9,127.1,41 --out gebco-roms.nc
ocast-synth --kind land --out land.geojson
ncdump -h hycom.nc > "$T/hycom.cdl"
ncdump -h roms.nc > "$T/roms.cdl"
grep -q 'short water_temp(time, depth, lat, lon)' "$T/hycom.cdl" || fail "HYCOM layout"
grep -q 'water_temp:scale_factor = 0.001f' "$T/hycom.cdl" || fail "HYCOM packing"
grep -q 'water_temp:_FillValue = -30000s' "$T/hycom.cdl" || fail "HYCOM fill"
[ "$(grep -c 'depth = 40 ;\|lat = 463 ;\|lon = 391 ;' "$T/hycom.cdl")" -eq 3 ] || fail "HYCOM dims"
[ "$(grep -c 'z_level = 11 ;\|lat = 274 ;\|lon = 287 ;' "$T/roms.cdl")" -eq 3 ] || fail "ROMS dims"
ocast-test-agree hycom.nc water_temp gebco.nc land.geojson
ocast-test-agree roms.nc temp gebco-roms.nc land.geojson
# --size for hycom (the renderer's size benchmarks): the points over the same region and
# HYCOM's first levels; more than its 40 levels is a usage error.
ocast-synth --kind hycom --size 40x30x5 --out "$T/small.nc"
ncdump -h "$T/small.nc" > "$T/small.cdl"
[ "$(grep -c 'depth = 5 ;\|lat = 30 ;\|lon = 40 ;' "$T/small.cdl")" -eq 3 ] || fail "hycom --size dims: $(grep ' = ' "$T/small.cdl" | head -5)"
ncdump -v depth "$T/small.nc" | grep -q '^ depth = 0, 2, 4, 6, 8 ;' || fail "hycom --size levels"
expect_fail 2 "hycom takes at least 2 x 2 points and 2 to 40 levels" "$T/bad.nc" -- ocast-synth --kind hycom --size 40x30x41 --out "$T/bad.nc"
