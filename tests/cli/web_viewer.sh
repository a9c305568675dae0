# SPDX-License-Identifier: MIT
# The web viewer (examples/web-viewer) in a real browser: Debian's headless Chromium (WebGL2 on
# SwiftShader) driven by puppeteer-core loads ocast-tiles' tileset of the South China Sea
# example (Levitus, ETOPO5, Natural Earth 10m) and of a Bering Sea scene across the
# antimeridian, at ocast-render's default camera with globe and seabed off, and is compared with
# ocast-render at the same camera (--terrain off --globe off): the volume's footprints must
# overlap (intersection over union >= 0.8) and its mean colour over both agree within 6 of 255.
# Then the page as a user opens it (globe, seabed, legend) must load without an error and draw
# the same at any hour.
source "$(dirname "$0")/lib.sh"
EX="$(cd "$(dirname "$0")/../../examples" && pwd)"
W="$OCAST_TESTS/web"
serve_pid=""
trap '[ -z "$serve_pid" ] || kill "$serve_pid" 2> /dev/null || true' EXIT

# The example's own target: make tiles (ocast-tiles --subdivide 4).
make -s -C "$EX/south-china-sea" OUT="$T/scs" BIN="$OCAST_BIN" RBIN="$OCAST_RENDER_BIN" tiles > make.log 2>&1 || fail "make tiles: $(tail -3 make.log)"
levitus_scene "$T/bering" 160,50,-160,66 500
mkdir www
mv "$T/scs/tiles" www/scs
ocast-tiles "$T/bering/scene.json" --out www/bering --subdivide 4 2> /dev/null

# serve.py serves one tileset folder at /tiles/: started on each in turn, on a free port.
serve() {
  [ -z "$serve_pid" ] || kill "$serve_pid" 2> /dev/null || true
  python3 "$EX/web-viewer/serve.py" "$1" --port 0 > serve.log 2>&1 &
  serve_pid=$!
  for _ in $(seq 50); do grep -q '^serve.py: http' serve.log && break; sleep 0.1; done
  url=$(sed -n 's/^serve.py: \(http:[^?]*\).*/\1/p' serve.log)
  [ -n "$url" ] || fail "serve.py did not start: $(cat serve.log)"
}

for scene in scs bering; do
  serve "www/$scene"
  node "$W/shot.js" "${url}?tiles=tiles/&globe=off&surface=off&legend=off" "$scene-cesium.png" 640 360 > "$scene-shot.json" \
    || fail "$scene: the viewer failed: $(cat "$scene-shot.json")"
  grep -q SwiftShader "$scene-shot.json" || fail "$scene: not SwiftShader: $(cat "$scene-shot.json")"
  ocast-render "$T/$scene/scene.json" --width 640 --height 360 --terrain off --globe off --no-legend --out "$scene-render.png" 2> /dev/null
  ocast-reference "$T/$scene/scene.json" --width 640 --height 360 --no-legend --out "$scene-ref.png" 2> /dev/null
  python3 "$W/footprint.py" "$scene-cesium.png" "$scene-render.png" > "$scene-fp.json"
  ocast-compare "$scene-cesium.png" "$scene-ref.png" --json-out "$scene-cesium-ref.json" > /dev/null
  ocast-compare "$scene-render.png" "$scene-ref.png" --json-out "$scene-render-ref.json" > /dev/null
  python3 - "$scene" <<'PY' || fail "$scene: the viewer's picture against ocast-render's"
import json, sys
s = sys.argv[1]
fp = json.load(open(f"{s}-fp.json"))
c, r = (json.load(open(f"{s}-{k}-ref.json"))["psnr"] for k in ("cesium", "render"))
print(f"{s}: footprint IoU {fp['iou']:.3f} ({fp['a_pixels']} Cesium, {fp['b_pixels']} ocast-render pixels), mean colour "
      f"difference {fp['mean_rgb_difference']:.2f} of 255; against ocast-reference: Cesium {c:.2f} dB, ocast-render {r:.2f} dB")
assert fp["iou"] >= 0.8, fp
assert fp["mean_rgb_difference"] <= 6, fp
assert fp["a_pixels"] > 20000, fp  # the volume fills a good part of the 640 x 360 picture
PY
done

# The page as opened by hand: globe, seabed tile and legend, on the South China Sea (at 320 x 180:
# it is checked for loading without errors, and SwiftShader took 44 s for it at 640 x 360).
serve www/scs
OCAST_SHOT_CLOCK=2026-06-21T00:00:00Z node "$W/shot.js" "${url}?tiles=tiles/" page.png 320 180 > page.json || fail "the viewer's default page: $(cat page.json)"
json_get page.json "d['status'] == 'ok' and d['errors'] == []" | grep -q True || fail "the default page: $(cat page.json)"
# The same page twelve hours later is the same picture: the seabed is lit as ocast-render lights
# it, not by the sun at the page's hour (Cesium's default light; 29.4 dB between the two).
OCAST_SHOT_CLOCK=2026-06-21T12:00:00Z node "$W/shot.js" "${url}?tiles=tiles/" page-noon.png 320 180 > /dev/null || fail "the default page at noon"
cmp -s page.png page-noon.png || fail "the default page differs with the hour it opens at: $(ocast-compare page.png page-noon.png 2>&1 | head -1)"
# A missing tileset is reported on the page, not hung on.
node "$W/shot.js" "${url}?tiles=nothing/" missing.png 320 180 > missing.json && fail "a missing tileset loaded: $(cat missing.json)"
grep -q '"status":"error: /nothing/ocast-tiles.json: HTTP 404' missing.json || fail "a missing tileset: $(cat missing.json)"
echo "ok: the web viewer draws what ocast-render draws"
