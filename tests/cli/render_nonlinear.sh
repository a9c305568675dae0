# SPDX-License-Identifier: MIT
# Nonlinear colour mapping near L = 1: V' = (L^V - 1)/(L - 1) is 0/0 at L = 1; the renderer
# uses its limit and a series near it, so L = 1 equals --nonlinear off exactly and L within 1e-3
# of 1 stays within one 8-bit level of it, while L = 4 visibly changes the picture.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes/hycom/scene.json"
for L in off 1 1.0001 0.999 4; do
  ocast-render "$S" --nonlinear $L --width 320 --height 180 --no-legend --out L_$L.png
done
[ "$(ocast-test-imgdiff L_1.png L_off.png 0 | json_get /dev/stdin 'd["max"]')" -eq 0 ] || fail "L = 1 differs from linear"
for L in 1.0001 0.999; do
  d=$(ocast-test-imgdiff L_$L.png L_off.png 1)
  echo "L = $L against linear: $d"
  [ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -le 1 ] || fail "L = $L jumps away from the linear mapping"
done
d=$(ocast-test-imgdiff L_4.png L_off.png 1)
echo "L = 4 against linear: $d"
[ "$(echo "$d" | json_get /dev/stdin 'd["max"]')" -ge 10 ] || fail "L = 4 should change the colours"
