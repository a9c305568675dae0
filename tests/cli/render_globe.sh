# SPDX-License-Identifier: MIT
# A volume round the globe, on data we did not make: Levitus temperature north of 60N packed
# twice, once -180..180 (seam at the antimeridian) and once 0..360 (seam at Greenwich).
# - The seam: both scenes must draw the same picture at 180E and at 0E. While the seam sat one
#   degree west of the data, -180..180 lost its last column (179-180E: a dark strip; the two
#   framings were 31.9 dB apart over 180E), and the other scene lost 359-360E.
# - The view's window across the seam: capped at 100 texels the volume is 90 x 8 blocks of 4 x 4;
#   a close-up over 180E sees columns on both sides of the seam, drawn from one window that goes on
#   past the last column from the first (measured 83.0 dB from the uncapped image, 18.6 without it).
# - Blocks per side: round the pole every column is seen and only a few rows, so at 64 texels
#   (the volume 6 x 6 blocks) the window's are 6 x 1.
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
ocast-render am.json "${close[@]}" --max-texture 100 --lod-window off --out close_off.png 2>/dev/null
grep -q "the view's cells .* (across the seam) drawn as .* blocks of 1 x 1" close_win.err || fail "no window across the seam: $(cat close_win.err)"
ocast-compare close_win.png close_full.png --json-out close_win_cmp.json > /dev/null
ocast-compare close_off.png close_full.png --json-out close_off_cmp.json > /dev/null
pole=("${common[@]}" --camera 0,90,1500,0,0)
ocast-render am.json "${pole[@]}" --out pole_full.png 2>/dev/null
ocast-render am.json "${pole[@]}" --max-texture 64 --out pole.png --stats-json pole.json 2>/dev/null
ocast-render am.json "${pole[@]}" --max-texture 64 --lod-window off --out pole_off.png 2>/dev/null
ocast-compare pole.png pole_full.png --json-out pole_cmp.json > /dev/null
ocast-compare pole_off.png pole_full.png --json-out pole_off_cmp.json > /dev/null
ocast-test-validate close_win.json
python3 - <<'PY'
import json
win, cw, co, pole, pw, po = (json.load(open(f)) for f in ("close_win.json", "close_win_cmp.json", "close_off_cmp.json", "pole.json",
                                                              "pole_cmp.json", "pole_off_cmp.json"))
v, w = win["volume_texture"], win["volume_texture"]["window"]
assert v["block"] == [4, 4] and v["size"][:2] == [90, 8], v
# The window starts west of 180 and runs on past the grid's 360 columns.
assert w["block"] == [1, 1] and w["cells"][0] < 360 < w["cells"][0] + w["cells"][2] and w["cells"][0] > 300, w
assert cw["psnr"] >= 70 and cw["psnr"] > co["psnr"] + 10, (cw["psnr"], co["psnr"])
pv = pole["volume_texture"]
assert pv["block"] == [6, 6] and pv["window"]["block"] == [6, 1] and pv["window"]["cells"][:3:2] == [0, 360], pv
assert pw["psnr"] > po["psnr"] + 5, (pw["psnr"], po["psnr"])  # measured 35.1 against 24.0
print(f"window across the seam: columns {w['cells'][0]}..{(w['cells'][0] + w['cells'][2] - 1) % 360}, "
      f"{cw['psnr']:.1f} dB from the uncapped image, without it {co['psnr']:.1f} dB; round the pole blocks of 6 x 1, "
      f"{pw['psnr']:.1f} dB, without the window {po['psnr']:.1f}")
PY
echo "ok: the globe's seam draws no gap, and the view's window crosses it"
