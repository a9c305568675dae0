# SPDX-License-Identifier: MIT
# Bad input: one line naming the file/variable, a documented exit code, no output file.
source "$(dirname "$0")/lib.sh"
H="$SYNTH/hycom.nc"
expect_fail 4 "hycom.nc: no variable named 'temperature'" o.png -- ocast-pack "$H" --var temperature --out o.png
expect_fail 4 "no variable named 'TEMPX'" o.png -- ocast-stats "$OCAST_LEVITUS" --var TEMPX --out o.png
# Non-monotonic latitude axis, written with ncgen.
cat > nonmono.cdl <<'CDL'
netcdf nonmono {
dimensions: lat = 4 ; lon = 3 ;
variables:
  double lat(lat) ; lat:units = "degrees_north" ;
  double lon(lon) ; lon:units = "degrees_east" ;
  float sst(lat, lon) ;
data:
  lat = 0, 1, 3, 2 ; lon = 10, 11, 12 ; sst = 1,2,3,4,5,6,7,8,9,10,11,12 ;
}
CDL
ncgen -o nonmono.nc nonmono.cdl
expect_fail 4 "nonmono.nc: axis 'lat': axis is not strictly monotonic" o.png -- ocast-pack nonmono.nc --var sst --out o.png
expect_fail 4 "axis is not strictly monotonic" o.json -- ocast-stats nonmono.nc --var sst --out o.json
# Truncated file.
head -c 200000 "$H" > truncated.nc
expect_fail 3 "truncated.nc: " o.png -- ocast-pack truncated.nc --var water_temp --out o.png
# Garbage, empty, missing.
head -c 5000 /dev/urandom > garbage.nc
expect_fail 3 "garbage.nc: not a readable NetCDF file" o.png -- ocast-pack garbage.nc --var v --out o.png
: > empty.nc
expect_fail 3 "empty.nc: not a readable NetCDF file" o.png -- ocast-depthid empty.nc --out o.png
expect_fail 3 "missing.nc: cannot open file" o.png -- ocast-pack missing.nc --var v --out o.png
expect_fail 3 "missing.tif: cannot open file" o.png -- ocast-dem missing.tif --region 0,0,1,1 --out o.png
expect_fail 3 "garbage.nc: GDAL cannot read it as a raster" o.png -- ocast-dem garbage.nc --region 0,0,1,1 --out o.png
# Region outside the data.
expect_fail 5 "region 0,50,10,60 contains no" o.png -- ocast-pack "$H" --var water_temp --region 0,50,10,60 --out o.png
expect_fail 5 "contains no" o.png -- ocast-dem "$SYNTH/gebco.nc" --region -60,50,-50,60 --out o.png
# Depth and time selections.
expect_fail 5 "--time 3 is out of range" o.png -- ocast-pack "$H" --var water_temp --time 3 --out o.png
expect_fail 5 "depth range 300 m at --resolution 0.01 m needs more than 16384 texels" o.png -- ocast-depthid "$H" --depth-max 300 --resolution 0.01 --out o.png
# Memory limit: refused before allocating, saying how much was asked.
expect_fail 6 "(391 x 463 x 40 cells): needs 56.6 MiB, more than the memory limit of 10.0 MiB" o.png -- ocast-pack "$H" --var water_temp --memory-limit 10M --out o.png
# Usage errors.
expect_fail 2 "--region '1,2,3'" o.png -- ocast-pack "$H" --var water_temp --region 1,2,3 --out o.png
expect_fail 2 "see --help" o.png -- ocast-pack "$H" --out o.png
expect_fail 2 "--kind" o.nc -- ocast-synth --kind mars --out o.nc
# Output folder that does not exist.
expect_fail 7 "nodir/o.png: cannot create" nodir/o.png -- ocast-pack "$H" --var water_temp --depth-max 10 --out nodir/o.png
