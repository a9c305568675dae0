# SPDX-License-Identifier: MIT
# ocast-proxy across the antimeridian and round the poles, on land we did not make: Natural Earth
# 110m (world-atlas TopoJSON, whose rings cross 180 as stitched edges: Wrangel Island, Chukotka,
# Antarctica) and GSHHG low through gmt coast -M -W (lines at -180..180, lakes included). The
# sea area of each footprint is checked against GMT's own land mask (gmt grdlandmask, GSHHG
# crude, ocean only), an independent rasterization of the same coast. Before the fix the
# stitched Wrangel ring made a band of false land round the globe at 70.8-71.6N (the Barents
# scene lost 71.0-71.5N), and Alaska's lakes turned GSHHG's land side over (land as sea).
source "$(dirname "$0")/lib.sh"
NE=/usr/local/share/oceancast/world-atlas/land-110m.json
[ -r "$NE" ] || fail "missing $NE (tools/install-deps.sh installs world-atlas)"
command -v gmt >/dev/null || fail "gmt not found (tools/install-deps.sh installs gmt and gmt-gshhg-low)"

# Sea area (km^2) of W/E/S/N by gmt grdlandmask at 0.05 degrees, GSHHG low, lakes as land.
mask_sea() {
  gmt grdlandmask -R"$1" -I0.05 -Dl -N1/0/0/0/0 -r -Gmask.nc || fail "gmt grdlandmask -R$1"
  gmt grd2xyz mask.nc | awk 'BEGIN { r = 6371; d = 0.05 * atan2(0, -1) / 180 }
    $3 == 1 { s += r * r * d * d * cos($2 * atan2(0, -1) / 180) } END { printf "%d\n", s }'
}

# name region(W,S,E,N) gmt-region(W/E/S/N) tolerance(NE, as % of the mask's sea)
while read -r name region gmt_region ne_pct; do
  gmt coast -R"$gmt_region" -Dl -M -W > "$name.gmt" || fail "gmt coast -R$gmt_region"
  ocast-proxy --land "$NE" --region "$region" --depth-max 100 --tolerance 5000 --out "$name-ne.ply" 2>/dev/null || fail "$name: Natural Earth proxy"
  ocast-proxy --land "$name.gmt" --region "$region" --depth-max 100 --tolerance 5000 --out "$name-gshhg.ply" 2>/dev/null || fail "$name: GSHHG proxy"
  ocast-test-validate "$name-ne.ply.json"
  sea=$(mask_sea "$gmt_region")
  python3 - "$name" "$sea" "$ne_pct" "$name-ne.ply.json" "$name-gshhg.ply.json" <<'PY' || fail "$name: footprint against gmt grdlandmask"
import json, sys
name, sea, ne_pct = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
ne, gshhg = (json.load(open(f)) for f in sys.argv[4:6])
a_ne, a_g = ne["footprint_area_km2"], gshhg["footprint_area_km2"]
print(f"{name}: sea {sea:.4g} km2 by grdlandmask; proxy footprint GSHHG low {a_g:.4g} ({100 * (a_g / sea - 1):+.2f}%), "
      f"Natural Earth 110m {a_ne:.4g} ({100 * (a_ne / sea - 1):+.2f}%), {ne['land']['antimeridian_rings']} NE rings unwrapped")
# The same coast, two rasterizations: the mask's 0.05 degree cells against exact polygons.
assert abs(a_g / sea - 1) < 0.01, "GSHHG low footprint is not the mask's sea"
# Natural Earth is another coast (its Antarctica has no ice shelves: the Ross Ice Shelf is sea).
assert abs(a_ne / sea - 1) < ne_pct / 100, "Natural Earth footprint too far from the mask's sea"
assert ne["land"]["antimeridian_rings"] > 0 and ne["land"]["land_side"] == "left"
PY
done <<'EOF'
bering 160,55,-160,75 160/200/55/75 2
ross 160,-80,-150,-60 160/210/-80/-60 6
barents 10,66,60,82 10/60/66/82 2
south-cap -180,-90,180,-60 -180/180/-90/-60 9
arctic -180,60,180,90 -180/180/60/90 2
EOF
echo "ok: footprints across the antimeridian and round both poles match GMT's land mask"
