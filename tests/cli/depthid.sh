# SPDX-License-Identifier: MIT
source "$(dirname "$0")/lib.sh"
ocast-depthid "$SYNTH/hycom.nc" --out d.png
ocast-test-validate d.png.json
[ "$(json_get d.png.json 'd["texture"]["width"], d["texture"]["interval_unit_m"], len(d["depths_m"])')" = "(5001, 0.1, 40)" ] || fail "hycom depthid"
ocast-depthid "$SYNTH/hycom.nc" --depth-max 300 --resolution 0.5 --out d300.png
[ "$(json_get d300.png.json 'd["texture"]["width"], len(d["depths_m"]), d["depths_m"][-1]')" = "(601, 25, 300.0)" ] || fail "0.5 m texels"
# Texel values, decoded from the PNG with Python's zlib (independent of OpenImageIO).
PYTHONPATH="$OCAST_TESTS/cli" python3 - d300.png <<'PY'
import sys
from png import read_png
w, h, ch, rows = read_png(sys.argv[1])
assert (w, h, ch) == (601, 1, 3), (w, h, ch)
row = rows[0]
t = lambda i: (row[3*i], (row[3*i+1] << 8 | row[3*i+2]) / 10)
assert t(0) == (0, 2.0), t(0)
assert t(3) == (0, 2.0) and t(4) == (1, 2.0), (t(3), t(4))   # 1.5 m and 2.0 m
assert t(200) == (19, 25.0), t(200)                           # 100 m -> layer 19, next at 125 m
assert t(600) == (24, 50.0), t(600)                           # 300 m, last interval repeats
print("depthid texels ok")
PY
ocast-depthid "$OCAST_LEVITUS" --out lev.png
[ "$(json_get lev.png.json 'len(d["depths_m"]), d["depths_m"][-1]')" = "(20, 5000.0)" ] || fail "levitus layers"
