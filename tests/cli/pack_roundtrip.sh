# SPDX-License-Identifier: MIT
# ocast-pack on the synthetic HYCOM (packed shorts) and ROMS (negative heights, descending
# latitude) files: every cell decodes to the source within the reported error.
source "$(dirname "$0")/lib.sh"
ocast-pack "$SYNTH/hycom.nc" --var water_temp --out hycom_t.png
ocast-test-validate hycom_t.png.json
ocast-test-roundtrip hycom_t.png.json "$SYNTH/hycom.nc" water_temp
[ "$(json_get hycom_t.png.json 'd["texture"]["layers"]')" = 40 ] || fail "40 layers"
ocast-pack "$SYNTH/hycom.nc" --var sea_water_salinity --depth-max 300 --region 105,0,120,20 --out hycom_s.png
ocast-test-validate hycom_s.png.json
ocast-test-roundtrip hycom_s.png.json "$SYNTH/hycom.nc" salinity
[ "$(json_get hycom_s.png.json 'len(d["grid"]["depths_m"])')" = 25 ] || fail "25 layers down to 300 m"
ocast-pack "$SYNTH/roms.nc" --var temp --out roms_t.png
ocast-test-validate roms_t.png.json
ocast-test-roundtrip roms_t.png.json "$SYNTH/roms.nc" temp
[ "$(json_get roms_t.png.json 'd["grid"]["depths_m"][-1]')" = 120.0 ] || fail "ROMS heights became depths"
[ "$(json_get roms_t.png.json 'd["grid"]["lat"]["step"] < 0')" = True ] || fail "north first"
