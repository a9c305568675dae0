# SPDX-License-Identifier: MIT
# Opacity correction: a uniform field drawn at sf 2, 8 and 32 gives the same pixels within
# 1/255 with a' = 1 - (1 - a)^(ds / ds_ref); without it the image changes with sf.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes/probe/scene.json"
for cam in 113.15,13.15,900,20,40 113.15,13.15,700,0,0; do
  for sf in 2 8 32; do
    for oc in on off; do
      ocast-render "$S" --var uniform --proxy shell --sf $sf --opacity 0-1:0.05 --opacity-correction $oc \
        --camera $cam --width 320 --height 180 --no-legend --out u_${sf}_$oc.png --stats-json u_${sf}_$oc.json
    done
  done
  for sf in 8 32; do
    on=$(ocast-test-imgdiff u_2_on.png u_${sf}_on.png 1)
    off=$(ocast-test-imgdiff u_2_off.png u_${sf}_off.png 1)
    echo "camera $cam, sf 2 vs $sf: corrected $on; uncorrected $off"
    [ "$(echo "$on" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "corrected images differ by more than 1/255"
    [ "$(echo "$off" | json_get /dev/stdin 'd["max"]')" -ge 10 ] || fail "without correction the image should change with sf"
  done
  [ "$(json_get u_2_on.json 'd["volume_pixels"]')" -gt 10000 ] || fail "the field should cover the view"
done
# Transfer-function skipping: a transfer function with zeros (the SKIP program steps over the
# macrocells it hides) draws the same picture as one with 1e-9 in place of every zero (no zero:
# the plain program samples everything), with fewer samples per ray. A jump past a visible cell
# would show here (jumps bounded across the cells only, not down to the layer bounds: rmse 10.6).
H="$OCAST_WORK/render_scenes/hycom/scene.json"
ocast-render "$H" --width 320 --height 180 --no-legend --opacity "0.4-0.7:0.4,0.95-1:1" --stats-json skip.json --out skip.png
ocast-render "$H" --width 320 --height 180 --no-legend --opacity "0-0.4:0.000000001,0.4-0.7:0.4,0.7-0.95:0.000000001,0.95-1:1" \
  --stats-json noskip.json --out noskip.png
d=$(ocast-test-imgdiff skip.png noskip.png 16)
echo "skipping against sampling everything: $d"
[ "$(echo "$d" | json_get /dev/stdin 'int(d["rmse"] < 1.0 and d["pixels_over"] == 0)')" = 1 ] || fail "skipping changes the picture: $d"
python3 - <<'PY'
import json
a, b = (json.load(open(f))["samples_per_ray"]["mean"] for f in ("skip.json", "noskip.json"))
assert a < 0.95 * b, (a, b)
print(f"samples per ray: {a:.2f} skipping, {b:.2f} without")
PY
