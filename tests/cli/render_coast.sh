# SPDX-License-Identifier: MIT
# The minimal proxy on real data keeps everything the reference draws: the South China Sea
# example (Levitus 1 degree, ETOPO5, Natural Earth 10m, all from packages) through its Makefile,
# then the renderer with the minimal proxy and with the shell against ocast-reference at sf 20.
# Before the proxy took the data's bilinear reach and a coast margin, the minimal proxy gave
# 28.8 dB here against the shell's 58.8 (half a cell of water along every coast was outside it).
# Then the coasts the data draw themselves (no DEM), where a step meets them (below).
source "$(dirname "$0")/lib.sh"
EX="$(cd "$(dirname "$0")/../../examples/south-china-sea" && pwd)"
make -s -C "$EX" OUT="$T/scs" BIN="$OCAST_BIN" RBIN="$OCAST_RENDER_BIN" "$T/scs/scene.json" > make.log 2>&1 || fail "make: $(tail -3 make.log)"
S="$T/scs/scene.json"
view=(--width 160 --height 90 --no-legend)
ocast-reference "$S" "${view[@]}" --out ref.png
ocast-render "$S" "${view[@]}" --terrain off --globe off --sf 20 --out minimal.png
ocast-render "$S" "${view[@]}" --terrain off --globe off --sf 20 --proxy shell --out shell.png
ocast-compare minimal.png ref.png --json-out minimal.json > /dev/null
ocast-compare shell.png ref.png --json-out shell.json > /dev/null
ocast-compare minimal.png shell.png --json-out same.json > /dev/null
python3 - "$T/scs/proxy.ply.json" <<'PY' || fail "minimal proxy against the shell and the reference"
import json, sys
m, s, same = (json.load(open(f)) for f in ("minimal.json", "shell.json", "same.json"))
proxy = json.load(open(sys.argv[1]))
print(f"South China Sea (Levitus, ETOPO5, NE 10m), sf 20 against ocast-reference: minimal proxy {m['psnr']:.2f} dB, "
      f"shell {s['psnr']:.2f} dB; proxy volume {proxy['volume_ratio']:.3f} of the double shell, coast margin {proxy['land']['coast_margin_deg']:.4f} deg")
assert m["psnr"] >= 55, m
# The two images are one: at most one 8-bit level apart in a few pixels (measured 83.0 dB, and
# 70.17 against 70.44 dB from the reference: such levels moved the two by up to 0.27 dB).
assert same["psnr"] >= 75 and same["max_error"] <= 2 / 255, same
assert m["psnr"] >= s["psnr"] - 0.5, (m, s)
assert proxy["volume_ratio"] < 0.7, proxy["volume_ratio"]  # still far smaller than the shell
# Default margin: one DEM pixel plus the coast's simplification (a quarter of Levitus's cell).
assert abs(proxy["land"]["coast_margin_deg"] - (1 / 12 + 0.25)) < 1e-9, proxy["land"]
PY

# Where the data's own cells end the water (no DEM: land and the seabed are the cells Levitus
# leaves empty), the water's end and start within a step are found by halving it towards the
# gap (raycast.frag, edge_split and start_split). North Atlantic 80W-0, 0-60N, 0-5000 m through
# the shell, the default step, against ocast-reference: measured 66.03 dB; 64.43 with the end
# alone, 59.75 with the trapezoid's half step at both.
ocast-depthid "$OCAST_LEVITUS" --var TEMP --depth-max 5000 --out natl_depth.png 2>/dev/null
ocast-pack "$OCAST_LEVITUS" --var TEMP --region -80,0,0,60 --depth-max 5000 --out natl.png 2>/dev/null
ocast-manifest natl.png.json natl_depth.png.json --out natl.json 2>/dev/null
natl=(--width 320 --height 180 --no-legend)
ocast-reference natl.json "${natl[@]}" --out natl_ref.png 2>/dev/null
ocast-render natl.json "${natl[@]}" --proxy shell --terrain off --globe off --out natl_render.png 2>/dev/null
d=$(ocast-compare natl_render.png natl_ref.png --json-out natl_cmp.json | head -1)
echo "North Atlantic (Levitus, no DEM) at the default step against ocast-reference: $d"
[ "$(json_get natl_cmp.json 'int(d["psnr"] >= 65)')" = 1 ] || fail "the water's end and start at the data's own coasts: $d"
# The same through the minimal proxy, cut at Natural Earth 110m with no DEM: its bottom must reach
# the layer below each column's deepest valid one, where the water ends (at that layer itself it
# cut off the last interval, up to 500 m of Levitus's deep water: 44.94 dB against the shell's
# 66.03; measured since 65.77).
NE110=/usr/local/share/oceancast/world-atlas/land-110m.json
[ -r "$NE110" ] || fail "missing $NE110 (tools/install-deps.sh installs world-atlas)"
ocast-proxy --land "$NE110" --region -80,0,0,60 --pack natl.png.json --out natl_proxy.ply 2>/dev/null
ocast-manifest natl.png.json natl_depth.png.json natl_proxy.ply.json --out natl_minimal.json 2>/dev/null
ocast-render natl_minimal.json "${natl[@]}" --terrain off --globe off --out natl_minimal.png 2>/dev/null
m=$(ocast-compare natl_minimal.png natl_ref.png --json-out natl_minimal_cmp.json | head -1)
echo "the same through the minimal proxy (Natural Earth 110m, no DEM): $m"
[ "$(json_get natl_minimal_cmp.json "int(d['psnr'] >= $(json_get natl_cmp.json 'd["psnr"]') - 1)")" = 1 ] ||
  fail "the minimal proxy without a DEM loses water the shell draws: $m against the shell's $d"
# Round Antarctica (Levitus SALT, 50-90S, 0-2000 m, no DEM), seen from 1500 km over 65S 60E at
# pitch 45: rays under the coast cross a deep column's water just above the last layer, between
# a gap and the rock below it (through the shell) or the ray's exit (through the minimal proxy),
# where no sample lay: the searches from a gap to rock and to the exit (raycast.frag, start_split
# and exit_probe) find it. Measured against the reference at 160x90: 47.53 and 49.33 dB without
# them, 53.98 and 56.44 with them.
ocast-pack "$OCAST_LEVITUS" --var SALT --region -180,-90,180,-50 --depth-max 2000 --out ant.png 2>/dev/null
ocast-depthid "$OCAST_LEVITUS" --var SALT --depth-max 2000 --out ant_depth.png 2>/dev/null
ocast-proxy --land "$NE110" --region -180,-90,180,-50 --depth-max 2000 --pack ant.png.json --out ant_proxy.ply 2>/dev/null
ocast-manifest ant.png.json ant_depth.png.json ant_proxy.ply.json --out ant.json 2>/dev/null
ant=(--width 160 --height 90 --no-legend --camera 60,-65,1500,0,45)
ocast-reference ant.json "${ant[@]}" --out ant_ref.png 2>/dev/null
for proxy in shell minimal; do
  ocast-render ant.json "${ant[@]}" --proxy $proxy --terrain off --globe off --out ant_$proxy.png 2>/dev/null
  a=$(ocast-compare ant_$proxy.png ant_ref.png --json-out ant_$proxy.json | head -1)
  echo "Antarctica (Levitus SALT, no DEM), $proxy proxy, the default step against ocast-reference: $a"
  [ "$(json_get ant_$proxy.json 'int(d["psnr"] >= 52)')" = 1 ] || fail "water under the Antarctic coast between a gap and the rock or the exit: $a"
done
# The image's top rows are rays that leave through the data's north edge (50S) some 130 m down.
# The shell's wall there stands a little north of the data, so a sample past the edge ended no
# water (19 pixels of those rows 3 to 5 levels darker than the reference) and the last sample's
# step, which kept all the water to the ray's exit, counted the strip outside the data as water
# (22 pixels 3 to 5 levels brighter), where the minimal proxy's wall is the edge and has none.
# Now a sample past the edge ends the water as a gap does (raycast.frag, edge_split) and the
# last step ends at the data's edge (data_reach): none.
PYTHONPATH="$OCAST_TESTS/cli" python3 - ant_shell.png ant_ref.png <<'PY' || fail "the shell counts water past the data's north edge"
import sys
from png import read_png
w, h, ch, a = read_png(sys.argv[1])
_, _, cr, b = read_png(sys.argv[2])
off = sum(1 for y in range(20) for x in range(w) if max(abs(a[y][x * ch + i] - b[y][x * cr + i]) for i in range(3)) > 2)
print(f"Antarctica through the shell, rays leaving the data's north edge: {off} pixels more than 2 levels off")
sys.exit(off > 4)
PY
# Under the coast a ray can also cross the corner of a valid cell's reach between two gaps a step
# apart, from which no search starts: traced, water at 1,441-1,498 m between a gap outside the
# reach and one below the 1,500 m layer. Without a DEM a gap's step ends just past the box of
# cells it read (raycast.frag, GAP_BOX): against the reference at 64 sub-steps 58.31 and 59.19 dB
# without it (shell, minimal), 63.48 and 64.16 with it.
ocast-reference ant.json "${ant[@]}" --substeps 64 --out ant_ref64.png 2>/dev/null
for proxy in shell minimal; do
  a=$(ocast-compare ant_$proxy.png ant_ref64.png --json-out ant64_$proxy.json | head -1)
  echo "Antarctica, $proxy proxy, against 64 sub-steps: $a"
  [ "$(json_get ant64_$proxy.json 'int(d["psnr"] >= 61)')" = 1 ] || fail "water across a reach's corner between two gaps: $a"
done
# The default function's layer step (--layer-step auto: root under one constant opacity): its D_n
# is sqrt(D_n) times the mean of the intervals' square roots, so Levitus's 10 m top layers take
# fewer samples and its 500 m deep ones more. Antarctica through the shell at the default sf 4,
# against 64 sub-steps: measured 65.01 dB with 66.0 samples per ray, the paper's D_n 63.48 with
# 69.3. Under an interval function auto keeps the paper's.
for step in auto paper; do
  ocast-render ant.json "${ant[@]}" --proxy shell --terrain off --globe off --layer-step $step --out ant_step_$step.png --stats-json ant_step_$step.json 2>/dev/null
  ocast-compare ant_step_$step.png ant_ref64.png --json-out ant_step_cmp_$step.json > /dev/null
done
ocast-render ant.json "${ant[@]}" --proxy shell --terrain off --globe off --opacity 0.9-1:1 --stats-json ant_step_warm.json --out ant_step_warm.png 2>/dev/null
python3 - <<'PY' || fail "the root layer step under the default function: $(cat ant_step_cmp_auto.json ant_step_cmp_paper.json)"
import json
auto, paper, warm = (json.load(open(f"ant_step_{n}.json")) for n in ("auto", "paper", "warm"))
ca, cp = (json.load(open(f"ant_step_cmp_{n}.json"))["psnr"] for n in ("auto", "paper"))
assert (auto["layer_step"], paper["layer_step"], warm["layer_step"]) == ("root", "paper", "paper"), (auto["layer_step"], paper["layer_step"], warm["layer_step"])
sa, sp = auto["samples_per_ray"]["mean"], paper["samples_per_ray"]["mean"]
assert ca >= cp + 1.0 and sa < sp, (ca, cp, sa, sp)
print(f"Antarctica, the root layer step: {ca:.2f} dB with {sa:.1f} samples per ray, the paper's D_n {cp:.2f} with {sp:.1f}")
PY
echo "ok: the minimal proxy draws what the shell draws on the South China Sea example; the data's own coasts converge"
