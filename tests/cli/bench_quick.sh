# SPDX-License-Identifier: MIT
# ocast-bench --quick end to end: scenes prepared by the preprocessing library, every sweep point
# in the CSV, the charts written by gnuplot, and the accuracy facts the benchmark must show.
source "$(dirname "$0")/lib.sh"
ocast-bench --quick --out . > summary.out
for c in 1_speed_accuracy 1_speed_accuracy_warm-pool 1b_samples_accuracy 1b_samples_accuracy_warm-pool 2_fps_layers 3_error_angle 4_psnr_sf_correction; do
  [ "$(head -c 4 $c.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "$c.png is not a PNG"
done
ocast-test-validate summary.json references/*.json > /dev/null || fail "bench documents: $(ocast-test-validate summary.json references/*.json | grep INVALID)"
grep -q "## At equal accuracy (PSNR >= 40 dB), hycom25, default transfer function" summary.md || fail "summary"
python3 - <<'PY'
import csv
rows = list(csv.DictReader(open("bench.csv")))
# 3 views x 2 transfer functions x (4 uniform + 3 paper + 3 adaptive) + 2 x 6 refinement/correction
# points + 2 fine uniform, and 3 default-setting views + 1 fine uniform on each layer scene.
assert len(rows) == 3 * 2 * 10 + 2 * 6 + 2 + 2 * 4, len(rows)
def get(**k):
    return [r for r in rows if all(r[a] == b for a, b in k.items())]
for r in get(scene="hycom25", tf="default", method="adaptive", sf="16"):
    assert float(r["psnr_db"]) >= 45, r
on = get(scene="hycom25", view="oblique", tf="default", method="adaptive", sf="16")[0]
off = get(scene="hycom25", view="oblique", tf="default", method="adaptive-nocorrection", sf="16")[0]
assert float(on["psnr_db"]) > float(off["psnr_db"]) + 10, (on["psnr_db"], off["psnr_db"])
for r in get(method="adaptive", sf="4", tf="default"):
    assert float(r["psnr_db"]) >= 40, r
    assert float(r["nyquist_samples_per_ray"]) > 0, r
print("bench.csv:", len(rows), "rows")
PY
# --view: its range applies to every scene (new reference keys), its transfer function and
# camera angles are swept besides the built-in ones.
cat > v.json <<'JSON'
{"kind": "ocast-view", "format_version": "1.0.0", "camera": {"lon": 0, "lat": 0, "range_km": 1000, "heading": 40, "pitch": 60},
 "range": [14, 30], "intervals": [{"from": 0.5, "to": 0.8, "alpha": 0.4}]}
JSON
mkdir -p viewed && ocast-bench --quick --out viewed --view v.json > viewed/summary.out 2>viewed/err.log
[ "$(head -c 4 viewed/1_speed_accuracy_view.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "no chart for the view's transfer function"
python3 - <<'PY'
import csv
rows = list(csv.DictReader(open("viewed/bench.csv")))
pairs = {(r["view"], r["tf"]) for r in rows}
assert ("oblique", "view") in pairs and ("view", "default") in pairs, sorted(pairs)
print("bench --view:", len(rows), "rows, views and transfer functions", sorted(pairs))
PY
ls viewed/references | grep -q '_view[0-9a-f]\{16\}\.png$' || fail "references of a view are not keyed by it"
