# SPDX-License-Identifier: MIT
# ocast-reference and ocast-compare as programs: the reference image of the HYCOM scene and the
# renderer's volume-only image of the same view agree (default settings >= 40 dB, as the
# benchmark measures), an image compared with itself is identical, and every JSON document the
# three programs write validates against its schema; the level of detail and bricks, skipping
# in bricks, the GPU memory count, pre-integration, the transfer-function-aware step, early
# termination and the step at the seabed against the reference, and rays along a reach's edge
# and across its corner.
source "$(dirname "$0")/lib.sh"
# compare_sfs NAME REF "SF..." SCENE ARGS...: the volume alone (ocast-render SCENE ARGS) at each
# sf as NAME_SF.png, compared with REF into NAMEcmp_SF.json.
compare_sfs() {
  local name=$1 ref=$2 sfs=$3 scene=$4 sf
  shift 4
  for sf in $sfs; do
    ocast-render "$scene" "$@" --terrain off --globe off --sf "$sf" --out "${name}_$sf.png"
    ocast-compare "${name}_$sf.png" "$ref" --json-out "${name}cmp_$sf.json" > /dev/null
  done
}
S="$OCAST_WORK/render_scenes/hycom/scene.json"
view=(--camera 110,10,1500,20,45 --width 160 --height 90 --no-legend)
ocast-reference "$S" "${view[@]}" --out ref.png --stats-json ref.json
ocast-render "$S" "${view[@]}" --terrain off --globe off --out gpu.png --stats-json gpu.json
ocast-compare gpu.png ref.png --json-out cmp.json > cmp.txt
ocast-compare ref.png ref.png --json > same.json
ocast-test-validate ref.json gpu.json cmp.json same.json
python3 - <<'PY'
import json
ref, gpu, cmp, same = (json.load(open(f)) for f in ("ref.json", "gpu.json", "cmp.json", "same.json"))
assert ref["covered_pixels"] > 1000 and ref["nyquist_samples_per_ray"] > 0, ref
assert gpu["covered_pixels"] > 1000, gpu
assert cmp["width"] == 160 and cmp["height"] == 90, cmp
assert cmp["psnr"] >= 40, cmp
assert 0 < cmp["rmse"] < 0.01, cmp
assert same["psnr"] == 999 and same["rmse"] == 0 and same["ssim"] == 1, same
print(f"reference vs renderer: PSNR {cmp['psnr']:.2f} dB, SSIM {cmp['ssim']:.4f}")
PY
grep -q "PSNR" cmp.txt || fail "ocast-compare's text output"
# Level of detail: with the largest 3D texture side capped at 64 the 151 x 150-cell volume is
# drawn as 3 x 3 blocks (51 x 50 texels of 4 bytes), says so, and stays as close to the reference.
ocast-render "$S" "${view[@]}" --terrain off --globe off --max-texture 64 --bricks off --out lod.png --stats-json lod.json 2> lod.err
grep -q "drawn as 51 x 50 blocks of 3 x 3" lod.err || fail "no level-of-detail message: $(cat lod.err)"
ocast-compare lod.png ref.png --json-out lodcmp.json > /dev/null
ocast-test-validate lod.json
python3 - <<'PY'
import json
gpu, lod, cmp, full = (json.load(open(f)) for f in ("gpu.json", "lod.json", "lodcmp.json", "cmp.json"))
nz = gpu["volume_texture"]["size"][2]
assert gpu["volume_texture"] == {"size": [151, 150, nz], "lod": 1, "block": [1, 1], "bytes": 151 * 150 * nz * 4}, gpu["volume_texture"]
assert lod["volume_texture"] == {"size": [51, 50, nz], "lod": 3, "block": [3, 3], "bytes": 51 * 50 * nz * 4}, lod["volume_texture"]
# Block averages lose what a pixel could still show (a cell is about a pixel here): 5.4 dB from
# every cell's 71.3 (with the step's water cut at the seabed's crossing, 2026-12-18; 3.4 from 68.6
# before it, 1.3 from 65.2 before the reference's exact seabed cut, and 0.06 with the
# first-order sum, whose errors hid the loss). The blocks' grid placed one cell east loses 26 dB.
assert cmp["psnr"] >= full["psnr"] - 6.5, (cmp["psnr"], full["psnr"])
print(f"level of detail 3: PSNR {cmp['psnr']:.2f} dB against the reference (every cell: {full['psnr']:.2f})")
PY
# Bricks: capped at 64 the volume is 3 x 3 blocks, but a close-up straight down at 150 km sees
# 45 x 34 cells, each wider than a pixel: the view asks for bricks of single cells, and the
# image is the uncapped one (measured: identical), while without bricks it is not (61.6 dB).
close=(--camera 110,10,150,20,0 --width 160 --height 90 --no-legend --terrain off --globe off)
ocast-render "$S" "${close[@]}" --out close_full.png
ocast-render "$S" "${close[@]}" --max-texture 64 --out close_win.png --stats-json close_win.json 2> close_win.err
ocast-render "$S" "${close[@]}" --max-texture 64 --bricks off --out close_off.png --stats-json close_off.json 2> /dev/null
grep -q "the view's cells as [0-9]* bricks of 32 x 32 ([0-9]* of blocks 1 x 1; [0-9]* uploaded" close_win.err || fail "no bricks message: $(cat close_win.err)"
ocast-compare close_win.png close_full.png --json-out close_win_cmp.json > /dev/null
ocast-compare close_off.png close_full.png --json-out close_off_cmp.json > /dev/null
ocast-test-validate close_win.json
python3 - <<'PY'
import json
win, off, cw, co = (json.load(open(f)) for f in ("close_win.json", "close_off.json", "close_win_cmp.json", "close_off_cmp.json"))
b = win["volume_texture"]["bricks"]
nz = win["volume_texture"]["size"][2]
assert b["levels"] == [{"block": 1, "bricks": b["count"]}] and 1 <= b["count"] <= 4 and win["volume_texture"]["lod"] == 3, b
assert b["pool"][2] == nz and b["pool_bytes"] == 4 * b["pool"][0] * b["pool"][1] * nz, b
assert "bricks" not in off["volume_texture"], off["volume_texture"]
assert cw["psnr"] >= 80 and co["psnr"] <= 70, (cw["psnr"], co["psnr"])
# Every frame of the close-up draws bricks, so the volume texture is never allocated: the floor
# in the pool holds its cells (0 bytes); without bricks it holds 51 x 50 blocks.
assert win["volume_texture"]["bytes"] == 0 and off["volume_texture"]["bytes"] == 51 * 50 * nz * 4, (win["volume_texture"], off["volume_texture"])
held = off["gpu_bytes"]["textures"] - off["volume_texture"]["bytes"] + b["pool_bytes"]
assert held <= win["gpu_bytes"]["textures"] < off["gpu_bytes"]["textures"] + b["pool_bytes"], (win["gpu_bytes"], off["gpu_bytes"], b["pool_bytes"])
print(f"bricks: {b['count']} of single cells, {cw['psnr']:.1f} dB from the uncapped image, without them {co['psnr']:.1f} dB")
PY
# Skipping in bricks: per macrocell of 8 x 8 of a brick's cells, as fine as the whole volume's,
# with its hidden neighbours inside the page texel. From 600 km under 0.5-0.8:0.3, 17 bricks of
# single cells: 85.75 samples per ray against the uncapped volume's 84.76 and 73.6 dB from its
# image (measured); with one occupancy per brick and layer, 105.63 and 66.6 dB.
mid=(--camera 110,10,600,20,45 --width 160 --height 90 --no-legend --terrain off --globe off --opacity 0.5-0.8:0.3)
ocast-render "$S" "${mid[@]}" --out mid_full.png --stats-json mid_full.json
ocast-render "$S" "${mid[@]}" --max-texture 64 --out mid_win.png --stats-json mid_win.json 2> /dev/null
ocast-compare mid_win.png mid_full.png --json-out mid_cmp.json > /dev/null
python3 - <<'PY'
import json
full, win, c = (json.load(open(f)) for f in ("mid_full.json", "mid_win.json", "mid_cmp.json"))
assert win["volume_texture"]["bricks"]["levels"][0]["block"] == 1, win["volume_texture"]
f, w = full["samples_per_ray"]["mean"], win["samples_per_ray"]["mean"]
assert w <= 1.03 * f and c["psnr"] >= 70, (w, f, c["psnr"])
print(f"skipping in bricks: {w:.2f} samples per ray against {f:.2f} uncapped, {c['psnr']:.1f} dB from its image")
PY
# Pre-integration: at sf 1 (few samples) segments coloured from the integral functions come
# closer to the reference than point samples, with the same samples per ray (measured: +1.90 dB;
# +0.96 before the step's water ended at the seabed's crossing; 0 dB would mean the table is not
# used, a wrong table loses). And where long steps meet the
# seabed (sf 0.5, looking down the slopes from 2,500 km), not much further from it than point
# samples (measured: -0.57 dB, 67.60 against 68.17, since the step's water ends at the seabed's
# crossing, which gained them 4.1 and 4.5 dB; -0.14 before it; -1.48 while a step that ended its
# water at a seabed was joined to the next sample's segment, which gave the front half its water).
# Both with the paper's layer step: with the root step (the default function's since 2026-12-25)
# pre-integration loses at sf 0.5 and 1 here (61.10 and 67.19 dB against 63.53 and 67.79) and
# wins from sf 2 (70.32 and 72.81 against 67.99 and 71.86 at sf 2 and 4).
for pre in off on; do
  ocast-render "$S" "${view[@]}" --terrain off --globe off --sf 1 --layer-step paper --preintegrate $pre --out pre_$pre.png --stats-json pre_$pre.json
  ocast-compare pre_$pre.png ref.png --json-out precmp_$pre.json > /dev/null
done
slope=(--camera 112,14,2500,0,45 --width 160 --height 90 --no-legend)
ocast-reference "$S" "${slope[@]}" --out slope_ref.png
for pre in off on; do
  ocast-render "$S" "${slope[@]}" --terrain off --globe off --sf 0.5 --layer-step paper --preintegrate $pre --out slope_$pre.png
  ocast-compare slope_$pre.png slope_ref.png --json-out slopecmp_$pre.json > /dev/null
done
ocast-test-validate pre_on.json
python3 - <<'PY'
import json
off, on, c_off, c_on = (json.load(open(f)) for f in ("pre_off.json", "pre_on.json", "precmp_off.json", "precmp_on.json"))
assert on["preintegrate"] is True and off["preintegrate"] is False
assert on["samples_per_ray"]["mean"] == off["samples_per_ray"]["mean"], (on["samples_per_ray"], off["samples_per_ray"])
assert c_on["psnr"] >= c_off["psnr"] + 0.5, (c_on["psnr"], c_off["psnr"])
print(f"sf 1: pre-integrated {c_on['psnr']:.2f} dB against point samples {c_off['psnr']:.2f} dB, {on['samples_per_ray']['mean']:.1f} samples per ray")
s_off, s_on = (json.load(open(f"slopecmp_{p}.json"))["psnr"] for p in ("off", "on"))
print(f"sf 0.5 down the slopes: pre-integrated {s_on:.2f} dB against point samples {s_off:.2f} dB")
assert s_on >= s_off - 1.0, (s_on, s_off)
PY
# GPU memory: the renderer counts every texture it holds; the level-of-detail render differs
# from the full one by the volume texture alone, and the total holds the 160 x 90 targets.
python3 - <<'PY'
import json
gpu, lod = (json.load(open(f)) for f in ("gpu.json", "lod.json"))
g, l = gpu["gpu_bytes"], lod["gpu_bytes"]
assert g["textures"] - gpu["volume_texture"]["bytes"] == l["textures"] - lod["volume_texture"]["bytes"], (g, l)
assert g["textures"] > gpu["volume_texture"]["bytes"] + 160 * 90 * (4 + 16 + 4 + 8 + 4 + 4), g
assert g["buffers"] > 160 * 90 * 4 and g["total"] == g["textures"] + g["buffers"], g
PY
# The step follows the transfer function: with the warm pool (an edge at V = 0.9) the
# macrocells whose values cross the edge take up to 4 times the samples, and the image comes
# closer to a reference converged for a step in opacity (256 sub-steps: at 64 the reference is
# itself 53.83 dB from it here); --tf-refine 1 is the step of the layers alone. On the ROMS
# scene's thin warm sheets at 160x90, measured 56.66 against 54.72 dB (43.62 against 42.27
# against 64 sub-steps on 2026-12-18, before the search for the function's edges; +3.46 dB for
# 7.4% more samples when this was written, a change not traced); a step factor that was not
# applied gives equal samples. And the edge itself is searched for, as a coast is
# (raycast.frag, edge_split with TFEDGE): a sample on the shown side of the edge stood for half a
# step whatever part of it was warm (--tf-refine 1 measured 43.17 dB without the search).
W="$OCAST_WORK/render_scenes/roms/scene.json"
ocast-reference "$W" --width 160 --height 90 --no-legend --opacity 0.9-1:1 --substeps 256 --out warm_ref.png
for f in 1 4; do
  ocast-render "$W" --width 160 --height 90 --no-legend --terrain off --globe off --opacity 0.9-1:1 --tf-refine $f \
    --out warm_$f.png --stats-json warm_$f.json
  ocast-compare warm_$f.png warm_ref.png --json-out warmcmp_$f.json > /dev/null
done
python3 - <<'PY'
import json
one, four, c1, c4 = (json.load(open(f)) for f in ("warm_1.json", "warm_4.json", "warmcmp_1.json", "warmcmp_4.json"))
assert one["tf_refine"] == 1 and four["tf_refine"] == 4, (one["tf_refine"], four["tf_refine"])
s1, s4 = one["samples_per_ray"]["mean"], four["samples_per_ray"]["mean"]
assert s1 * 1.02 < s4 < s1 * 4, (s1, s4)
assert c4["psnr"] >= c1["psnr"] + 0.5, (c4["psnr"], c1["psnr"])
assert c1["psnr"] >= 52, c1["psnr"]
print(f"warm pool: --tf-refine 4 {c4['psnr']:.2f} dB at {s4:.1f} samples per ray, 1: {c1['psnr']:.2f} dB at {s1:.1f}")
PY
# Early ray termination leaves less than the output can show: an opaque warm pool converges to the
# reference as the step shrinks (measured 69.77 dB at sf 4, 71.74 at sf 16; 67.0 and 71.7
# before the search for the transfer function's edge, 61.6 and 71.6 before the step's water
# ended at the seabed's crossing). Terminating at 0.995
# stopped each ray up to 1.3 levels short of what lay behind, and more samples overshot 0.995 less:
# 55.5 dB at sf 4, 53.4 at sf 16.
ocast-reference "$S" "${view[@]}" --opacity 0.9-1:1 --out pool_ref.png
compare_sfs pool pool_ref.png "4 16" "$S" "${view[@]}" --opacity 0.9-1:1
python3 - <<'PY'
import json
c4, c16 = (json.load(open(f"poolcmp_{sf}.json"))["psnr"] for sf in (4, 16))
assert c16 >= 64 and c16 > c4 + 1, (c4, c16)
print(f"opaque warm pool: {c4:.2f} dB at sf 4, {c16:.2f} dB at sf 16")
PY
# The last sample above the seabed weighs only the water down to it: on the ROMS scene's shallow
# shelf a full step counted rock as water and the image lay above the reference nearly everywhere
# (measured: default settings 47.9 dB before, 56.3 after; sf 20 57.7, 60.7). And the reference
# counts only the water part of the sub-step that crosses the seabed (measured 65.8 dB, 72.6 since the renderer's steps also end their water at the crossing; 56.3
# while the sub-step's midpoint decided it all).
ocast-reference "$W" --width 160 --height 90 --no-legend --out shelf_ref.png
ocast-render "$W" --width 160 --height 90 --no-legend --terrain off --globe off --out shelf.png
ocast-compare shelf.png shelf_ref.png --json-out shelfcmp.json > /dev/null
python3 - <<'PY'
import json
c = json.load(open("shelfcmp.json"))["psnr"]
assert c >= 60, c
print(f"shallow shelf, default settings: {c:.2f} dB")
PY
# A step that meets the seabed counts the water to where the ray crosses it (linear between the
# depths below the seabed at the step's two ends, as the reference's sub-steps do), not to the
# last sample's own seabed or halfway: on real data, Levitus with ETOPO5 in the deep North
# Atlantic (0-5000 m, 1-degree cells, the ridge and the shelves), the renderer comes closer to
# the reference (measured at 160x90: sf 4 62.55 dB, sf 1 51.89; 58.09 and 49.96 with the last
# sample's seabed; a search for the crossing along the ray gave 64.47 and 53.24, at four times
# the frame time on llvmpipe).
levitus_scene natl -80,0,0,60 5000
ocast-reference natl/scene.json --width 160 --height 90 --no-legend --out natl_ref.png
compare_sfs natl natl_ref.png "1 4" natl/scene.json --width 160 --height 90 --no-legend
python3 - <<'PY'
import json
c1, c4 = (json.load(open(f"natlcmp_{sf}.json"))["psnr"] for sf in (1, 4))
assert c4 >= 61 and c4 > c1 + 6, (c1, c4)
print(f"North Atlantic over the seabed: {c4:.2f} dB at sf 4, {c1:.2f} at sf 1")
PY
# The warm pool over the same real data: with the search for the transfer function's edge
# (above) measured 57.78 and 67.94 dB at sf 1 and 4 (44.13 and 56.51 without it, 56.58 and
# 67.94 with it between samples only, not before the rock and the exit), for 4.1% and 2.0% more
# samples; this reference at 64 sub-steps is 74.49 dB from one at 256.
ocast-reference natl/scene.json --width 160 --height 90 --no-legend --opacity 0.9-1:1 --substeps 64 --out natl_warm_ref.png
compare_sfs natl_warm natl_warm_ref.png "1 4" natl/scene.json --width 160 --height 90 --no-legend --opacity 0.9-1:1
python3 - <<'PY'
import json
c1, c4 = (json.load(open(f"natl_warmcmp_{sf}.json"))["psnr"] for sf in (1, 4))
assert c1 >= 53 and c4 >= 65, (c1, c4)
print(f"North Atlantic warm pool over the seabed: {c4:.2f} dB at sf 4, {c1:.2f} at sf 1")
PY
# Rays can come out of the rock into water in the step that would end them (under Cuba's coast,
# into deep cold water just before 80W): that step is halved towards the exit, as a gap's is
# (raycast.frag, exit_probe). Measured under 0-0.3:0.5 through the shell at sf 4 against 64
# sub-steps: 55.52 dB without, 60.92 with.
ocast-reference natl/scene.json --width 160 --height 90 --no-legend --opacity 0-0.3:0.5 --substeps 64 --out natl_cold_ref.png
compare_sfs natl_cold natl_cold_ref.png 4 natl/scene.json --width 160 --height 90 --no-legend --opacity 0-0.3:0.5 --proxy shell
python3 - <<'PY'
import json
c = json.load(open("natl_coldcmp_4.json"))["psnr"]
assert c >= 58.5, c
print(f"North Atlantic cold water out of the rock before the exit, sf 4: {c:.2f} dB")
PY
# An edge of the transfer function can also lie between the last sample in the water and the
# ray's exit or the rock: Levitus TEMP over the South Indian Ocean (20-120E, 60S-0, 0-5000 m,
# no DEM, the shell), the cold water shown (0-0.3:0.5), whose rays leave the region's walls or
# meet the last layer while it turns cold. The step that would end the ray is halved towards the
# exit, and the one into the rock back towards it, as at a gap (raycast.frag, exit_probe and
# edge_split with TFEDGE): measured at sf 1 52.86 dB, 38.58 without, for 0.2% more samples.
ocast-pack "$OCAST_LEVITUS" --var TEMP --region 20,-60,120,0 --depth-max 5000 --out sind.png 2>/dev/null
ocast-depthid "$OCAST_LEVITUS" --var TEMP --depth-max 5000 --out sind_depth.png 2>/dev/null
ocast-manifest sind.png.json sind_depth.png.json --out sind.json 2>/dev/null
ocast-reference sind.json --width 160 --height 90 --no-legend --opacity 0-0.3:0.5 --out sind_ref.png
compare_sfs sind sind_ref.png 1 sind.json --width 160 --height 90 --no-legend --opacity 0-0.3:0.5 --proxy shell
python3 - <<'PY'
import json
c = json.load(open("sindcmp_1.json"))["psnr"]
assert c >= 48, c
print(f"South Indian Ocean's cold water before the exit and the rock, sf 1: {c:.2f} dB")
PY
# Where the water ends at the last layer in the step that ends the ray, no sample follows in the
# rock for edge_split to search back from, so exit_probe halves that step too: the World Ocean
# Atlas subset's January over the Arabian Sea (45-80E, 5S-28N, 0-1000 m, no DEM, Natural Earth
# 110m) under 0-0.3:0.5, where rays turn cold in the last metres above the 1000 m layer.
# Measured at sf 4 through the minimal proxy against 64 sub-steps: 50.19 dB without, 56.80 with
# (against 256 sub-steps 50.39 and 58.45), for 1% more samples.
ATLAS=/usr/share/ferret-vis/data/ocean_atlas_subset.nc
NE110=/usr/local/share/oceancast/world-atlas/land-110m.json
[ -r "$NE110" ] || fail "missing $NE110 (tools/install-deps.sh installs world-atlas)"
ocast-pack "$ATLAS" --var TEMP --time 0 --region 45,-5,80,28 --depth-max 1000 --out arab.png 2>/dev/null
ocast-depthid "$ATLAS" --var TEMP --depth-max 1000 --out arab_depth.png 2>/dev/null
ocast-proxy --land "$NE110" --region 45,-5,80,28 --depth-max 1000 --pack arab.png.json --out arab.ply 2>/dev/null
ocast-manifest arab.png.json arab_depth.png.json arab.ply.json --out arab.json > /dev/null 2>&1
arab_view=(--width 320 --height 180 --no-legend --opacity 0-0.3:0.5)
ocast-reference arab.json "${arab_view[@]}" --substeps 64 --out arab_ref.png
compare_sfs arab arab_ref.png 4 arab.json "${arab_view[@]}" --proxy minimal
python3 - <<'PY'
import json
c = json.load(open("arabcmp_4.json"))["psnr"]
assert c >= 55, c
print(f"Arabian Sea's cold water in the last step before the last layer, sf 4: {c:.2f} dB")
PY
# A ray that comes out from under land into the sea (through the coast-clipped proxy's walls,
# where ETOPO5 has land inside Natural Earth's coast) counts the water from where the ground,
# linear between its two samples, meets the ray, as it does out of the rock: measured at
# 640x360, sf 1, 52.26 dB (sf 0.5 48.29, sf 2 57.02), and 52.05 (48.24, 57.00) while a sample
# under land passed the trapezoid's half step on to the water after it, wherever the coast lay.
ocast-reference natl/scene.json --width 640 --height 360 --no-legend --out natl_ref640.png
compare_sfs natl640 natl_ref640.png 1 natl/scene.json --width 640 --height 360 --no-legend
python3 - <<'PY'
import json
c = json.load(open("natl640cmp_1.json"))["psnr"]
assert c >= 52.15, c
print(f"North Atlantic out from under land, 640x360 sf 1: {c:.2f} dB")
PY
# A sample is in the water where the valid corners' weight exceeds 1e-7 (volume.glsl's
# step_value; the reference's threshold is 1e-9): Levitus TEMP over the Arctic (60-90N, 0-1000 m,
# Natural Earth 110m, from over the pole) under 0-0.3:0.5, where a ray runs along a cell's reach
# within 1e-4 cells of its edge. At the shader's old 1e-6 one pixel drew the background where the
# reference has water, 115 levels off (57.21 dB); measured then 65.52 dB, at most 2 levels off,
# and with the gap's step below 65.50 and 3.
ocast-pack "$OCAST_LEVITUS" --var TEMP --region -180,60,180,90 --depth-max 1000 --out arc.png 2>/dev/null
ocast-depthid "$OCAST_LEVITUS" --var TEMP --depth-max 1000 --out arc_depth.png 2>/dev/null
ocast-proxy --land "$NE110" --region -180,60,180,90 --depth-max 1000 --pack arc.png.json --out arc.ply 2>/dev/null
ocast-manifest arc.png.json arc_depth.png.json arc.ply.json --out arc.json > /dev/null 2>&1
# The same view under a band (0.5-0.8:0.3): the corner pixel's ray clips the corner of a cell's
# reach between two gaps a step apart, and drew the background, 89 levels off (59.16 dB). A
# gap's step now ends just past the box of cells it read (raycast.frag, box_step); measured:
# 75.79 dB, at most 6 levels off.
for tf in cold,0-0.3:0.5 band,0.5-0.8:0.3; do
  IFS=, read -r name op <<< "$tf"
  arc_view=(--camera 0,90,3000,0,0 --width 320 --height 180 --no-legend --opacity "$op")
  ocast-reference arc.json "${arc_view[@]}" --substeps 64 --out "arc_${name}_ref.png"
  compare_sfs "arc_$name" "arc_${name}_ref.png" 4 arc.json "${arc_view[@]}"
done
python3 - <<'PY'
import json
for name, what, psnr, levels in (("cold", "cold water along a reach's edge", 62, 4), ("band", "band across a reach's corner", 70, 12)):
    c = json.load(open(f"arc_{name}cmp_4.json"))
    assert c["psnr"] >= psnr and c["max_error"] <= levels / 255, (name, c)
    print(f"Arctic {what}: {c['psnr']:.2f} dB, max {255 * c['max_error']:.1f} levels")
PY
# Water the transfer function shows can also lie between the last sample in the water and the
# first one past the data's edge: Levitus SALT round Antarctica (50-90S, 0-2000 m, no land
# polygons, the shell, whose wall along 50S stands a little north of the data so as to cut none
# of it) under the warm pool, from 1500 km over 65S 60E at pitch 45, where rays leave through
# the data's north edge as the water turns warm. Such a sample searches back as rock does
# (raycast.frag, edge_split): measured at sf 4 44.38 dB against the reference at 64 sub-steps,
# 42.07 without, where three pixels were 218 levels off; the minimal proxy, whose wall is the
# data's edge and ends the ray there, found them before. In the same view a ray nearly along a
# hidden macrocell's side meets warm water beyond it 20 m of depth above the last layer's
# bound: the step just past the side stops halfway to the bound (box_step), where the
# thousandth of a cell past it carried it past the bound and two pixels drew the background
# (measured: 44.38 dB before, 48.34 since).
ocast-pack "$OCAST_LEVITUS" --var SALT --region -180,-90,180,-50 --depth-max 2000 --out ant.png 2>/dev/null
ocast-depthid "$OCAST_LEVITUS" --var SALT --depth-max 2000 --out ant_depth.png 2>/dev/null
ocast-manifest ant.png.json ant_depth.png.json --out ant.json > /dev/null 2>&1
ant_view=(--camera 60,-65,1500,0,45 --width 320 --height 180 --no-legend --opacity 0.9-1:1)
ocast-reference ant.json "${ant_view[@]}" --substeps 64 --out ant_warm_ref.png
compare_sfs ant_warm ant_warm_ref.png 4 ant.json "${ant_view[@]}" --proxy shell
python3 - <<'PY'
import json
c = json.load(open("ant_warmcmp_4.json"))["psnr"]
assert c >= 47, c
print(f"Antarctic warm pool leaving the data's north edge and along a hidden side, sf 4: {c:.2f} dB")
PY
# The same view through the minimal proxy (Natural Earth 110m land; the reference draws no proxy),
# whose wall along 50S is the data's edge: rays whose last step, already shorter than an eighth
# of ds, held the warm water in its last 0.9 km drew the background until the exit's probe halved
# from that step rather than from ds (raycast.frag, exit_probe; measured 44.32 dB before, 46.88
# since).
ocast-proxy --land "$NE110" --region -180,-90,180,-50 --depth-max 2000 --pack ant.png.json --out ant_proxy.ply 2>/dev/null
ocast-manifest ant.png.json ant_depth.png.json ant_proxy.ply.json --out ant_minimal.json > /dev/null 2>&1
compare_sfs ant_minimal ant_warm_ref.png 4 ant_minimal.json "${ant_view[@]}" --proxy minimal
python3 - <<'PY'
import json
c = json.load(open("ant_minimalcmp_4.json"))["psnr"]
assert c >= 46, c
print(f"Antarctic warm pool through the minimal proxy, the last step probed, sf 4: {c:.2f} dB")
PY
