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
