#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole chain against data size: ocast-synth HYCOM-like volumes of about 1 M to 150 M cells
# (40 levels, 0-5000 m, over the HYCOM example's region) and the global 1/12-degree HYCOM grid's
# shape, 4500 x 3298 x 40 (593 M cells), each through pack, depthid, dem, stats, proxy and
# manifest, then ocast-render at 1280x720 with the default view and settings. For each size: the
# seconds and peak host MiB of ocast-pack and ocast-render, the atlas PNG's size, the level of
# detail the volume is drawn at, its texture texels, the GPU memory the renderer allocated
# (textures and buffers; the driver's own overhead is not counted) and the frame time.
# Not part of CI (about 8 minutes here, most of it the largest size; SIZES="..." picks sizes);
# its last results are committed.
#   tests/bench/size-sweep.sh [BUILD_DIR] [--docs]   (--docs writes docs/bench/size-sweep.md)
source "$(dirname "$0")/lib.sh" "$@"
sizes=${SIZES:-181x138x40 572x437x40 1144x874x40 2215x1693x40 4500x3298x40}
region=98.8,-9,130,28
"$T/ocast-synth" --kind gebco --region "$region" --out "$work/gebco.nc" 2> /dev/null
"$T/ocast-synth" --kind land --out "$work/land.geojson" 2> /dev/null
"$T/ocast-dem" "$work/gebco.nc" --region "$region" --out "$work/dem.png" 2> /dev/null
timed() {  # FILE COMMAND...: runs it under /usr/bin/time, seconds and peak KiB into FILE
  local file=$1
  shift
  /usr/bin/time -f "%e %M" -o "$file" "$@" 2> "$work/log.txt" || { cat "$work/log.txt" >&2; exit 1; }
}
rows=()
gl=
for size in $sizes; do
  d=$work/$size
  mkdir -p "$d"
  echo "size-sweep: $size" >&2
  "$T/ocast-synth" --kind hycom --size "$size" --out "$d/hycom.nc" 2> /dev/null
  timed "$d/pack.t" "$T/ocast-pack" "$d/hycom.nc" --var water_temp --depth-max 5000 --out "$d/temp.png"
  "$T/ocast-depthid" "$d/hycom.nc" --depth-max 5000 --out "$d/depth.png" 2> /dev/null
  "$T/ocast-stats" "$d/hycom.nc" --var water_temp --depth-max 5000 --out "$d/temp.stats.json" 2> /dev/null
  "$T/ocast-proxy" --land "$work/land.geojson" --region "$region" --pack "$d/temp.png.json" --dem "$work/dem.png.json" \
    --out "$d/proxy.ply" 2> /dev/null
  "$T/ocast-manifest" "$d/temp.png.json" "$d/depth.png.json" "$work/dem.png.json" "$d/temp.stats.json" "$d/proxy.ply.json" \
    --out "$d/scene.json" 2> /dev/null
  rm "$d/hycom.nc"
  timed "$d/render.t" "$R/ocast-render" "$d/scene.json" --frames 3 --stats-json "$d/render.json" --out "$d/image.png"
  # A close-up (300 km, pitch 60, over the region's middle): where the volume is drawn as blocks,
  # the view's cells come from bricks (renderer/cpu/bricks.hpp).
  "$R/ocast-render" "$d/scene.json" --camera 114.4,9.5,300,0,60 --stats-json "$d/close.json" --out "$d/close.png" 2> "$d/close.err"
  bricks=$(stat "$d/close.json" "'; '.join(f\"{l['bricks']} of {l['block']} x {l['block']}\" for l in d['volume_texture']['bricks']['levels'] + [d['volume_texture']['bricks']['floor']]) if 'bricks' in d['volume_texture'] else 'none'")
  read -r pack_s pack_kb < "$d/pack.t"
  read -r render_s render_kb < "$d/render.t"
  cells=$(stat "$d/temp.png.json" "d['grid']['lon']['count'] * d['grid']['lat']['count'] * len(d['grid']['depths_m'])")
  rows+=("| ${size//x/ x } | $(python3 -c "print(f'{$cells / 1e6:.1f}')") | $pack_s | $((pack_kb / 1024)) | $(python3 -c "print(f'{$(wc -c < "$d/temp.png") / 2**20:.1f}')") \
| $render_s | $((render_kb / 1024)) | $(stat "$d/render.json" "d['volume_texture']['lod']") \
| $(stat "$d/render.json" "' x '.join(map(str, d['volume_texture']['size']))") \
| $(stat "$d/render.json" "round(d['gpu_bytes']['total'] / 2**20, 1)") | $(stat "$d/render.json" "round(d['frame_ms'], 1)") \
| $bricks | $(stat "$d/close.json" "round(d['gpu_bytes']['total'] / 2**20, 1)") | $(stat "$d/close.json" "round(d['frame_ms'], 1)") |")
  gl=$(stat "$d/render.json" "d['gl']")
  printf '%s\n' "${rows[-1]}" >&2
  rm -rf "$d"
done
table=$(cat <<MD
| volume (cells) | M cells | pack s | pack peak MiB | atlas MiB | render s (load, 3 frames) | render peak MiB | level (f x f) | texture texels | GPU MiB | ms per frame | close-up bricks | close-up GPU MiB | close-up ms per frame |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
$(printf '%s\n' "${rows[@]}")
MD
)
about="ocast-synth --kind hycom volumes over 98.8-130E, 9S-28N, 40 levels to 5000 m, the synthetic land and DEM; ocast-render at 1280x720, default view and settings, median of 3 frames; the close-up: --camera 114.4,9.5,300,0,60, one frame (bricks: per block side, the floor's last, none where every cell fits one texture; the floor, every brick of one coarse level over the whole scene, comes with a view's first brick). \"render s\" is the whole command (loading the atlas, building the texture, 3 frames); \"GPU MiB\" is what the renderer allocated (textures, buffers, renderbuffer), not the driver's overhead."
echo "$table"
write_doc size-sweep "Size sweep" "$gl, $(nproc) cores" "$about" "$table"
