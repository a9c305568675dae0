# SPDX-License-Identifier: MIT
source "$(dirname "$0")/lib.sh"
H="$SYNTH/hycom.nc"
mkdir -p tex
ocast-pack "$H" --var water_temp --depth-max 300 --out tex/t.png
ocast-pack "$H" --var salinity --depth-max 300 --out tex/s.png
ocast-depthid "$H" --depth-max 300 --out tex/d.png
ocast-dem "$SYNTH/gebco.nc" --region 98.8,-9,130,28 --max-size 1024 --out tex/dem.png
ocast-stats "$H" --var water_temp --depth-max 300 --out tex/t.stats.json
ocast-proxy --land "$SYNTH/land.geojson" --region 98.8,-9,130,28 --pack tex/t.png.json --dem tex/dem.png.json --out tex/proxy.ply
ocast-manifest tex/t.png.json tex/s.png.json tex/d.png.json tex/dem.png.json tex/t.stats.json tex/proxy.ply.json --out scene.json
ocast-test-validate scene.json
[ "$(json_get scene.json 'd["proxy"]["mesh"]["path"]')" = tex/proxy.ply ] || fail "proxy mesh path"
# A .glb proxy is for other viewers: a scene takes the PLY.
ocast-proxy --land "$SYNTH/land.geojson" --region 98.8,-9,130,28 --pack tex/t.png.json --dem tex/dem.png.json --out tex/proxy.glb 2>/dev/null
expect_fail 8 "tex/proxy.glb.json: mesh.format: gltf-binary is for other viewers; a scene takes the PLY proxy" scene_glb.json -- ocast-manifest tex/t.png.json tex/d.png.json tex/proxy.glb.json --out scene_glb.json
ocast-proxy --land "$SYNTH/land.geojson" --region 100,0,120,20 --depth-max 300 --out tex/proxy_other.ply
expect_fail 8 "tex/proxy_other.ply.json: region: the proxy's region 100,0,120,20 does not hold the data cells of tex/t.png.json" scene9.json -- ocast-manifest tex/t.png.json tex/d.png.json tex/proxy_other.ply.json --out scene9.json
[ "$(json_get scene.json 'd["variables"][0]["pack"]["texture"]["path"], d["dem"]["texture"]["path"]')" = "('tex/t.png', 'tex/dem.png')" ] || fail "paths relative to the manifest"
[ "$(json_get scene.json '"stats" in d["variables"][0], "stats" in d["variables"][1]')" = "(True, False)" ] || fail "stats attached"
# Disagreeing layers: depthid over 0-5000 m against packs over 0-300 m.
ocast-depthid "$H" --out tex/d5000.png
expect_fail 8 "tex/d5000.png.json: depths_m: 40 layers" scene2.json -- ocast-manifest tex/t.png.json tex/d5000.png.json --out scene2.json
# A DEM that does not cover the data.
ocast-dem "$SYNTH/gebco.nc" --region 100,0,110,10 --out tex/dem_small.png
expect_fail 8 "tex/dem_small.png.json: grid.lon: DEM covers" scene3.json -- ocast-manifest tex/t.png.json tex/d.png.json tex/dem_small.png.json --out scene3.json
