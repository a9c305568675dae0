# SPDX-License-Identifier: MIT
# Figure controls (issue 13): the colour range and the nonlinear map follow --range, --range-from
# and a transfer function's range; legend placement, title and scale note; saved views
# reproduce a figure byte for byte; bad ranges, views and layouts fail with one line.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes"
H="$S/hycom/scene.json"
P="$S/probe/scene.json"  # "uniform" is 10 everywhere; no statistics, so L = 1

# centre R G B of a PNG
centre() { python3 -c "
import sys; sys.path.insert(0, '$OCAST_TESTS/cli'); from png import read_png
w, h, ch, rows = read_png(sys.argv[1]); x = (w // 2) * ch
print(*rows[h // 2][x:x + 3])" "$1"; }
# near A B: every channel of the two 'R G B' strings within 3
near() { python3 -c "
import sys; a, b = [list(map(int, s.split())) for s in sys.argv[1:3]]
sys.exit(0 if max(abs(x - y) for x, y in zip(a, b)) <= 3 else f'{a} != {b}')" "$1" "$2"; }

# 1. The range decides V = (v - MIN)/(MAX - MIN): an opaque uniform field of 10 seen from above
#    shows viridis at V' of 0, 1 and 1/2 (matplotlib's viridis: 68 1 84, 253 231 37, 33 145 140),
#    and with L = 4 at V = 1/2 the colour of V' = (4^0.5 - 1)/3 = 1/3 (49 104 142, matplotlib #31688e).
common=(--var uniform --camera 113.15,13.15,300,0,0 --width 64 --height 36 --no-legend)
top=("${common[@]}" --proxy shell --terrain off --globe off)
probe=("${top[@]}" --opacity 0-1:1)
for case in "10,20 68 1 84" "0,10 253 231 37" "9,11 33 145 140"; do
  read -r range rgb <<<"$case"
  ocast-render "$P" "${probe[@]}" --range "$range" --out "u_$range.png"
  got=$(centre "u_$range.png")
  near "$got" "$rgb" || fail "--range $range: centre $got, expected $rgb"
  ocast-reference "$P" "${common[@]}" --opacity 0-1:1 --range "$range" --out "ref_$range.png" 2>/dev/null
  near "$(centre "ref_$range.png")" "$rgb" || fail "ocast-reference --range $range: centre $(centre "ref_$range.png"), expected $rgb"
  echo "ok: --range $range -> $got (GPU), $(centre "ref_$range.png") (reference)"
done
ocast-render "$P" "${probe[@]}" --range 9,11 --nonlinear 4 --out u_L4.png
near "$(centre u_L4.png)" "49 104 142" || fail "--range 9,11 --nonlinear 4: centre $(centre u_L4.png), expected 49 104 142"
# The transfer function's range applies, and --range overrides it.
echo '{"kind": "ocast-tf", "format_version": "1.0.0", "range": [0, 10], "intervals": [{"from": 0, "to": 1, "alpha": 1}]}' > top.tf.json
ocast-render "$P" "${top[@]}" --tf top.tf.json --out tf.png
near "$(centre tf.png)" "253 231 37" || fail "tf range [0, 10]: centre $(centre tf.png)"
ocast-render "$P" "${top[@]}" --tf top.tf.json --range 10,20 --out tf_over.png
near "$(centre tf_over.png)" "68 1 84" || fail "--range over the tf's range: centre $(centre tf_over.png)"

# 2. --range-from a statistics file gives what the scene's own statistics give (the same
#    file: byte-identical), and another range changes the image.
view=(--camera 110,10,1500,330,50 --width 480 --height 270)
ocast-render "$H" "${view[@]}" --out own.png
ocast-render "$H" "${view[@]}" --range-from "$S/hycom/t.stats.json" --out from.png
cmp -s own.png from.png || fail "--range-from the scene's own statistics changed the image"
ocast-render "$H" "${view[@]}" --range 20,28 --out narrow.png
! cmp -s own.png narrow.png || fail "--range 20,28 did not change the image"

# 3. Saved views: the flags' figure and the saved view's are byte-identical; the command line
#    overrides the view; the view validates against its schema.
fig=(--var salinity --range 33.8,34.6 --opacity 0.4-0.7:0.4,0.95-1:1 --nonlinear 2 --title "Synthetic HYCOM salinity" --scale-note --exaggeration 150 --sampling paper --sf 8)
ocast-render "$H" "${view[@]}" "${fig[@]}" --legend outside-right --out flags.png --save-view saved.json
ocast-test-validate saved.json >/dev/null
[ "$(json_get saved.json 'd["range"]')" = "[33.8, 34.6]" ] || fail "saved range: $(json_get saved.json 'd["range"]')"
[ "$(json_get saved.json 'd["figure"]["legend"]')" = outside-right ] || fail "saved legend place"
ocast-render "$H" --view saved.json --out viewed.png
cmp -s flags.png viewed.png || fail "--view saved.json differs from the flags it was saved from"
ocast-render "$H" "${view[@]}" "${fig[@]}" --legend bottom-right --out flags_br.png
ocast-render "$H" --view saved.json --legend bottom-right --out viewed_br.png
cmp -s flags_br.png viewed_br.png || fail "--legend on the command line did not override the view"
# The layer step is saved too: --layer-step paper under the default function (whose own is the
# root step) comes back from the view, and differs from the default's image.
ocast-render "$H" "${view[@]}" --layer-step paper --out paper.png --save-view paper.view.json
[ "$(json_get paper.view.json 'd["method"]["layer_step"]')" = paper ] || fail "saved layer step: $(json_get paper.view.json 'd["method"]')"
ocast-render "$H" --view paper.view.json --out paper_viewed.png
cmp -s paper.png paper_viewed.png || fail "--view with layer_step paper differs from --layer-step paper"
! cmp -s paper.png own.png || fail "--layer-step paper draws the default's root step"
echo "ok: saved view reproduces the figure; the command line overrides it"

# 4. Placement: the outside legend keeps --width and leaves the data alone; a corner legend
#    changes only its corner; no legend, no change.
python3 - "$OCAST_TESTS/cli" flags.png flags_br.png <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from png import read_png
w, h, ch, out = read_png(sys.argv[2])
assert (w, h) == (480, 270), (w, h)
strip = [out[y][x * ch:x * ch + 3] for y in range(h) for x in range(480 - 184, 480)]
bright = sum(1 for p in strip if max(p) > 150)
assert bright > 500, f"outside-right: {bright} bright pixels in the strip, expected the legend"
w, h, ch, br = read_png(sys.argv[3])
assert (w, h) == (480, 270)
print(f"ok: outside-right strip has {bright} bright pixels")
PY
ocast-render "$H" "${view[@]}" --legend off --out off.png
ocast-render "$H" "${view[@]}" --legend top-right --out tr.png
python3 - "$OCAST_TESTS/cli" off.png tr.png <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from png import read_png
_, _, ch, a = read_png(sys.argv[2])
w, h, _, b = read_png(sys.argv[3])
diff = [(x, y) for y in range(h) for x in range(w) if a[y][x * ch:x * ch + 3] != b[y][x * ch:x * ch + 3]]
assert diff, "top-right legend drew nothing"
assert min(x for x, _ in diff) >= w // 3 and max(y for _, y in diff) < 0.6 * h, f"top-right legend reached {min(diff)} / {max(diff, key=lambda p: p[1])}"
print(f"ok: top-right legend changed {len(diff)} pixels, all in the top-right part")
PY

# 5. Bad input: one line, exit code, no output.
expect_fail 2 "--range 5,5: MIN 5" o.png -- ocast-render "$H" --range 5,5 --out o.png
expect_fail 2 "--range MAX: 'x' is not a number" o.png -- ocast-render "$H" --range 1,x --out o.png
expect_fail 2 "--range 7: expected MIN,MAX" o.png -- ocast-render "$H" --range 7 --out o.png
expect_fail 2 "--legend outside-right: the image needs --width >= 344" o.png -- ocast-render "$H" --legend outside-right --width 300 --out o.png
expect_fail 2 "--legend: " o.png -- ocast-render "$H" --legend middle --out o.png
echo '{"kind": "ocast-view", "format_version": "1.0.0", "camera": {"lon": 110, "lat": 10, "range_km": -5, "heading": 0, "pitch": 0}}' > bad_view.json
expect_fail 8 "bad_view.json: " o.png -- ocast-render "$H" --view bad_view.json --out o.png
expect_fail 8 "bad_view.json: " o.png -- ocast-reference "$H" --view bad_view.json --out o.png
echo '{"kind": "ocast-view", "format_version": "1.0.0", "range": [30, 20]}' > rev_view.json
expect_fail 8 "rev_view.json: range: MIN 30" o.png -- ocast-render "$H" --view rev_view.json --out o.png
echo '{"kind": "ocast-tf", "format_version": "1.0.0", "range": [3, 3], "intervals": [{"from": 0, "to": 1, "alpha": 1}]}' > rev_tf.json
expect_fail 8 "rev_tf.json: range: MIN 3" o.png -- ocast-render "$H" --tf rev_tf.json --out o.png
expect_fail 8 "scene.json: " o.png -- ocast-render "$H" --range-from "$H" --out o.png
expect_fail 3 "missing.json" o.png -- ocast-render "$H" --view missing.json --out o.png
