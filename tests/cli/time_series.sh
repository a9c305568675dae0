# SPDX-License-Identifier: MIT
# Time series (issue 12) on NOAA's monthly World Ocean Atlas subset (ferret-datasets: 12 months,
# "hour since 0000-01-01", a climatology): pack and stats over steps, dates decoded, one encoding
# range for every step, streaming memory, the time axis through the manifest, frames of different
# months differ and frames of one step are identical between runs, MP4 encoding; bad times fail.
source "$(dirname "$0")/lib.sh"
A=/usr/share/ferret-vis/data/ocean_atlas_subset.nc
REG=45,-5,80,28

# 1. Twelve steps: one atlas each, dates Jan 16 .. Dec 16 of the climatological year 0, one range.
ocast-pack "$A" --var TEMP --region $REG --depth-max 300 --time all --out temp.png 2>/dev/null
[ "$(ls temp_t00*.png | wc -l)" -eq 12 ] || fail "expected 12 step atlases, got $(ls temp_t00*.png)"
[ ! -e temp.png ] || fail "a 12-step pack also wrote temp.png"
[ "$(json_get temp.png.json "d['time']['steps'][0]['iso']")" = 0000-01-16T06:00:00 ] || fail "first date $(json_get temp.png.json "d['time']['steps'][0]['iso']")"
[ "$(json_get temp.png.json "d['time']['steps'][11]['iso']")" = 0000-12-16T01:20:06 ] || fail "last date"
[ "$(json_get temp.png.json "d['time']['climatology']")" = True ] || fail "the atlas's TIME has a modulo attribute: a climatology"
for t in 0 6 11; do ocast-pack "$A" --var TEMP --region $REG --depth-max 300 --time $t --out m$t.png 2>/dev/null; done
python3 - <<'PY' || fail "the shared range is not the union of the steps' ranges"
import json
d = json.load(open('temp.png.json'))['texture']
one = [json.load(open(f'm{t}.png.json'))['texture'] for t in (0, 6, 11)]
assert d['min'] <= min(o['min'] for o in one) and d['max'] >= max(o['max'] for o in one), (d, one)
assert any(o['min'] != one[0]['min'] or o['max'] != one[0]['max'] for o in one), 'months with the same range'
PY
echo "ok: 12 atlases, Jan 16 .. Dec 16, one encoding range"
ocast-pack "$A" --var TEMP --region $REG --depth-max 300 --time 0000-07-10 --out jul.png 2>/dev/null
[ "$(json_get jul.png.json "d['time']['steps'][0]['index']")" = 6 ] || fail "--time 0000-07-10 did not pick July (index 6)"
ocast-stats "$A" --var TEMP --region $REG --depth-max 300 --time all --out all.stats.json 2>/dev/null
n=0
for t in $(seq 0 11); do
  ocast-stats "$A" --var TEMP --region $REG --depth-max 300 --time $t --out s$t.json 2>/dev/null
  n=$((n + $(json_get s$t.json "d['count']")))
done
[ "$(json_get all.stats.json "d['count']")" -eq $n ] || fail "pooled count $(json_get all.stats.json "d['count']") != $n"
echo "ok: ISO date picks its step; stats pool the 12 steps ($n values)"

# 2. Streaming: packing 12 global steps needs about the memory of one (both read one step at a time).
#    Not under AddressSanitizer: its quarantine keeps freed blocks resident (236 MB vs 358 MB there).
if [ -z "${ASAN_OPTIONS:-}" ]; then
  peak() { /usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -1; }
  p1=$(peak ocast-pack "$A" --var TEMP --time 0 --out g1.png)
  p12=$(peak ocast-pack "$A" --var TEMP --time all --out g12.png)
  python3 -c "import sys; a, b = int(sys.argv[1]), int(sys.argv[2]); sys.exit(0 if b < 1.3 * a else f'peak {b} kB for 12 steps vs {a} kB for 1')" "$p1" "$p12" || fail "memory grows with steps"
  echo "ok: peak memory 1 step $p1 kB, 12 steps $p12 kB"
else
  echo "skip: peak memory under AddressSanitizer (its quarantine holds freed memory)"
fi

# 3. Bad times: outside the file, malformed, an unknown calendar, steps of a file without a time axis.
expect_fail 5 "--time 12 is out of range (axis 'TIME' has 12 steps" bad.png -- ocast-pack "$A" --var TEMP --region $REG --time 12 --out bad.png
expect_fail 5 "is not near any step" bad.png -- ocast-pack "$A" --var TEMP --region $REG --time 2001-07-01 --out bad.png
expect_fail 2 "expected an index" bad.png -- ocast-pack "$A" --var TEMP --region $REG --time next-week --out bad.png
expect_fail 5 "no time axis" bad.json -- ocast-stats /usr/share/ferret-vis/data/levitus_climatology.cdf --var TEMP --time 1 --out bad.json
cat > lunar.cdl <<'CDL'
netcdf lunar {
dimensions: time = 2 ; lat = 2 ; lon = 3 ;
variables:
  double time(time) ; time:units = "days since 2000-01-01" ; time:calendar = "lunar" ;
  double lat(lat) ; lat:units = "degrees_north" ;
  double lon(lon) ; lon:units = "degrees_east" ;
  float t(time, lat, lon) ;
data: time = 0, 1 ; lat = 0, 1 ; lon = 0, 1, 2 ; t = 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 ;
}
CDL
ncgen -o lunar.nc lunar.cdl
expect_fail 4 "calendar 'lunar' is not a CF calendar" bad.png -- ocast-pack lunar.nc --var t --time all --out bad.png

# 4. The time axis through the manifest; frames of different months differ, one step's frames match.
ocast-depthid "$A" --var TEMP --depth-max 300 --out depth.png 2>/dev/null
ocast-manifest temp.png.json depth.png.json all.stats.json --out scene.json 2>/dev/null
[ "$(json_get scene.json "len(d['variables'][0]['pack']['time']['steps'])")" -eq 12 ] || fail "the scene lost the time steps"
view=(--proxy shell --width 160 --height 100 --camera 62,12,4000,0,20 --no-legend)
ocast-render scene.json "${view[@]}" --time 0 --out jan.png
ocast-render scene.json "${view[@]}" --time 0 --out jan2.png
ocast-render scene.json "${view[@]}" --time 6 --out jul.png
cmp -s jan.png jan2.png || fail "two renderings of January differ"
! cmp -s jan.png jul.png || fail "January and July render the same"
ocast-render scene.json "${view[@]}" --time all --out frames/f_%02d.png 2>progress.txt
[ "$(ls frames | wc -l)" -eq 12 ] || fail "expected 12 frames: $(ls frames)"
cmp -s frames/f_06.png jul.png || fail "frame 6 of the animation differs from the single July rendering"
grep -q "frame 7 of 12 (Jul 16), .* frames/s, .* s left" progress.txt || fail "no progress line: $(cat progress.txt)"
echo "ok: frames of Jan and Jul differ, one step's frames are identical, 12 numbered frames"
if command -v ffmpeg >/dev/null; then
  ocast-render scene.json "${view[@]}" --time 0:3 --fps 2 --out a.mp4 2>/dev/null
  ocast-render scene.json "${view[@]}" --time 0:3 --fps 2 --out b.mp4 2>/dev/null
  cmp -s a.mp4 b.mp4 || fail "the same MP4 twice differs"
  got=$(ffprobe -v error -select_streams v -count_frames -show_entries stream=codec_name,pix_fmt,nb_read_frames -of csv=p=0 a.mp4)
  [ "$got" = "h264,yuv420p,4" ] || fail "MP4 stream: $got"
  [ ! -e a.mp4.frames.tmp ] || fail "the frames folder was left behind"
  echo "ok: MP4 h264 yuv420p with 4 frames, byte-identical reruns"
else
  echo "skip: ffmpeg not installed (tools/install-deps.sh installs it)"
fi
# A camera path: its first keyframe is the fixed camera (frame 0 matches), later frames move; one
# step with a path flies around it (duration x fps + 1 frames); bad paths fail with the JSON path.
cat > path.json <<'JSON'
{"kind": "ocast-camera-path", "format_version": "1.0.0", "keyframes": [
  {"t": 0, "camera": {"lon": 62, "lat": 12, "range_km": 4000, "heading": 0, "pitch": 20}},
  {"t": 1.5, "camera": {"lon": 70, "lat": 5, "range_km": 3000, "heading": 340, "pitch": 35}}]}
JSON
ocast-render scene.json "${view[@]}" --time 0:3 --camera-path path.json --out path/f_%d.png 2>/dev/null
cmp -s path/f_0.png frames/f_00.png || fail "frame 0 of the path is not the camera of its first keyframe"
! cmp -s path/f_3.png frames/f_03.png || fail "the camera path did not move the camera"
ocast-render scene.json "${view[@]}" --time 6 --camera-path path.json --fps 4 --out fly/f_%d.png 2>/dev/null
[ "$(ls fly | wc -l)" -eq 7 ] || fail "one step along a 1.5 s path at 4 fps: expected 7 frames, got $(ls fly | wc -l)"
sed 's/"t": 1.5/"t": 0/' path.json > back.json
expect_fail 8 "back.json: keyframes[1].t: 0 does not come after" bad/f_%d.png -- ocast-render scene.json "${view[@]}" --time 0:3 --camera-path back.json --out bad/f_%d.png
sed 's/"pitch": 35/"pitch": 95/' path.json > steep.json
expect_fail 8 "steep.json" bad/f_%d.png -- ocast-render scene.json "${view[@]}" --time 0:3 --camera-path steep.json --out bad/f_%d.png
echo "ok: camera path frames, a fly-around of one step, bad paths refused"

# --tween: frames between steps are interpolated on the GPU. Two steps of a uniform field, 10 then
# 20, seen from above through an opaque transfer function on --range 10,20: the middle frame
# shows viridis(0.5) (matplotlib: 33 145 140); the end frames are the steps' own renderings.
python3 - <<'PY'
lon = ', '.join(str(110 + i) for i in range(7)); lat = ', '.join(str(10 + j) for j in range(7))
cells = 7 * 7 * 3
print('netcdf two {\ndimensions: time = 2 ; depth = 3 ; lat = 7 ; lon = 7 ;\nvariables:\n'
      '  double time(time) ; time:units = "days since 2024-01-01" ; time:calendar = "noleap" ;\n'
      '  double depth(depth) ; depth:units = "m" ; depth:positive = "down" ;\n'
      '  double lat(lat) ; lat:units = "degrees_north" ;\n  double lon(lon) ; lon:units = "degrees_east" ;\n'
      '  float v(time, depth, lat, lon) ;\n'
      f'data: time = 0, 10 ; depth = 0, 50, 100 ; lat = {lat} ; lon = {lon} ;\n'
      f'  v = {", ".join(["10"] * cells + ["20"] * cells)} ;\n}}', file=open('two.cdl', 'w'))
PY
ncgen -o two.nc two.cdl
ocast-pack two.nc --var v --time all --out two.png 2>/dev/null
ocast-depthid two.nc --var v --out two_depth.png 2>/dev/null
ocast-manifest two.png.json two_depth.png.json --out two.json 2>/dev/null
top=(--proxy shell --terrain off --globe off --opacity 0-1:1 --colormap viridis --range 10,20 --camera 113,13,300,0,0 --width 64 --height 36 --no-legend)
ocast-render two.json "${top[@]}" --time all --tween 1 --out tw/f_%d.png 2>/dev/null
ocast-render two.json "${top[@]}" --time 1 --out two_1.png
centre() { python3 -c "
import sys; sys.path.insert(0, '$OCAST_TESTS/cli'); from png import read_png
w, h, ch, rows = read_png(sys.argv[1]); x = (w // 2) * ch
print(*rows[h // 2][x:x + 3])" "$1"; }
python3 -c "import sys; a = list(map(int, sys.argv[1].split())); sys.exit(0 if max(abs(x - y) for x, y in zip(a, [33, 145, 140])) <= 3 else f'tween centre {a}')" "$(centre tw/f_1.png)" \
  || fail "the middle tween frame is not the mean of the steps: $(centre tw/f_1.png)"
cmp -s tw/f_2.png two_1.png || fail "the last tween frame differs from step 1's rendering"
[ "$(json_get two.png.json "d['time']['steps'][1]['iso']")" = 2024-01-11T00:00:00 ] || fail "noleap dates"
echo "ok: --tween 1 middle frame $(centre tw/f_1.png) (viridis(0.5) = 33 145 140), end frames are the steps"

# --tween with bricks: the atlas's 17 x 16 cells capped at 16 texels are 9 x 8 blocks of 2 x 2;
# close up, the view asks for a brick of single cells in both steps (two pools, slot for slot),
# and every frame of three months, those between them too, is the uncapped animation's (measured:
# identical; the blocks alone, --bricks off, rmse 4.2 of 255). Moving on a month reuses the
# next pool's bricks, so the brick is chosen and uploaded once and then only the month after is
# (the floor's one brick of 2 x 2 blocks with it, over the 17 x 16 cells: twice as many refilled).
near=(--proxy shell --width 160 --height 100 --camera 62,12,1500,0,20 --no-legend)
ocast-render scene.json "${near[@]}" --time 0:2 --tween 1 --out twfull/f_%d.png 2>/dev/null
ocast-render scene.json "${near[@]}" --time 0:2 --tween 1 --max-texture 16 --stats-json twcap.json --out twcap/f_%d.png 2> twcap.err
ocast-render scene.json "${near[@]}" --time 0:2 --tween 1 --max-texture 16 --bricks off --out twoff/f_%d.png 2>/dev/null
[ "$(grep -c "the view's cells as 1 bricks of 32 x 32 (1 of blocks 1 x 1; 1 uploaded" twcap.err)" -eq 1 ] || fail "bricks while tweening: $(cat twcap.err)"
[ "$(grep -c "the next step's 2 resident bricks uploaded" twcap.err)" -eq 2 ] || fail "the next pool at each new month: $(cat twcap.err)"
for f in 0 1 2 3 4; do
  d=$(ocast-test-imgdiff twfull/f_$f.png twcap/f_$f.png 0)
  [ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -eq 0 ] || fail "tween frame $f with bricks is not the uncapped one: $d"
done
off=$(ocast-test-imgdiff twfull/f_3.png twoff/f_3.png 0)
python3 -c "import json, sys; sys.exit(0 if json.loads(sys.argv[1])['rmse'] > 1 else 'the blocks alone match too: ' + sys.argv[1])" "$off" \
  || fail "the capped tween without bricks is as fine as with them: $off"
! cmp -s twcap/f_2.png twcap/f_3.png || fail "the frame after February with bricks is February's"
echo "ok: --tween with bricks gives the uncapped frames (blocks alone: $off)"
# An animation's --stats-json has a line per frame: the brick and the floor's uploaded for frame 0
# (into both pools), the next pool refilled at each new month (frames 2 and 4), nothing uploaded between.
ocast-test-validate twcap.json > /dev/null || fail "the animation's stats fail their schema"
python3 - twcap.json <<'PY' || fail "the animation's per-frame stats: $(head -c 600 twcap.json)"
import json, sys
d = json.load(open(sys.argv[1]))
f = d["frames"]
assert [x["frame"] for x in f] == [0, 1, 2, 3, 4] and len(d["frame_ms_all"]) == 5, d["frame_ms_all"]
assert [(x["bricks"]["count"], x["bricks"]["uploaded"], x["bricks"]["floor_uploaded"], x["bricks"]["refilled"]) for x in f] == [
    (1, 1, 1, 0), (1, 0, 0, 0), (1, 0, 0, 2), (1, 0, 0, 0), (1, 0, 0, 2)], f  # the view's brick and the floor's one
assert f[0]["label"] != f[2]["label"] and all(x["frame_ms"] > 0 and x["covered_pixels"] > 0 for x in f), f
assert d["frame_ms"] == sorted(d["frame_ms_all"])[2] and d["camera"] == f[4]["camera"], d
b = d["volume_texture"]["bricks"]
assert b["pools"] == 2 and d["gpu_bytes"]["textures"] >= 2 * b["pool_bytes"] + 2 * d["volume_texture"]["bytes"], (b, d["gpu_bytes"])
PY

# The volume texture comes with the first frame that asks for no brick, from that frame's month:
# a path out from a close-up (a brick over the floor, no texture) to 40,000 km (no brick) over
# four months, capped at 16; frames 2 and 3 are the still images of their months from there.
cat > out.json <<'JSON'
{"kind": "ocast-camera-path", "format_version": "1.0.0", "keyframes": [
  {"t": 0, "camera": {"lon": 62, "lat": 12, "range_km": 1500, "heading": 0, "pitch": 20}},
  {"t": 0.5, "camera": {"lon": 62, "lat": 12, "range_km": 40000, "heading": 0, "pitch": 0}}]}
JSON
far=(--proxy shell --width 64 --height 40 --no-legend --max-texture 16)
ocast-render scene.json "${far[@]}" --camera 62,12,1500,0,20 --time 0:3 --camera-path out.json --stats-json out.stats.json --out out/f_%d.png 2>/dev/null
for m in 2 3; do
  ocast-render scene.json "${far[@]}" --camera 62,12,40000,0,0 --time $m --out out_$m.png 2>/dev/null
  cmp -s out/f_$m.png out_$m.png || fail "frame $m out of the close-up is not month $m's still image"
done
python3 - out.stats.json <<'PY' || fail "the path out of the close-up: $(head -c 600 out.stats.json)"
import json, sys
d = json.load(open(sys.argv[1]))
assert [x["bricks"]["count"] for x in d["frames"]] == [1, 1, 0, 0], d["frames"]
assert d["volume_texture"]["bytes"] == 9 * 8 * d["volume_texture"]["size"][2] * 4, d["volume_texture"]
PY
echo "ok: the volume texture comes with the first frame without bricks, from its month"

# The window starts at the step --time names (space plays, arrows step) and draws what headless does.
xvfb-run -a -s "-screen 0 640x480x24" ocast-render scene.json "${view[@]}" --time 6:11 --window --exit-after 2 --out win.png 2>/dev/null
d=$(ocast-test-imgdiff win.png jul.png 0)
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "the window's first step is not July: $d"
echo "ok: the window opens at --time's first step"
expect_fail 2 "several time steps make an animation" x.png -- ocast-render scene.json "${view[@]}" --time all --out x.png
expect_fail 5 "--time 0:12 is out of range" x.mp4 -- ocast-render scene.json "${view[@]}" --time 0:12 --out x.mp4
