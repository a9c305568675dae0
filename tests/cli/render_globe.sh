# SPDX-License-Identifier: MIT
# A volume round the globe, on data we did not make: Levitus temperature north of 60N packed
# twice, once -180..180 (seam at the antimeridian) and once 0..360 (seam at Greenwich).
# - The seam: both scenes must draw the same picture at 180E and at 0E. While the seam sat one
#   degree west of the data, -180..180 lost its last column (179-180E: a dark strip; the two
#   framings were 31.9 dB apart over 180E), and the other scene lost 359-360E.
# - Bricks across the seam: capped at 100 texels the volume is 90 x 8 blocks of 4 x 4; a
#   close-up over 180E sees columns on both sides of the seam, drawn from bricks of single cells
#   on both (measured: the uncapped image exactly; 18.6 dB without bricks).
# - Round the pole every column is seen: capped at 64 texels (6 x 6 blocks) the view asks for
#   the bricks all round it, and gives the uncapped image (measured: exactly; 24.0 dB without).
# - Streaming: a flight east uploads only the bricks new to each frame (1 of 37 in the second);
#   zooming in, the pool grows (20, 20, 40 slots) and keeps what it held.
# - Transfer-function skipping in bricks: the warm pool takes fewer samples, the same picture.
# - The whole globe against ocast-reference, through the double shell and through the minimal
#   proxy (Natural Earth 110m, no DEM): the shell's top above the sea at the equator, and the
#   water the data has beyond the coast file's coast kept by a margin of 1.5 data cells.
# - The data's edge round the pole on NOAA's 2-degree atlas, capped: the uncapped image.
# - A ray under the shell and back up through it on the far side, capped: the band above the
#   last layer against the reference.
# - A hidden sample's step ends just past its box's layer bound: the band under the South
#   Indian Ocean against the reference at sf 1 and 4.
# - The limb, capped: every pixel near it asks for its bricks, not every 4th.
# - Levels: the whole globe packed and capped at 32 texels (blocks of 12 x 12) seen at 160 x 90
#   from 40,000 km asks for blocks of 2 x 2 (a cell is less than a pixel), from 12,000 km for
#   single cells (measured: 37 bricks, the uncapped image exactly, 21.8 dB without bricks); a
#   pool of 16 draws that view from 6 of single cells (the nearest) and 10 of 2 x 2 (37.5 dB;
#   coarsening every brick alike gave 11 of 2 x 2, 29.7 dB): coarser, never a hole.
source "$(dirname "$0")/lib.sh"
LEVITUS="$OCAST_LEVITUS"
[ -r "$LEVITUS" ] || fail "missing $LEVITUS (tools/install-deps.sh installs ferret-datasets)"
ocast-depthid "$LEVITUS" --var TEMP --depth-max 1000 --out depth.png 2>/dev/null
for frame in "am -180,60,180,90" "gw 0,60,360,90"; do
  set -- $frame
  ocast-pack "$LEVITUS" --var TEMP --region "$2" --depth-max 1000 --out "$1.png" 2>/dev/null
  ocast-manifest "$1.png.json" depth.png.json --out "$1.json" 2>/dev/null
done
common=(--width 160 --height 90 --no-legend --terrain off --globe off --proxy shell)
for lon in 180 0; do
  for f in am gw; do ocast-render "$f.json" "${common[@]}" --camera "$lon,75,800,0,0" --out "seam$lon-$f.png" 2>/dev/null; done
  d=$(ocast-compare "seam$lon-am.png" "seam$lon-gw.png" --json-out "seam$lon.json" | head -1)
  echo "view over ${lon}E, -180..180 against 0..360: $d"
  python3 -c "import json,sys; p = json.load(open(sys.argv[1]))['psnr']; sys.exit(0 if p >= 60 else 1)" "seam$lon.json" ||
    fail "the two framings of the globe differ over ${lon}E: $d"
done

close=("${common[@]}" --camera 180,75,800,0,0)
ocast-render am.json "${close[@]}" --out close_full.png 2>/dev/null
ocast-render am.json "${close[@]}" --max-texture 100 --out close_win.png --stats-json close_win.json 2> close_win.err
ocast-render am.json "${close[@]}" --max-texture 100 --bricks off --out close_off.png 2>/dev/null
grep -q "the view's cells as [0-9]* bricks of 32 x 32 ([0-9]* of blocks 1 x 1;" close_win.err || fail "no bricks message: $(cat close_win.err)"
ocast-compare close_win.png close_full.png --json-out close_win_cmp.json > /dev/null
ocast-compare close_off.png close_full.png --json-out close_off_cmp.json > /dev/null
pole=("${common[@]}" --camera 0,90,1500,0,0)
ocast-render am.json "${pole[@]}" --out pole_full.png 2>/dev/null
ocast-render am.json "${pole[@]}" --max-texture 64 --out pole.png --stats-json pole.json 2>/dev/null
ocast-render am.json "${pole[@]}" --max-texture 64 --bricks off --out pole_off.png 2>/dev/null
ocast-compare pole.png pole_full.png --json-out pole_cmp.json > /dev/null
ocast-compare pole_off.png pole_full.png --json-out pole_off_cmp.json > /dev/null
ocast-test-validate close_win.json pole.json
# The whole globe: levels and the pool's size.
ocast-pack "$LEVITUS" --var TEMP --region -180,-90,180,90 --depth-max 1000 --out globe.png 2>/dev/null
ocast-manifest globe.png.json depth.png.json --out globe.json 2>/dev/null
base=(--width 160 --height 90 --no-legend --proxy shell)
# Against ocast-reference (PSNR >= 45 dB), the far side seen through the Earth and the limb
# included, through two proxies:
# - the double shell: its top must stay above the sea at the equator (it dipped 7.6 km under it,
#   75 m of water at x100: 32.3 and 19.4 dB; measured since 59.4 and 50.1);
# - the minimal proxy, cut at Natural Earth 110m's coast with no DEM: the coast margin is 1.5 data
#   cells plus the simplification (1.75 degrees), so the water the 1 degree data has beyond the
#   file's coast stays in (cut at the coast: 30.0 and 24.2 dB; one cell 55.4 and 49.8, then 62.1
#   and 49.8 with the bottom where the water ends, below; measured since 62.4 and 49.8).
# The reference does not read the proxy: one reference picture serves both.
NE=/usr/local/share/oceancast/world-atlas/land-110m.json
[ -r "$NE" ] || fail "missing $NE (tools/install-deps.sh installs world-atlas)"
ocast-proxy --land "$NE" --region -180,-90,180,90 --depth-max 1000 --pack globe.png.json --out globe_proxy.ply 2>/dev/null
ocast-manifest globe.png.json depth.png.json globe_proxy.ply.json --out globe_minimal.json 2>/dev/null
[ "$(json_get globe_proxy.ply.json 'int(abs(d["land"]["coast_margin_deg"] - 1.75) < 1e-9)')" = 1 ] ||
  fail "coast margin without a DEM: $(json_get globe_proxy.ply.json 'd["land"]["coast_margin_deg"]')"
for tf in default,0-1:0.02 warm,0.85-1:1 band,0.5-0.8:0.3; do
  IFS=, read -r name op <<< "$tf"
  view=(--width 160 --height 90 --no-legend --camera 150,0,12000,0,0 --opacity "$op")
  ocast-reference globe.json "${view[@]}" --out "ref_$name.png" 2>/dev/null
  for proxy in shell minimal; do
    scene=globe.json
    [ "$proxy" = minimal ] && scene=globe_minimal.json
    ocast-render "$scene" "${view[@]}" --proxy "$proxy" --terrain off --globe off --out "vsref_${proxy}_$name.png" 2>/dev/null
    d=$(ocast-compare "vsref_${proxy}_$name.png" "ref_$name.png" --json-out "vsref_${proxy}_$name.json" | head -1)
    echo "the whole globe, $proxy proxy, against the reference, $name transfer function: $d"
    [ "$(json_get "vsref_${proxy}_$name.json" 'int(d["psnr"] >= 45)')" = 1 ] ||
      fail "the whole globe through the $proxy proxy is far from the reference ($name): $d"
  done
done
# The band: one ray stepped from a gap (no valid cell round it) into a macrocell the band hides,
# over 141 m of in-band water on the Sunda shelf; start_split (raycast.frag) now searches that
# step as it does one from a gap into the water (measured: 49.91 dB, one pixel 129 levels off;
# 55.72 and 35 levels since).
[ "$(json_get vsref_shell_band.json 'int(d["psnr"] >= 53)')" = 1 ] ||
  fail "the band through the shell misses water between a gap and a hidden macrocell: $(json_get vsref_shell_band.json 'd["psnr"]') dB"
# Through the minimal proxy, within 1.5 dB of the shell: its bottom reaches the layer below each
# column's deepest valid one, where the water ends without a DEM (at that layer itself: 57.48 dB
# with the default transfer function, the shell 62.48; 62.11 with the bottom at the water's
# end), and its margin of 1.5 cells keeps the band's water off New South Wales (one cell: 49.84,
# the shell 55.72; measured since 62.40 and 55.64).
for name in default band; do
  python3 -c "import json, sys; m, s = (json.load(open(f'vsref_{p}_{sys.argv[1]}.json'))['psnr'] for p in ('minimal', 'shell')); assert m >= s - 1.5, (m, s)" "$name" ||
    fail "the globe through the minimal proxy loses water the shell draws ($name transfer function)"
done
small=("${base[@]}" --max-texture 32)
ocast-render globe.json "${small[@]}" --camera 150,0,40000,0,0 --stats-json far.json --out far.png 2>/dev/null
ocast-render globe.json "${small[@]}" --camera 150,0,12000,0,0 --stats-json grazing.json --out grazing.png 2>/dev/null
ocast-render globe.json "${small[@]}" --camera 150,0,12000,0,0 --brick-memory 1 --stats-json tight.json --out tight.png 2>/dev/null
ocast-render globe.json "${base[@]}" --camera 150,0,12000,0,0 --out grazing_full.png 2>/dev/null
ocast-render globe.json "${small[@]}" --camera 150,0,12000,0,0 --bricks off --out grazing_off.png 2>/dev/null
# The limb: from 9,000 km over 80N (pitch 20) the rays through every 4th pixel missed bricks
# that the rays between them cross near the limb, whose neighbouring rays part far; those pixels
# drew from the 12 x 12 blocks (measured: 11 pixels up to 216 levels off the uncapped image).
# Every pixel of a 4 x 4 block whose corner rays meet the shell differently now asks too.
ocast-render globe.json --width 320 --height 180 --no-legend --proxy shell --camera -175,80,9000,0,20 --out limb_full.png 2>/dev/null
ocast-render globe.json --width 320 --height 180 --no-legend --proxy shell --camera -175,80,9000,0,20 --max-texture 32 --out limb.png 2>/dev/null
d=$(ocast-test-imgdiff limb.png limb_full.png 1)
echo "the limb capped at 32, against the uncapped image: $d"
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "the limb draws from the blocks where bricks are missing: $d"
# Streaming: flying east, each frame uploads only the bricks it had not drawn, and the middle
# frame is the still image of its camera (what the pool held before does not show): byte for
# byte while a sample was water above a valid weight of 1e-6; at 1e-7 (volume.glsl's step_value)
# one pixel 1 level off, a sample at a reach's edge read at another slot's float coordinates, as
# in the zoom below. A brick left over from before would be off over its whole area.
equator_path fly.json 0,140,12000 1,160,12000
mkdir -p fly
ocast-render globe.json "${small[@]}" --camera-path fly.json --fps 2 --out fly/f_%d.png 2> fly.err
ocast-render globe.json "${small[@]}" --camera 150,0,12000,0,0 --out fly_still.png 2>/dev/null
d=$(ocast-test-imgdiff fly/f_1.png fly_still.png 0)
[ "$(echo "$d" | json_get /dev/stdin 'int(d["max"] <= 1 and d["pixels_over"] <= 2)')" = 1 ] ||
  fail "frame 1 of the flight differs from the still image of its camera: $d"
python3 - fly.err <<'PY' || fail "streaming: $(grep bricks fly.err)"
import re, sys
runs = [tuple(map(int, m)) for m in re.findall(r"as (\d+) bricks .*; (\d+) uploaded", open(sys.argv[1]).read())]
assert len(runs) == 3 and runs[0][0] == runs[0][1], runs
assert all(0 < up < n / 4 for n, up in runs[1:]), runs  # measured: 1 of 37, 1 of 34
PY
# Zooming in: the pool grows to what the frames need (20 slots for 12 and 19 bricks, then 40 for
# 37), copying what it held, and the frames that reuse copied bricks are the stills of their
# cameras: byte for byte, or within 4 levels on at most 2 pixels. A brick in another slot is read at
# other float coordinates, and the filter's 8-bit weights can then read a sample within a 512th
# of a cell of the data's edge as water in one slot and a gap in the other; the halving of the
# step into a gap (raycast.frag, kEdgeSplits) puts samples there (frame 1 with the end's
# halving alone: one pixel 3 levels off; with the start's too, byte for byte again; a brick
# copied wrong is off over its whole area).
equator_path zoom.json 0,150,40000 0.5,150,26000 1,150,12000
mkdir -p zoom
ocast-render globe.json "${small[@]}" --camera-path zoom.json --fps 2 --out zoom/f_%d.png 2> zoom.err
ocast-render globe.json "${small[@]}" --camera 150,0,26000,0,0 --out zoom_still.png 2>/dev/null
d=$(ocast-test-imgdiff zoom/f_1.png zoom_still.png 0)
[ "$(echo "$d" | json_get /dev/stdin 'int(d["max"] <= 4 and d["pixels_over"] <= 2)')" = 1 ] ||
  fail "frame 1 of the zoom (the pool grown, bricks copied) differs from its still image: $d"
cmp -s zoom/f_2.png fly_still.png || fail "frame 2 of the zoom differs from its still image"
python3 - zoom.err <<'PY' || fail "the pool's growth: $(grep bricks zoom.err)"
import re, sys
runs = [tuple(map(int, m)) for m in re.findall(r"as (\d+) bricks .*; (\d+) uploaded, pool of (\d+)", open(sys.argv[1]).read())]
pools = [p for _, _, p in runs]
assert len(runs) == 3 and pools == sorted(pools) and pools[-1] > pools[0], runs  # it grew, and never shrank
assert all(n <= p for n, _, p in runs) and all(up < n for n, up, _ in runs[1:]), runs  # and kept bricks it had
PY
# Transfer-function skipping in bricks: per pool slot, layer and macrocell of 8 x 8 of the
# brick's cells, not the whole volume's macrocells (8 x 8 of its 12 x 12 blocks), so the warm
# pool's hidden water is stepped over; the same pictures as a transfer function without zeros
# (no skipping; measured: at most 1 of 255 apart; identical since the shell's top stays above
# the sea). Measured: 15.7 and 10.5 samples per ray against 37.1 and 17.7 without skipping (21.4
# and 12.1 with one layer's bounds to a hidden box, before stop 49's runs of hidden layers; one
# range per brick and layer: 45.4 and 19.3 against 58.6 and 25.1, before stop 48's vertical
# exits; the macrocells alone took 65.7 and 27.6 once: their ranges straddle the band's edge
# nearly everywhere, which shortens the step). The bound on the ratio holds the runs (0.42 and
# 0.59 with them, 0.58 and 0.68 without).
for view in 150,0,12000,0,0:0.5 140,20,3000,0,60:0.65; do
  IFS=: read -r cam most <<< "$view"
  ocast-render globe.json "${small[@]}" --camera $cam --opacity 0.85-1:1 --stats-json skip_$cam.json --out skip_$cam.png 2>/dev/null
  ocast-render globe.json "${small[@]}" --camera $cam --opacity 0-0.85:0.000000001,0.85-1:1 --stats-json noskip_$cam.json \
    --out noskip_$cam.png 2>/dev/null
  d=$(ocast-test-imgdiff skip_$cam.png noskip_$cam.png 1)
  [ "$(echo "$d" | json_get /dev/stdin 'int(d["max"] <= 2 and d["rmse"] < 0.1)')" = 1 ] || fail "skipping in bricks changes the picture at $cam: $d"
  python3 - skip_$cam.json noskip_$cam.json "$most" <<'PY' || fail "skipping in bricks at $cam"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert "bricks" in a["volume_texture"], a["volume_texture"]
sa, sb = a["samples_per_ray"]["mean"], b["samples_per_ray"]["mean"]
print(f"{sys.argv[1]}: {sa:.1f} samples per ray skipping in bricks, {sb:.1f} without skipping")
assert sa < float(sys.argv[3]) * sb, (sa, sb)
PY
done
for f in grazing tight grazing_off; do ocast-compare $f.png grazing_full.png --json-out ${f}_cmp.json > /dev/null; done
ocast-test-validate far.json grazing.json tight.json
python3 - <<'PY'
import json
win, cw, co, pole, pw, po = (json.load(open(f)) for f in ("close_win.json", "close_win_cmp.json", "close_off_cmp.json", "pole.json",
                                                              "pole_cmp.json", "pole_off_cmp.json"))
v, b = win["volume_texture"], win["volume_texture"]["bricks"]
assert v["block"] == [4, 4] and v["size"][:2] == [90, 8], v
assert b["levels"] == [{"block": 1, "bricks": b["count"]}] and b["count"] <= 4, b
assert cw["psnr"] >= 80 and cw["psnr"] > co["psnr"] + 10, (cw["psnr"], co["psnr"])
pb = pole["volume_texture"]["bricks"]
assert pole["volume_texture"]["block"] == [6, 6] and pb["levels"] == [{"block": 1, "bricks": 12}], pb  # 360 / 32: all round
assert pw["psnr"] >= 80 and pw["psnr"] > po["psnr"] + 20, (pw["psnr"], po["psnr"])
far, graze, tight = (json.load(open(f))["volume_texture"]["bricks"] for f in ("far.json", "grazing.json", "tight.json"))
assert [l["block"] for l in far["levels"]] == [2], far
assert graze["levels"] == [{"block": 1, "bricks": graze["count"]}] and graze["count"] > 16, graze
slots = (tight["pool"][0] // 34) * (tight["pool"][1] // 34)  # 1 MiB of 34 x 34 x 14 x 4 bytes: 16, the floor's 2 of 8 x 8 beside: 18, rows of 5
assert tight["floor"] == {"block": 8, "bricks": 2} and slots == 20 and tight["count"] <= slots - 2 and tight["levels"][-1]["block"] > 1, tight
gs = (graze["pool"][0] // 34) * (graze["pool"][1] // 34)  # a pool of the slots it needs, in whole rows, not of 256 MiB
assert graze["count"] <= gs < 2 * graze["count"] and graze["pool_bytes"] < 4 * 2**20, graze
g, t, o = (json.load(open(f + "_cmp.json"))["psnr"] for f in ("grazing", "tight", "grazing_off"))
assert g >= 90 and g > t > o, (g, t, o)  # measured: identical
print(f"bricks across the seam: {b['count']} of single cells, {cw['psnr']:.1f} dB from the uncapped image, without them {co['psnr']:.1f} dB; "
      f"round the pole {pb['count']}, {pw['psnr']:.1f} dB, without {po['psnr']:.1f}; the globe from 40,000 km: {far['count']} of 2 x 2; "
      f"from 12,000 km: {graze['count']} of single cells, {g:.1f} dB from the uncapped image, in 1 MiB {tight['levels']} {t:.1f} dB, "
      f"without bricks {o:.1f} dB")
PY
# The data's edge in a capped volume: NOAA's 2-degree atlas ends at 89.5N. Capped at 32 texels
# (blocks of 6 x 6), round the pole, the view draws the uncapped image: exactly while a sample
# was water above a valid weight of 1e-6, one pixel 1 level off at 1e-7 (volume.glsl's
# step_value: at a reach's edge the weight is a few float steps of the texel coordinate, which
# the blocks' texture rounds otherwise). While the edge was tested in the texture's blocks, its
# rounding tolerance was 6 cells' and the water reached about 1 km past the edge: 16 pixels up
# to 4 levels off.
ATLAS=/usr/share/ferret-vis/data/ocean_atlas_subset.nc
ocast-pack "$ATLAS" --var TEMP --time 0 --depth-max 1000 --out atlas.png 2>/dev/null
ocast-depthid "$ATLAS" --var TEMP --depth-max 1000 --out atlas_depth.png 2>/dev/null
ocast-manifest atlas.png.json atlas_depth.png.json --out atlas.json 2>/dev/null
# A box's vertical exit at s of 1e7 render metres: the World Ocean Atlas globe capped at 32
# (bricks of single cells) from 6,000 km under 0.5-0.8:0.3, where a ray passes under the shell
# through the Earth and back up through the last layer's top on the far side. Its float crossing lay metres
# behind the sample, which then counted as never leaving that layer, and a hidden box's jump
# took the ray over the band above to the exit: one pixel the background where the reference
# has (189, 100, 118). Measured: 61.69 dB (the uncapped volume 61.63); 52.63 before.
under=(--width 320 --height 180 --no-legend --camera -60,10,6000,0,30 --opacity 0.5-0.8:0.3)
ocast-reference atlas.json "${under[@]}" --out under_ref.png 2>/dev/null
ocast-render atlas.json "${under[@]}" --proxy shell --terrain off --globe off --max-texture 32 --out under_cap.png 2>/dev/null
d=$(ocast-compare under_cap.png under_ref.png --json-out under_cmp.json | head -1)
echo "the World Ocean Atlas globe capped at 32 from 6,000 km under the band: $d"
[ "$(json_get under_cmp.json 'int(d["psnr"] >= 58)')" = 1 ] || fail "a hidden box's jump past the last layer's top on the far side: $d"
# A hidden box's jump to a layer's bound: the sample there lies within rounding of the bound,
# still in the hidden layer, whose box then ends where it stands, and its step (the hidden
# layer's whole ds) went on over the next layer unsampled. Now a hidden sample's box spans the
# run of hidden layers in its column and its step ends just past the run's bound. The Levitus
# globe over the South Indian Ocean under 0.5-0.8:0.3, through both proxies, at sf 1 and 4.
# Measured: 43.82 and 58.90 dB through the minimal proxy before, 56.75 and 62.87 now; the shell
# 44.67 and 59.52 before, 56.16 and 62.68.
band=(--width 160 --height 90 --no-legend --camera 70,-30,10539.94,0,30 --opacity 0.5-0.8:0.3)
ocast-reference globe.json "${band[@]}" --out band_ref.png 2>/dev/null
for proxy in minimal shell; do
  scene=globe.json
  [ "$proxy" = minimal ] && scene=globe_minimal.json
  for sf in 1:54 4:61; do
    IFS=: read -r f least <<< "$sf"
    ocast-render "$scene" "${band[@]}" --proxy "$proxy" --terrain off --globe off --sf "$f" --out "band_${proxy}_$f.png" 2>/dev/null
    d=$(ocast-compare "band_${proxy}_$f.png" band_ref.png --json-out "band_${proxy}_$f.json" | head -1)
    echo "the Levitus globe over the South Indian Ocean under the band, $proxy proxy, sf $f: $d"
    [ "$(json_get "band_${proxy}_$f.json" "int(d['psnr'] >= $least)")" = 1 ] ||
      fail "a hidden sample's step past the layer below its box ($proxy proxy, sf $f): $d"
  done
done
north=(--proxy shell --width 320 --height 180 --camera 30,88,3000,0,10 --no-legend)
ocast-render atlas.json "${north[@]}" --out north_full.png 2>/dev/null
ocast-render atlas.json "${north[@]}" --max-texture 32 --out north_cap.png 2> north_cap.err
grep -q "drawn as 30 x 15 blocks of 6 x 6" north_cap.err || fail "the atlas capped at 32: $(cat north_cap.err)"
d=$(ocast-test-imgdiff north_full.png north_cap.png 0)
[ "$(echo "$d" | json_get /dev/stdin 'int(d["max"] <= 1 and d["pixels_over"] <= 2)')" = 1 ] ||
  fail "the capped atlas round the pole is not the uncapped image: $d"
echo "ok: the atlas capped at 32 round the pole is the uncapped image ($d)"

# The globe is the sphere, intersected per pixel (raycast.frag, globe_hit): seen straight down
# from 20,000 km, its disc is 2 R / sqrt(d^2 - R^2) / tan(20 deg) x 100 pixels across at 200 x 200
# (d = R + 20,000 km), across the equator and from pole to pole alike; the region's hole north
# of 60N, with the volume under it, is inside that outline.
ocast-render am.json --width 200 --height 200 --no-legend --terrain off --proxy shell --camera 0,0,20000,0,0 --out disc.png 2>/dev/null
PYTHONPATH="$OCAST_TESTS/cli" python3 - disc.png <<'PY'
import math, sys
from png import read_png
w, h, ch, rows = read_png(sys.argv[1])
bg = (5, 6, 13)  # kBackground in 8 bits
lit = [[tuple(r[ch * x:ch * x + 3]) != bg for x in range(w)] for r in rows]
R, d = 6371e3, 6371e3 + 20000e3
want = 2 * R / math.sqrt(d * d - R * R) / math.tan(math.radians(20)) * h / 2
across = sum(lit[h // 2])
down = sum(lit[y][w // 2] for y in range(h))
print(f"the globe from 20,000 km: {across} pixels across, {down} from pole to pole, the sphere {want:.2f}")
assert abs(across - want) <= 1.5 and abs(down - want) <= 1.5, (across, down, want)
PY
echo "ok: the globe's seam draws no gap, and bricks cross it, round the pole, at several levels and in a small pool; the globe is the sphere"
