# SPDX-License-Identifier: MIT
# The same inputs give byte-identical outputs.
source "$(dirname "$0")/lib.sh"
for run in a b; do
  mkdir -p $run
  (cd $run
   ocast-synth --kind roms --seed 7 --out roms.nc
   ocast-synth --kind land --out land.geojson
   ocast-pack roms.nc --var temp --out t.png
   ocast-depthid roms.nc --out d.png
   ocast-stats roms.nc --var salt --out s.json
   ocast-dem "$SYNTH/gebco-roms.nc" --region 117.6,31.9,127.1,41 --max-size 200 --out dem.png
   ocast-manifest t.png.json d.png.json dem.png.json --out scene.json) 2>/dev/null
done
for f in roms.nc land.geojson t.png t.png.json d.png d.png.json s.json dem.png dem.png.json scene.json; do
  cmp a/$f b/$f || fail "$f differs between two runs"
done
ocast-synth --kind roms --seed 8 --out other.nc 2>/dev/null
! cmp -s a/roms.nc other.nc || fail "the seed changes nothing"
echo "byte-identical: 10 files"
