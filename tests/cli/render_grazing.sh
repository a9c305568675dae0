# SPDX-License-Identifier: MIT
# Grazing rays: at 85 degrees from the vertical, the paper's step D_n / (cos a * sf) grows past
# the width of a one-cell front (ocast-synth --kind probe, variable front) and skips it on
# part of the rays; the adaptive step, clamped by the cell extent, draws it like a fine uniform
# step does.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes/probe/scene.json"
for m in paper adaptive; do
  ocast-render "$S" --var front --proxy shell --sampling $m --opacity 0.5-1:1 --camera 110.4,13.15,200,90,85 \
    --width 320 --height 180 --out $m.png --stats-json $m.json
done
ocast-render "$S" --var front --proxy shell --sampling uniform --step-m 200 --opacity 0.5-1:1 \
  --camera 110.4,13.15,200,90,85 --width 320 --height 180 --out uniform.png --stats-json uniform.json
p=$(json_get paper.json 'd["opaque_pixels"]')
a=$(json_get adaptive.json 'd["opaque_pixels"]')
u=$(json_get uniform.json 'd["opaque_pixels"]')
echo "opaque front pixels: paper $p, adaptive $a, uniform 200 m $u"
echo "samples per ray: paper $(json_get paper.json 'd["samples_per_ray"]["mean"]'), adaptive $(json_get adaptive.json 'd["samples_per_ray"]["mean"]'), uniform $(json_get uniform.json 'd["samples_per_ray"]["mean"]')"
[ "$u" -gt 2000 ] || fail "the fine uniform reference should show the front"
[ $((a * 100)) -ge $((u * 98)) ] || fail "adaptive misses the front on more than 2% of the pixels the reference draws"
[ $((p * 100)) -le $((u * 70)) ] || fail "paper should skip the front on at least 30% of the pixels"
