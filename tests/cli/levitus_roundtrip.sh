# SPDX-License-Identifier: MIT
# Real data: NOAA's Levitus climatology (Debian ferret-datasets), longitudes 20.5..379.5.
source "$(dirname "$0")/lib.sh"
L="$OCAST_LEVITUS"
[ -r "$L" ] || fail "missing $L (install ferret-datasets)"
ocast-pack "$L" --var TEMP --region 98.8,-9,130,28 --depth-max 300 --out scs.png
ocast-test-roundtrip scs.png.json "$L" TEMP
# Across the antimeridian: 170E..170W.
ocast-pack "$L" --var TEMP --region 170,-30,-170,30 --out anti.png
ocast-test-roundtrip anti.png.json "$L" TEMP
[ "$(json_get anti.png.json 'd["grid"]["lon"]["count"], d["grid"]["lon"]["first"]')" = "(20, 170.5)" ] || fail "antimeridian grid"
# Given in -180..180 across the source's own seam at 20.5 (source indices 310..359 then 0..9).
ocast-pack "$L" --var SALT --region -30,-10,30,10 --out seam.png
ocast-test-roundtrip seam.png.json "$L" SALT
[ "$(json_get seam.png.json 'd["grid"]["lon"]["count"], d["grid"]["lon"]["first"]')" = "(60, -29.5)" ] || fail "seam grid"
# Missing cells have A = 0 (the check above verifies each); there are some on land here.
[ "$(json_get seam.png.json 'd["quantization"]["missing_cells"] > 0')" = True ] || fail "land cells"
for f in *.json; do ocast-test-validate "$f"; done
