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
# Samples at the PSNR target: recomputed from the CSV, the last point below the target and the
# first from which every point passes it, interpolated in log samples.
import json, math
checked = 0
for e in json.load(open("summary.json"))["equal_psnr"]:
    for key, methods in (("adaptive_samples_at_target", ("adaptive",)), ("uniform_samples_at_target", ("uniform", "uniform-fine"))):
        pts = sorted((float(r["samples_per_ray_mean"]), float(r["psnr_db"])) for r in rows
                     if r["scene"] == "hycom25" and r["view"] == e["view"] and r["tf"] == e["tf"] and r["method"] in methods)
        T = e["psnr_target"]
        if pts[-1][1] < T:
            assert key not in e, (e, pts)
            continue
        i = len(pts) - 1
        while i > 0 and pts[i - 1][1] >= T:
            i -= 1
        c = e[key]
        assert c["upper_bound"] == (i == 0), (e, pts)
        if i == 0:
            want = pts[0][0]
        else:
            (s0, q0), (s1, q1) = pts[i - 1], pts[i]
            want = math.exp(math.log(s0) + (T - q0) / (q1 - q0) * (math.log(s1) - math.log(s0)))
            assert s0 < c["samples"] <= s1, (c, pts)
        assert abs(c["samples"] - want) <= 1e-3 * want, (c, want)
        checked += 1
assert checked >= 6, checked
PY
# --view: its range applies to every scene (new reference keys), its transfer function and
# camera angles are swept besides the built-in ones.
cat > v.json <<'JSON'
{"kind": "ocast-view", "format_version": "1.0.0", "camera": {"lon": 0, "lat": 0, "range_km": 1000, "heading": 40, "pitch": 60},
 "range": [14, 30], "intervals": [{"from": 0.5, "to": 0.8, "alpha": 0.4}]}
JSON
mkdir -p viewed && ocast-bench --quick --out viewed --view v.json --peer off > viewed/summary.out 2>viewed/err.log
[ "$(head -c 4 viewed/1_speed_accuracy_view.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "no chart for the view's transfer function"
python3 - <<'PY'
import csv
rows = list(csv.DictReader(open("viewed/bench.csv")))
pairs = {(r["view"], r["tf"]) for r in rows}
assert ("oblique", "view") in pairs and ("view", "default") in pairs, sorted(pairs)
print("bench --view:", len(rows), "rows, views and transfer functions", sorted(pairs))
PY
ls viewed/references | grep -q '_view[0-9a-f]\{16\}_s[0-9]*\.png$' || fail "references of a view are not keyed by it"
# The side-by-side with VTK's GPU ray caster (python3-vtk9 from tools/install-deps.sh): both
# renderers measured in this run at 320x180 on the main scene, with consistent per-pixel and
# per-sample costs and a VTK image that shows the volume.
python3 - <<'PY'
import json
p = json.load(open("summary.json"))["peer"]
assert "vtk" in p, p["note"]
for side in ("ours", "ours_defaults", "vtk"):
    s = p[side]
    assert s["frame_ms"] > 0 and s["covered_pixels"] > 1000 and s["samples_per_ray"] > 5, (side, s)
    assert abs(s["us_per_pixel"] - 1e3 * s["frame_ms"] / s["covered_pixels"]) < 1e-6 * s["us_per_pixel"], (side, s)
# The box fills a share of the image comparable to the proxy's (the same camera range and field of view).
assert 0.5 < p["vtk"]["covered_pixels"] / p["ours"]["covered_pixels"] < 2, p
assert abs(p["pixel_ratio"] - p["ours"]["us_per_pixel"] / p["vtk"]["us_per_pixel"]) < 1e-9 * p["pixel_ratio"], p
print("peer:", {k: round(v["us_per_pixel"], 2) for k, v in p.items() if isinstance(v, dict) and "us_per_pixel" in v}, "us per pixel")
# At equal accuracy: each renderer's sweep against its own converged image. VTK's error falls
# as its sample distance shrinks (first order in the step); its own distance is the sweep's 1;
# ocast-render's default sf 4 is nearer its converged image than sf 1/16; and the equal-accuracy
# frame lies within ocast-render's sweep at the PSNR VTK reaches.
a = p["accuracy"]
vtk = a["vtk"]
assert [x["distance_factor"] for x in vtk] == [4, 2, 1, 0.5, 0.25], vtk
assert all(x["psnr"] < y["psnr"] for x, y in zip(vtk, vtk[1:])), vtk
assert vtk[2]["psnr"] == a["vtk_psnr"] and 30 < a["vtk_psnr"] < 80, a
assert abs(vtk[-1]["samples_per_ray"] / vtk[0]["samples_per_ray"] - 16) < 1e-9, vtk
ours = a["ours"]
assert [x["sf"] for x in ours] == [0.0625, 0.125, 0.25, 0.5, 1, 2, 4], ours
assert ours[-1]["psnr"] > ours[0]["psnr"] + 6 and ours[-1]["samples_per_ray"] > 4 * ours[0]["samples_per_ray"], ours
assert ours[-1]["frame_ms"] == p["ours"]["frame_ms"], (ours[-1], p["ours"])
if "equal" in a:
    e = a["equal"]
    times = [x["frame_ms"] for x in ours]
    assert e["psnr"] == a["vtk_psnr"] and min(times) <= e["frame_ms"] <= max(times), (e, times)
    assert abs(e["pixel_ratio"] - (e["frame_ms"] / p["ours"]["covered_pixels"]) / (p["vtk"]["frame_ms"] / p["vtk"]["covered_pixels"])) < 1e-9, e
    print("equal accuracy:", round(a["vtk_psnr"], 2), "dB, ocast-render / VTK per covered pixel", round(e["pixel_ratio"], 2))
else:
    assert all(x["psnr"] < a["vtk_psnr"] for x in ours), a
# The defaults (terrain and globe drawn) swept the same way: converging as sf grows, their sf 4
# the frame measured as ours_defaults, and the equal-accuracy frame within their sweep.
d = a["defaults"]
assert [x["sf"] for x in d] == [x["sf"] for x in ours], d
assert d[-1]["psnr"] > d[0]["psnr"] + 6 and d[-1]["frame_ms"] == p["ours_defaults"]["frame_ms"], (d, p["ours_defaults"])
if "equal_defaults" in a:
    e = a["equal_defaults"]
    times = [x["frame_ms"] for x in d]
    assert e["psnr"] == a["vtk_psnr"] and min(times) <= e["frame_ms"] <= max(times), (e, times)
    assert abs(e["pixel_ratio"] - (e["frame_ms"] / p["ours_defaults"]["covered_pixels"]) / (p["vtk"]["frame_ms"] / p["vtk"]["covered_pixels"])) < 1e-9, e
PY
[ "$(head -c 4 6_peer_accuracy.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "no cost-against-accuracy chart"
grep -q "## Against VTK's GPU ray caster (320x180" summary.md || fail "no VTK section in summary.md"
[ "$(head -c 4 peer/vtk.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "no VTK image"
python3 -c "import json; assert 'peer' not in json.load(open('viewed/summary.json'))" || fail "--peer off still measured the peer"
set +e; ocast-bench --quick --out bad --peer 320x180x 2> bad.err; rc=$?; set -e
[ $rc = 2 ] && grep -q -- "--peer: expected WxH" bad.err || fail "--peer 320x180x: exit $rc, $(cat bad.err)"
