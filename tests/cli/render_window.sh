# SPDX-License-Identifier: MIT
# The interactive window (GLFW under Xvfb, GLX/llvmpipe) draws through the same rendering path
# as headless EGL: its last frame, saved by --exit-after, equals the headless image. And the
# renderer's shared-library closure stays small and free of the preprocessing libraries.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes/hycom/scene.json"
command -v xvfb-run >/dev/null || fail "xvfb-run not found (tools/install-deps.sh installs xvfb)"
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "$S" --window --exit-after 3 --width 320 --height 180 --out window.png
ocast-render "$S" --width 320 --height 180 --out headless.png
d=$(ocast-test-imgdiff window.png headless.png 0)
echo "window vs headless: $d"
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "the window draws a different image"
# The view the window saves (what its v key writes) reproduces its frame headless, with the
# legend outside the data.
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "$S" --window --exit-after 2 --width 400 --height 180 --legend outside-right \
  --range 22,29 --save-view window.view.json --out window_fig.png 2>/dev/null
ocast-test-validate window.view.json >/dev/null || fail "the window's view fails its schema"
ocast-render "$S" --view window.view.json --out view_fig.png
d=$(ocast-test-imgdiff window_fig.png view_fig.png 0)
echo "window figure vs its saved view headless: $d"
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "the saved view does not reproduce the window's figure"
# Bricks in the window: at most --brick-uploads a frame, the floor's 2 first, and, where more
# are missing than that, their parents (one level coarser, 11 over the 37 bricks of single
# cells), which stand in until the cells come; once all have come, the headless image (which
# waits for them all). Measured, against the still image: rmse 18.89 and 8.62 in the first two
# frames, 8.62, 8.24, 5.01, 0.46, then 0 in the seventh (with the floor besides the budget,
# 12.95, 8.61, 8.61, 8.22, 4.41, then 0 in the sixth; before the parents the blocks drew there,
# 34 bricks then, before the limb's rays, 20.74 and 19.10, 10.88, 0.51, then 0 in the fifth).
LEVITUS="$OCAST_LEVITUS"
[ -r "$LEVITUS" ] || fail "missing $LEVITUS (tools/install-deps.sh installs ferret-datasets)"
ocast-pack "$LEVITUS" --var TEMP --region -180,-90,180,90 --depth-max 1000 --out globe.png 2>/dev/null
ocast-depthid "$LEVITUS" --var TEMP --depth-max 1000 --out depth.png 2>/dev/null
ocast-manifest globe.png.json depth.png.json --out globe.json 2>/dev/null
g=(globe.json --width 160 --height 90 --no-legend --proxy shell --max-texture 32 --camera 150,0,12000,0,0)
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "${g[@]}" --window --exit-after 7 --brick-uploads 8 --out win_bricks.png 2> win_bricks.err
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "${g[@]}" --window --exit-after 2 --brick-uploads 8 --out win_bricks2.png 2>/dev/null
ocast-render "${g[@]}" --out still_bricks.png 2>/dev/null
ocast-render "${g[@]}" --bricks off --out blocks.png 2>/dev/null
python3 - win_bricks.err <<'PY' || fail "the window's brick uploads: $(grep bricks win_bricks.err)"
import re, sys
err = open(sys.argv[1]).read()
runs = [int(m) for m in re.findall(r"; (\d+) uploaded", err)]
floor = [int(m) for m in re.findall(r"floor of 2 of blocks 8 x 8 \((\d+) uploaded", err)]
assert runs == [6, 8, 8, 8, 8, 8, 2], runs  # 37 bricks and 11 parents, 8 a frame with the floor's 2
assert floor == [2, 0, 0, 0, 0, 0, 0], floor
assert "37 in the next frames, 6 resident of other levels meanwhile" in err, err  # the first frame's 6 parents
PY
d=$(ocast-test-imgdiff win_bricks.png still_bricks.png 0)
echo "the window after its bricks came, against headless: $d"
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "the window with all its bricks draws another image"
d=$(ocast-test-imgdiff win_bricks2.png still_bricks.png 16)
b=$(ocast-test-imgdiff blocks.png still_bricks.png 16)
echo "its second frame (the 11 parents and 5 of 37 bricks), against headless: $d; the blocks alone: $b"
[ "$(echo "$d" | json_get /dev/stdin 'd["pixels_over"]')" -gt 0 ] || fail "the second frame already had every brick"
python3 -c 'import json, sys; d, b = (json.loads(a)["rmse"] for a in sys.argv[1:]); assert d < 0.6 * b, (d, b)' "$d" "$b" \
  || fail "the parents did not stand in for the bricks still to come"
# A floor larger than the budget comes over several frames, and until it is whole the volume
# texture draws, as with --bricks off: capped at 64 (blocks of 6 x 6) the floor is 6 bricks of
# 4 x 4, 2 a frame; the 11 parents and 37 bricks follow, then the still image (27 frames).
g64=(globe.json --width 160 --height 90 --no-legend --proxy shell --max-texture 64 --camera 150,0,12000,0,0)
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "${g64[@]}" --window --exit-after 2 --brick-uploads 2 --out win_floor.png 2> win_floor.err
grep -q "the floor of 6 bricks of blocks 4 x 4 first (2 uploaded, 2 in the next frames" win_floor.err || fail "the floor did not come 2 a frame: $(cat win_floor.err)"
ocast-render "${g64[@]}" --bricks off --out blocks64.png 2>/dev/null
cmp -s win_floor.png blocks64.png || fail "with the floor not yet whole the window did not draw the volume texture's blocks"
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "${g64[@]}" --window --exit-after 27 --brick-uploads 2 --out win_floor27.png 2> win_floor27.err
ocast-render "${g64[@]}" --out still64.png 2>/dev/null
d=$(ocast-test-imgdiff win_floor27.png still64.png 0)
echo "capped at 64, 2 bricks a frame, the 27th frame against headless: $d"
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "the window's bricks after the floor draw another image"
grep -q "the floor is whole: the volume texture that drew meanwhile is freed (0.1 MiB)" win_floor27.err || fail "the volume texture was not freed with the floor whole"
! tail -n 2 win_floor27.err | head -n 1 | grep -q "in the next frames" || fail "bricks still to come at frame 27: $(tail -n 3 win_floor27.err)"
# --camera-path in the window: a scripted run draws frame k at k / fps, as the headless animation
# does (a zoom from 40,000 to 12,000 km, held at 40,000 for a second; every brick comes at once).
equator_path zoom.json 0,150,40000 1,150,40000 2,150,12000
g=(globe.json --width 160 --height 90 --no-legend --proxy shell --max-texture 32)
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "${g[@]}" --window --camera-path zoom.json --fps 1 --exit-after 2 --out win_path1.png 2>/dev/null
mkdir -p zoom
ocast-render "${g[@]}" --camera-path zoom.json --fps 1 --out zoom/f_%d.png 2>/dev/null
d=$(ocast-test-imgdiff win_path1.png zoom/f_1.png 0)
echo "the window's frame 1 of the path, against the animation's: $d"
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "the window flies the camera path elsewhere"
cmp -s zoom/f_2.png still_bricks.png || fail "the path's last frame is not the still image of its camera"
# Bricks kept from earlier frames stand in too: at 12,000 km, 8 bricks come in the first frame
# there (6 of the 37 of single cells, 2 parents), and the 2 x 2 bricks the window kept from
# 40,000 km draw most of the rest (more stand in than that frame uploaded), not the whole
# volume's 12 x 12 blocks. Measured: rmse 8.6 against the still image, where the blocks (what
# drew there before this stop) gave 20.7; --bricks off gives 20.8.
xvfb-run -a -s "-screen 0 640x480x24" ocast-render "${g[@]}" --window --camera-path zoom.json --fps 1 --exit-after 3 --brick-uploads 8 \
  --out win_zoom.png 2> win_zoom.err
python3 - win_zoom.err <<'PY' || fail "no bricks kept from 40,000 km stood in: $(grep bricks win_zoom.err)"
import re, sys
near = [l for l in open(sys.argv[1]) if "as 37 bricks" in l][0]
up, kept = (int(x) for x in re.search(r"; (\d+) uploaded.* (\d+) resident of other levels meanwhile", near).groups())
assert kept > up, near
PY
d=$(ocast-test-imgdiff win_zoom.png still_bricks.png 16)
b=$(ocast-test-imgdiff blocks.png still_bricks.png 16)
echo "the first frame at 12,000 km with 8 of 37 bricks: $d; the blocks alone: $b"
python3 -c 'import json, sys; d, b = (json.loads(a)["rmse"] for a in sys.argv[1:]); assert d < 0.6 * b, (d, b)' "$d" "$b" \
  || fail "the bricks kept from 40,000 km did not stand in for those still to come"
# A bad camera path fails before the window opens (no display needed), naming the file and key.
printf '{"kind": "ocast-camera-path", "format_version": "1.0.0", "keyframes": [{"t": 1, "camera": {"lon": 0, "lat": 0, "range_km": 9000, "heading": 0, "pitch": 0}}, {"t": 1, "camera": {"lon": 1, "lat": 0, "range_km": 9000, "heading": 0, "pitch": 0}}]}\n' > still.json
expect_fail 8 "still.json: keyframes[1].t: 1 does not come after" w.png -- env -u DISPLAY -u WAYLAND_DISPLAY ocast-render "$S" --window --camera-path still.json --out w.png
# No display: a clear error, not a crash.
expect_fail 10 "no OpenGL 4.5 context: glfwInit failed" w.png -- env -u DISPLAY -u WAYLAND_DISPLAY ocast-render "$S" --window --out w.png

bin=$(command -v ocast-render)
libs=$(ldd "$bin" | awk '$3 ~ /^\// {print $3}')
if echo "$libs" | grep -E 'gdal|netcdf|CGAL|OpenImageIO|hdf5|ssl|crypto'; then fail "ocast-render links a preprocessing library"; fi
bytes=$(for l in $libs; do case "$(basename "$l")" in libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|libGL*|libEGL*) ;; *) stat -L -c %s "$l";; esac; done | awk '{s += $1} END {print s + 0}')
total=$((bytes + $(stat -L -c %s "$bin")))
echo "ocast-render closure beyond GL/libc: $((total / 1024)) KiB ($(echo "$libs" | wc -l) libraries)"
if echo "$libs" | grep -q 'libasan\|libubsan'; then
  echo "sanitizer build: its runtime and instrumentation are not what ships; the 40 MiB limit is checked in the plain build"
else
  [ "$total" -lt $((40 * 1024 * 1024)) ] || fail "closure $total bytes exceeds 40 MiB"
fi
