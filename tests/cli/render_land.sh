# SPDX-License-Identifier: MIT
# Land: seen from above, no pixel whose first surface hit is land gets volume opacity with the
# minimal proxy and the seabed rule; the double shell with plain trilinear interpolation (the
# paper's baseline, which reads no-data cells as values and ignores the seabed) does leak.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes"
for scene in hycom roms; do
  cam=$([ $scene = hycom ] && echo 110,10,1900,0,0 || echo 122.35,36.45,1300,0,0)
  ocast-render "$S/$scene/scene.json" --camera $cam --width 320 --height 180 --out ours.png --stats-json ours.json
  ocast-render "$S/$scene/scene.json" --camera $cam --width 320 --height 180 --proxy shell --interp trilinear \
    --out base.png --stats-json base.json
  land=$(json_get ours.json 'd["land"]["pixels"]')
  ours=$(json_get ours.json 'd["land"]["pixels_with_volume"]')
  base=$(json_get base.json 'd["land"]["pixels_with_volume"]')
  echo "$scene: $land land pixels; with volume colour: minimal+seabed $ours, shell+trilinear $base"
  [ "$land" -gt 1000 ] || fail "$scene: the view should show land"
  [ "$ours" -eq 0 ] || fail "$scene: $ours land pixels got volume colour with the minimal proxy and the seabed rule"
  [ "$base" -gt $((land / 2)) ] || fail "$scene: the shell + trilinear baseline should leak over land"
  [ "$(json_get ours.json 'd["volume_pixels"]')" -gt 5000 ] || fail "$scene: the sea should get volume colour"
done
