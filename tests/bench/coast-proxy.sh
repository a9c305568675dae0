#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The minimal proxy against the reference on real data, where coasts decide: three Levitus scenes
# (1 degree, ETOPO5, Natural Earth 10m: the South China Sea and Yellow/Bohai examples and the
# Barents Sea, 10-60E 66-82N, 0-500 m), each drawn with the minimal proxy at its default coast
# margin, with --coast-margin 0 (cut at the coast file's coast) and with the shell. For each: PSNR
# against ocast-reference at 320x180 (64 sub-steps; default settings and sf 20, the volume alone), and at
# 1280x720 the frame time (median of 5) and samples per ray, and the proxy's volume against the
# double shell. Then five scenes without a DEM (below). Not part of CI (about four minutes
# here); its last results are committed.
#   tests/bench/coast-proxy.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/coast-proxy.md)
source "$(dirname "$0")/lib.sh" "$@"
psnr() { "$T/ocast-compare" "$1" "$2" --json-out "$work/cmp.json" > /dev/null && stat "$work/cmp.json" "round(d['psnr'], 2)"; }
rows=()
for scene in south-china-sea:98.8,-9,130,28 yellow-bohai:117.6,31.9,127.1,41 barents:10,66,60,82; do
  name=${scene%%:*} region=${scene#*:} out=$work/$name
  if [ "$name" = barents ]; then levitus_scene "$out" "$region" 500
  else make -s -C "$here/examples/$name" OUT="$out" BIN="$T" RBIN="$R" "$out/scene.json" > /dev/null; fi
  "$R/ocast-reference" "$out/scene.json" --width 320 --height 180 --no-legend --substeps 64 --out "$work/ref.png" 2> /dev/null
  for variant in minimal margin0 shell; do
    v=$work/$name-$variant
    mkdir -p "$v" && cp "$out"/*.png "$out"/*.json "$out"/proxy.ply "$v"/
    proxy=()
    case $variant in
      margin0) rm "$v/scene.json"
        "$T/ocast-proxy" --land "$NE" --region "$region" --pack "$v/temp.png.json" --dem "$v/dem.png.json" --coast-margin 0 --out "$v/proxy.ply" 2> /dev/null
        (cd "$v" && "$T/ocast-manifest" temp.png.json salt.png.json depth.png.json dem.png.json temp.stats.json salt.stats.json proxy.ply.json --out scene.json > /dev/null) ;;
      shell) proxy=(--proxy shell) ;;
    esac
    r=("$R/ocast-render" "$v/scene.json" "${proxy[@]}")
    "${r[@]}" --width 320 --height 180 --terrain off --globe off --no-legend --out "$v/a.png" 2> /dev/null
    "${r[@]}" --width 320 --height 180 --terrain off --globe off --no-legend --sf 20 --out "$v/b.png" 2> /dev/null
    "${r[@]}" --width 1280 --height 720 --frames 5 --stats-json "$v/s.json" --out "$v/c.png" 2> /dev/null
    ratio=$([ "$variant" = shell ] && echo 1 || stat "$v/proxy.ply.json" "round(d['volume_ratio'], 3)")
    rows+=("| $name | $variant | $(psnr "$v/a.png" "$work/ref.png") | $(psnr "$v/b.png" "$work/ref.png") | $(stat "$v/s.json" "round(d['frame_ms'])") | $(stat "$v/s.json" "round(d['samples_per_ray']['mean'], 1)") | $ratio |")
  done
done
table=$(printf '%s\n' "| scene | proxy | PSNR default (dB) | PSNR sf 20 (dB) | 1280x720 ms | samples per ray | volume / double shell |" "|---|---|---:|---:|---:|---:|---:|" "${rows[@]}")
# Without a DEM the data's own cells end the water, and the minimal proxy's bottom must reach the
# layer below each column's deepest valid one: five scenes from data we did not make (Levitus and
# NOAA's monthly atlas, January), across the antimeridian and round the pole, the minimal proxy
# (Natural Earth, the default margin: 1.5 pack cells plus the simplification) against the shell.
nodem=()
for scene in "${real_scenes[@]:0:5}"; do  # lib.sh's first five, all TEMP without a DEM
  read -r name src var region depth land camera <<< "$scene"
  [ "$camera" = - ] && camera=
  v=$work/nodem-$name
  nodem_scene "$v" "$src" "$var" "$region" "$depth" "$land"
  view=(--width 320 --height 180 --no-legend ${camera:+--camera "$camera"})
  "$R/ocast-reference" "$v/scene.json" "${view[@]}" --substeps 64 --out "$v/ref.png" 2> /dev/null
  for proxy in minimal shell; do
    r=("$R/ocast-render" "$v/scene.json" --proxy "$proxy" ${camera:+--camera "$camera"} --no-legend)
    "${r[@]}" --width 320 --height 180 --terrain off --globe off --out "$v/a.png" 2> /dev/null
    "${r[@]}" --width 1280 --height 720 --frames 5 --stats-json "$v/s.json" --out "$v/c.png" 2> /dev/null
    ratio=$([ "$proxy" = shell ] && echo 1 || stat "$v/p.ply.json" "round(d['volume_ratio'], 3)")
    nodem+=("| $name | $(basename "$src") | $region, 0-$depth m | $(basename "$land") | $proxy | $(psnr "$v/a.png" "$v/ref.png") | $(stat "$v/s.json" "round(d['frame_ms'])") | $ratio |")
  done
done
table+=$'\n'$(printf '%s\n' "" "## Without a DEM" "" \
  "The data's own cells end the water (TEMP; the atlas's January). PSNR against \`ocast-reference\` at 320x180 (64 sub-steps, the volume alone, default settings); frame time the median of 5 frames at 1280x720 with the globe." "" \
  "| scene | data | region | land | proxy | PSNR default (dB) | 1280x720 ms | volume / double shell |" "|---|---|---|---|---|---:|---:|---:|" "${nodem[@]}")
echo "$table"
write_doc coast-proxy "The minimal proxy on real coasts" "$(stat "$v/s.json" "d['gl']")" \
  "\`minimal\`: the proxy at its default coast margin (one DEM pixel plus the simplification); \`margin0\`: \`--coast-margin 0\`; \`shell\`: \`--proxy shell\`. PSNR against \`ocast-reference\` at 320x180 (the volume alone); frame time the median of 5 frames at 1280x720 with terrain and globe." \
  "$table"
