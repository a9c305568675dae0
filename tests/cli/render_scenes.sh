# SPDX-License-Identifier: MIT
# Fixture: the scenes the renderer tests draw. hycom: a 12 x 12 degree part of the synthetic
# HYCOM field, 0-300 m, with statistics, DEM and coastline-clipped proxy; roms: the synthetic
# ROMS field (Yellow/Bohai-like, 0-120 m); probe: the all-sea test field of ocast-synth.
source "$(dirname "$0")/lib.sh"
H=104,4,116,16
mkdir -p hycom roms probe
( cd hycom
  ocast-pack "$SYNTH/hycom.nc" --var water_temp --region $H --depth-max 300 --out t.png
  ocast-pack "$SYNTH/hycom.nc" --var salinity --region $H --depth-max 300 --out s.png
  ocast-depthid "$SYNTH/hycom.nc" --depth-max 300 --out d.png
  ocast-stats "$SYNTH/hycom.nc" --var water_temp --region $H --depth-max 300 --out t.stats.json
  ocast-stats "$SYNTH/hycom.nc" --var salinity --region $H --depth-max 300 --out s.stats.json
  ocast-dem "$SYNTH/gebco.nc" --region $H --max-size 512 --out dem.png
  ocast-proxy --land "$SYNTH/land.geojson" --region $H --pack t.png.json --dem dem.png.json --out proxy.ply
  ocast-manifest t.png.json s.png.json d.png.json dem.png.json t.stats.json s.stats.json proxy.ply.json --out scene.json )
( cd roms
  R=117.6,31.9,127.1,41
  ocast-pack "$SYNTH/roms.nc" --var temp --out t.png
  ocast-depthid "$SYNTH/roms.nc" --out d.png
  ocast-stats "$SYNTH/roms.nc" --var temp --out t.stats.json
  ocast-dem "$SYNTH/gebco-roms.nc" --region $R --max-size 512 --out dem.png
  ocast-proxy --land "$SYNTH/land.geojson" --region $R --pack t.png.json --dem dem.png.json --out proxy.ply
  ocast-manifest t.png.json d.png.json dem.png.json t.stats.json proxy.ply.json --out scene.json )
( cd probe
  ocast-synth --kind probe --out probe.nc
  ocast-pack probe.nc --var uniform --out u.png
  ocast-pack probe.nc --var front --out f.png
  ocast-depthid probe.nc --out d.png
  ocast-manifest u.png.json f.png.json d.png.json --out scene.json )
for s in hycom roms probe; do ocast-test-validate $s/scene.json; done
