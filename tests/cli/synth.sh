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
