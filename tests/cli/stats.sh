# SPDX-License-Identifier: MIT
source "$(dirname "$0")/lib.sh"
ocast-stats "$SYNTH/hycom.nc" --var water_temp --depth-max 300 --out t.json
ocast-stats "$SYNTH/hycom.nc" --var salinity --depth-max 300 --out s.json
ocast-test-validate t.json s.json
echo "synthetic HYCOM 0-300 m: T skewness $(json_get t.json 'd["skewness"]') L $(json_get t.json 'd["nonlinear"]["L"]'); S skewness $(json_get s.json 'd["skewness"]') L $(json_get s.json 'd["nonlinear"]["L"]')"
[ "$(json_get t.json '-2.0 < d["skewness"] < -1.2 and d["nonlinear"]["L"] > 1')" = True ] || fail "T skewness about -1.6"
[ "$(json_get s.json '-4.0 < d["skewness"] < -2.5 and d["nonlinear"]["L"] > 1')" = True ] || fail "S skewness about -3"
[ "$(json_get t.json 'sum(d["histogram"]["counts"]) == d["count"] and d["min"] <= d["median"] <= d["max"]')" = True ] || fail "histogram"
ocast-stats "$OCAST_LEVITUS" --var TEMP --region 98.8,-9,130,28 --depth-max 300 --bins 32 --out lev.json
ocast-test-validate lev.json
[ "$(json_get lev.json 'len(d["histogram"]["counts"]), d["skewness"] < 0')" = "(32, True)" ] || fail "levitus stats"
