# SPDX-License-Identifier: MIT
# Bad renderer input: one-line messages, documented exit codes, no output file.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes"
H="$S/hycom/scene.json"
expect_fail 2 "--opacity 0.5-0.2:1: the interval must lie in [0, 1] with A <= B" o.png -- ocast-render "$H" --opacity 0.5-0.2:1 --out o.png
expect_fail 2 "--opacity 0-1:x: ALPHA: 'x' is not a number" o.png -- ocast-render "$H" --opacity 0-1:x --out o.png
expect_fail 2 "--camera LAT 95: outside [-90, 90]" o.png -- ocast-render "$H" --camera 110,95,100,0,0 --out o.png
expect_fail 2 "--camera 1,2: expected LON,LAT,RANGE_KM,HEADING,PITCH" o.png -- ocast-render "$H" --camera 1,2 --out o.png
expect_fail 2 "--nonlinear -3: expected auto, off or a number L > 0" o.png -- ocast-render "$H" --nonlinear -3 --out o.png
expect_fail 2 "--sampling: " o.png -- ocast-render "$H" --sampling fast --out o.png
expect_fail 2 "--var oxygen: $H has water_temp, salinity" o.png -- ocast-render "$H" --var oxygen --out o.png
expect_fail 2 "--proxy minimal: $S/probe/scene.json has no proxy mesh" o.png -- ocast-render "$S/probe/scene.json" --out o.png
expect_fail 2 "--out is required" o.png -- ocast-render "$H"
expect_fail 3 "missing.json: cannot open" o.png -- ocast-render missing.json --out o.png
echo '{"kind": "ocast-tf", "format_version": "1.0.0", "intervals": [{"from": 0.2, "to": 1.5, "alpha": 1}]}' > bad_tf.json
expect_fail 8 "bad_tf.json: " o.png -- ocast-render "$H" --tf bad_tf.json --out o.png
echo '{"kind": "ocast-tf", "format_version": "1.0.0", "intervals": [{"from": 0.8, "to": 0.2, "alpha": 1}]}' > rev_tf.json
expect_fail 8 "rev_tf.json: intervals[0]: from > to" o.png -- ocast-render "$H" --tf rev_tf.json --out o.png
echo '{"kind": "ocast-tf", "format_version": "1.0.0", "intervals": [{"from": 0.9, "to": 1.0, "alpha": 1}]}' > warm_tf.json
ocast-render "$H" --tf warm_tf.json --width 64 --height 36 --out tf.png
[ -s tf.png ] || fail "a valid transfer function file renders"
# A scene whose texture no longer matches its descriptor.
mkdir -p broken && cp "$S/probe/"*.png "$S/probe/"*.json broken/ && cp "$S/probe/d.png" broken/u.png
expect_fail 8 "broken/scene.json: variables[0].pack.texture: " o.png -- ocast-render broken/scene.json --proxy shell --out o.png
# No GL context: EGL without a vendor library fails with a message, not a crash.
expect_fail 10 "no OpenGL 4.5 context: " o.png -- env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json ocast-render "$H" --out o.png
# An unwritable output.
expect_fail 7 "nodir/o.png" nodir/o.png -- ocast-render "$H" --width 64 --height 36 --out nodir/o.png
