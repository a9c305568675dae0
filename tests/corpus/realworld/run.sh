#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The real-world corpus (issue 14, item 9): every coastline source Debian gives us (GSHHG
# full/high/intermediate/low/crude through `gmt coast -M -W`, DCW countries through
# `gmt coast -E -M`, Natural Earth 10m/50m/110m from world-atlas) times 12 regions, each region
# with one of the grids we have (Levitus, the monthly World Ocean Atlas subset; ETOPO5/20/60 for
# the seabed), through pack, depthid, dem, stats, proxy, manifest and render.
#
#   run.sh OUT [--subset] [--docs]
#
# OUT gets results.csv (one row per step: region, source, step, exit, seconds, peak MB,
# triangles and footprint km2 (on the rows after the proxy), first line of stderr) and corpus.md (the table). A case passes when every step exits
# 0, or exits with a documented code and one error line; a crash (exit >= 128), exit 1 (internal)
# or a step over its time or memory bound fails the run (exit 1). --subset runs the CI's share
# (5 regions x 4 sources); --docs copies the table and CSV to docs/ (the committed last results).
# Needs the build in build/ (or OCAST_BIN / OCAST_RENDER_BIN) and tools/install-deps.sh --corpus
# (gmt-gshhg-full and -high; without them those sources are reported as skipped).
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../../.." && pwd)
OUT=${1:?usage: run.sh OUT [--subset] [--docs]}
shift
SUBSET=0 DOCS=0
for a in "$@"; do
  case $a in --subset) SUBSET=1 ;; --docs) DOCS=1 ;; *) echo "run.sh: unknown option $a" >&2; exit 2 ;; esac
done
BIN=${OCAST_BIN:-$ROOT/build/tools}
RBIN=${OCAST_RENDER_BIN:-$ROOT/build/renderer}
DATA=/usr/share/ferret-vis/data
ATLAS=/usr/local/share/oceancast/world-atlas
GSHHG_DIR=/usr/share/gmt-gshhg
MAX_SECONDS=${MAX_SECONDS:-120}   # per step
MAX_MB=${MAX_MB:-3072}            # per step
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
CSV=$OUT/results.csv
echo "region,source,step,exit,seconds,peak_mb,triangles,footprint_km2,message" > "$CSV"

# name | region W,S,E,N | grid (levitus|atlas) | DEM (etopo5|etopo20|etopo60) | depth max | DCW codes
REGIONS=(
  "south-china-sea|99,-9,130,28|levitus|etopo5|1000|=AS,=OC"
  "yellow-bohai|117,31,127,41|levitus|etopo5|120|=AS"
  "gulf-of-mexico|-98,18,-80,31|atlas|etopo20|1000|=NA"
  "mediterranean|-6,30,37,46|levitus|etopo20|1000|=EU,=AF,=AS"
  "baltic|9,53,31,66|levitus|etopo5|200|=EU"
  "norwegian-fjords|4,58,16,66|atlas|etopo5|500|=EU"
  "indonesia|95,-11,141,6|levitus|etopo5|1000|=AS,=OC"
  "fiji-tonga|172,-25,-170,-12|levitus|etopo20|1000|=OC"
  "bering-strait|160,50,-150,70|atlas|etopo60|500|=AS,=NA"
  "arctic-80n|-180,80,180,90|levitus|etopo60|1000|=EU,=AS,=NA"
  "antarctic-60s|-180,-80,180,-60|levitus|etopo60|1000|=AN"
  "atlantic-60x60|-60,-30,0,30|atlas|etopo20|2000|=SA,=AF,=NA"
)
SOURCES=(gshhg-f gshhg-h gshhg-i gshhg-l gshhg-c dcw ne10 ne50 ne110)
if [ "$SUBSET" = 1 ]; then
  REGIONS=("${REGIONS[1]}" "${REGIONS[4]}" "${REGIONS[7]}" "${REGIONS[9]}" "${REGIONS[10]}")
  SOURCES=(gshhg-c gshhg-l ne50 ne110)
fi

FAILED=0
# step REGION SOURCE STEP LOG COMMAND...: runs a step under /usr/bin/time and records it.
step() {
  local region=$1 source=$2 name=$3 log=$4
  shift 4
  local rc=0
  /usr/bin/time -f "%e %M" -o "$log.time" timeout "$MAX_SECONDS" "$@" >/dev/null 2>"$log" || rc=$?
  local secs mb msg
  secs=$(awk 'END {print $1}' "$log.time" 2>/dev/null)
  mb=$(awk 'END {printf "%.0f", $2 / 1024}' "$log.time" 2>/dev/null)
  msg=$(grep -m1 -E ': (error|internal error|warning):' "$log" | tr ',"' ';'"'" | cut -c1-300)
  local verdict=ok
  if [ "$rc" -ge 124 ] || [ "$rc" -eq 1 ]; then verdict=FAIL
  elif [ "$rc" -ne 0 ] && [ "$(grep -c 'error' "$log")" -ne 1 ]; then verdict=FAIL
  elif [ "${mb:-0}" -gt "$MAX_MB" ]; then verdict=FAIL
  fi
  [ "$verdict" = FAIL ] && FAILED=$((FAILED + 1))
  echo "$region,$source,$name,$rc,$secs,$mb,${TRIS:-},${AREA:-},\"$msg\"" >> "$CSV"
  printf '%-18s %-8s %-9s exit %-3s %6ss %6s MB %s\n' "$region" "$source" "$name" "$rc" "$secs" "$mb" "$([ "$verdict" = FAIL ] && echo FAIL)"
  return "$rc"
}

# land SOURCE REGION DCW DIR: writes DIR/land.geojson (or names the world-atlas file) for a source.
land_file() {
  local source=$1 region=$2 dcw=$3 dir=$4
  IFS=, read -r w s e n <<<"$region"
  [ "$(awk -v w="$w" -v e="$e" 'BEGIN {print (e < w)}')" = 1 ] && e=$((e + 360))  # GMT wants E > W
  local R="-R$w/$e/$s/$n"
  case $source in
    ne10) echo "$ATLAS/land-10m.json" ;;
    ne50) echo "$ATLAS/land-50m.json" ;;
    ne110) echo "$ATLAS/land-110m.json" ;;
    gshhg-*)
      local d=${source#gshhg-}
      [ -e "$GSHHG_DIR/binned_GSHHS_$d.nc" ] || return 3
      gmt coast "$R" -D"$d" -W1 -M > "$dir/gmt.txt" 2>/dev/null &&
        python3 "$ROOT/tests/cli/gmt_segments.py" "$dir/gmt.txt" "$dir/land.geojson" >/dev/null && echo "$dir/land.geojson" ;;
    dcw)
      gmt coast "$R" -E"$dcw" -M > "$dir/gmt.txt" 2>/dev/null &&
        python3 "$ROOT/tests/cli/gmt_segments.py" "$dir/gmt.txt" "$dir/land.geojson" >/dev/null && echo "$dir/land.geojson" ;;
  esac
}

for entry in "${REGIONS[@]}"; do
  IFS='|' read -r name region grid dem depth dcw <<<"$entry"
  dir=$OUT/$name
  rm -rf "$dir" && mkdir -p "$dir"
  TRIS= AREA=
  case $grid in
    levitus) nc=$DATA/levitus_climatology.cdf var=TEMP time=() ;;
    atlas) nc=$DATA/ocean_atlas_subset.nc var=TEMP time=(--time 7) ;;
  esac
  demnc=$DATA/$dem.cdf
  ok=1
  step "$name" "$grid" pack "$dir/pack.log" "$BIN/ocast-pack" "$nc" --var $var "${time[@]}" --region "$region" --depth-max "$depth" --out "$dir/temp.png" || ok=0
  step "$name" "$grid" depthid "$dir/depthid.log" "$BIN/ocast-depthid" "$nc" --var $var --depth-max "$depth" --out "$dir/depth.png" || ok=0
  step "$name" "$dem" dem "$dir/dem.log" "$BIN/ocast-dem" "$demnc" --var ROSE --region "$region" --out "$dir/dem.png" || ok=0
  step "$name" "$grid" stats "$dir/stats.log" "$BIN/ocast-stats" "$nc" --var $var "${time[@]}" --region "$region" --depth-max "$depth" --out "$dir/temp.stats.json" || ok=0
  [ "$ok" = 1 ] || continue
  for source in "${SOURCES[@]}"; do
    sdir=$dir/$source
    mkdir -p "$sdir"
    TRIS= AREA=
    if ! land=$(land_file "$source" "$region" "$dcw" "$sdir"); then
      echo "$name,$source,land,,,,,,\"skipped: gmt-gshhg-${source#gshhg-} data not installed (tools/install-deps.sh --corpus)\"" >> "$CSV"
      echo "$name $source: skipped (not installed)"
      continue
    fi
    step "$name" "$source" proxy "$sdir/proxy.log" "$BIN/ocast-proxy" --land "$land" --region "$region" --pack "$dir/temp.png.json" \
      --dem "$dir/dem.png.json" --out "$sdir/proxy.ply" || continue
    read -r TRIS AREA < <(python3 -c "import json,sys; d = json.load(open(sys.argv[1])); print(d['mesh']['triangles'], round(d['footprint_area_km2']))" "$sdir/proxy.ply.json")
    step "$name" "$source" manifest "$sdir/manifest.log" "$BIN/ocast-manifest" "$dir/temp.png.json" "$dir/depth.png.json" \
      "$dir/dem.png.json" "$dir/temp.stats.json" "$sdir/proxy.ply.json" --out "$sdir/scene.json" || continue
    step "$name" "$source" render "$sdir/render.log" "$RBIN/ocast-render" "$sdir/scene.json" --width 320 --height 200 \
      --out "$sdir/render.png" || continue
  done
done

python3 "$ROOT/tests/corpus/realworld/table.py" "$CSV" "$OUT/corpus.md" "$SUBSET" \
  "$(date -u +%Y-%m-%d) at commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown), $(nproc) cores"
if [ "$DOCS" = 1 ]; then
  mkdir -p "$ROOT/docs/corpus"
  cp "$CSV" "$ROOT/docs/corpus/results.csv"
  cp "$OUT/corpus.md" "$ROOT/docs/corpus.md"
fi
echo "run.sh: $(($(wc -l < "$CSV") - 1)) steps, $FAILED failed; table in $OUT/corpus.md"
[ "$FAILED" -eq 0 ]
