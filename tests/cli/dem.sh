# SPDX-License-Identifier: MIT
source "$(dirname "$0")/lib.sh"
# No resampling: every pixel decodes to the source (GEBCO-like short elevation(lat, lon), lat ascending).
ocast-dem "$SYNTH/gebco-roms.nc" --region 117.6,31.9,127.1,41 --max-size 4096 --out full.png
ocast-test-validate full.png.json
[ "$(json_get full.png.json 'd["resampling"]["method"]')" = none ] || fail "no resampling expected"
ocast-test-roundtrip full.png.json "$SYNTH/gebco-roms.nc" elevation
# Area averaging to at most 256 px keeps the mean elevation.
ocast-dem "$SYNTH/gebco-roms.nc" --region 117.6,31.9,127.1,41 --max-size 256 --out small.png
[ "$(json_get small.png.json 'max(d["texture"]["width"], d["texture"]["height"]) <= 256')" = True ] || fail "max-size"
[ "$(json_get small.png.json 'd["resampling"]["method"]')" = area-average ] || fail "area-average"
PYTHONPATH="$OCAST_TESTS/cli" python3 - full.png.json small.png.json <<'PY'
import json, sys
from png import read_png
def mean(desc):
    t = json.load(open(desc))["texture"]
    w, h, ch, rows = read_png(t["path"])
    vals = [t["min"] + ((r[4*i] << 16 | r[4*i+1] << 8 | r[4*i+2]) / 16777215.0) * (t["max"] - t["min"])
            for r in rows for i in range(w) if r[4*i+3] == 255]
    return sum(vals) / len(vals), len(vals)
m_full, n_full = mean(sys.argv[1]); m_small, n_small = mean(sys.argv[2])
print(f"mean elevation: full {m_full:.3f} m over {n_full} px, averaged {m_small:.3f} m over {n_small} px")
assert abs(m_full - m_small) < 0.5, "area averaging should keep the mean"
PY
# Real relief: ETOPO20 (ferret-datasets) over the South China Sea.
ocast-dem "$OCAST_ETOPO20" --region 98.8,-9,130,28 --out etopo.png
ocast-test-validate etopo.png.json
[ "$(json_get etopo.png.json 'd["texture"]["min"] < -5000 and d["texture"]["max"] > 2000')" = True ] || fail "etopo range"
# Across the antimeridian (Fiji), from a 20.17..380.17 axis with a duplicated meridian.
ocast-dem "$OCAST_ETOPO20" --region 175,-25,-175,-10 --out fiji.png
# The crop holds every pixel touching 175E..185E plus one neighbour: centres within 1.5 pixels
# outside (30 pixels have their centres inside; ETOPO20's pixel is 0.3333333 degrees, so 33).
python3 - fiji.png.json <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))["grid"]["lon"]
x0, dx = g["first"] % 360, g["step"]
x1 = x0 + dx * (g["count"] - 1)
assert 175 - 1.5 * dx < x0 < 175 - dx / 2 and 185 + dx / 2 < x1 < 185 + 1.5 * dx, (x0, x1, dx)
assert g["count"] == 33, g
PY
