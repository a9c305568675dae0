#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Time and peak memory of every tool on a regional-forecast-size ROMS history file: a
# 1000 x 800 x 30 rho grid from ocast-synth --kind roms-native, one time step, through pack,
# depthid, dem, stats, proxy and manifest; then the memory guard (exit 6) on a pack asked to
# fit in 1 GiB. Not part of CI (about two minutes here); its last results are committed.
#   tests/bench/roms-native-size.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/roms-native-size.md)
source "$(dirname "$0")/lib.sh" "$@"
bin=$T
land=${LAND:-/usr/local/share/oceancast/world-atlas/land-10m.json}
cd "$work"
rows=()
step() {  # NAME COMMAND...: runs it under /usr/bin/time, records seconds and peak RSS
  local name=$1
  shift
  /usr/bin/time -f "%e %M" -o t.txt "$@" 2> log.txt || { cat log.txt >&2; exit 1; }
  read -r secs kb < t.txt
  rows+=("| $name | $secs | $((kb / 1024)) |")
  echo "$name: $secs s, $((kb / 1024)) MiB" >&2
}
step "ocast-synth --kind roms-native --size 1000x800x30" "$bin/ocast-synth" --kind roms-native --size 1000x800x30 --steps 1 --out roms.nc
region=$(python3 -c "import json; r = json.load(open('/dev/stdin')); print(','.join(str(r[k]) for k in ('west','south','east','north')))" \
  <<< "$("$bin/ocast-pack" roms.nc --var h --out h.png 2>/dev/null && python3 -c "import json; print(json.dumps(json.load(open('h.png.json'))['region']))")")
step "ocast-pack temp" "$bin/ocast-pack" roms.nc --var temp --out temp.png
step "ocast-depthid" "$bin/ocast-depthid" roms.nc --var temp --out depth.png
step "ocast-dem (h)" "$bin/ocast-dem" roms.nc --region "$region" --out dem.png
step "ocast-stats temp (volume-weighted native cells)" "$bin/ocast-stats" roms.nc --var temp --out temp.stats.json
step "ocast-proxy (Natural Earth 10m)" "$bin/ocast-proxy" --land "$land" --region "$region" --pack temp.png.json --dem dem.png.json --out proxy.ply
step "ocast-manifest" "$bin/ocast-manifest" temp.png.json depth.png.json dem.png.json temp.stats.json proxy.ply.json --out scene.json
set +e
"$bin/ocast-pack" roms.nc --var temp --memory-limit 1G --out guarded.png 2> guard.txt
guard=$?
set -e
[[ $guard == 6 && ! -e guarded.png ]] || { echo "memory guard: expected exit 6 and no output, got $guard" >&2; exit 1; }
grid=$(python3 -c "import json; d = json.load(open('temp.png.json')); g = d['grid']; r = d['resampling']; e = r['error_estimate']
print(f\"{g['lon']['count']} x {g['lat']['count']} x {len(g['depths_m'])} cells at {r['resolution_deg']} degrees; midpoint error estimate p99 {e['p99']:.3g}, max {e['max']:.3g} {e['units']}\")")
report=$(cat <<MD
# ROMS-native size benchmark

\`tests/bench/roms-native-size.sh\` on $(nproc) cores, $(date -u +%Y-%m-%d), commit $(git -C "$here" rev-parse --short HEAD).
A 1000 x 800 x 30 rho grid (one time step, $(du -m roms.nc | cut -f1) MB) resampled to $grid.

| step | seconds | peak MiB |
|---|---|---|
$(printf '%s\n' "${rows[@]}")

Memory guard: \`ocast-pack --memory-limit 1G\` exits 6 with no output: $(sed 's/^ocast-pack: error: //' guard.txt)
MD
)
echo "$report"
[[ $docs == --docs ]] && printf '%s\n' "$report" > "$here/docs/bench/roms-native-size.md"
exit 0
