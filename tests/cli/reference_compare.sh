# SPDX-License-Identifier: MIT
# ocast-reference and ocast-compare as programs: the reference image of the HYCOM scene and the
# renderer's volume-only image of the same view agree (default settings >= 40 dB, as the
# benchmark measures), an image compared with itself is identical, and every JSON document the
# three programs write validates against its schema.
source "$(dirname "$0")/lib.sh"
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
ocast-render "$S" "${view[@]}" --terrain off --globe off --max-texture 64 --out lod.png --stats-json lod.json 2> lod.err
grep -q "drawn as 51 x 50 blocks of 3 x 3" lod.err || fail "no level-of-detail message: $(cat lod.err)"
ocast-compare lod.png ref.png --json-out lodcmp.json > /dev/null
ocast-test-validate lod.json
python3 - <<'PY'
import json
gpu, lod, cmp, full = (json.load(open(f)) for f in ("gpu.json", "lod.json", "lodcmp.json", "cmp.json"))
nz = gpu["volume_texture"]["size"][2]
assert gpu["volume_texture"] == {"size": [151, 150, nz], "lod": 1, "bytes": 151 * 150 * nz * 4}, gpu["volume_texture"]
assert lod["volume_texture"] == {"size": [51, 50, nz], "lod": 3, "bytes": 51 * 50 * nz * 4}, lod["volume_texture"]
# Block averages prefilter what a pixel covers: no worse than every cell by more than 0.5 dB
# (blocks misplaced by one cell lose 1.1 dB here).
assert cmp["psnr"] >= full["psnr"] - 0.5, (cmp["psnr"], full["psnr"])
print(f"level of detail 3: PSNR {cmp['psnr']:.2f} dB against the reference (every cell: {full['psnr']:.2f})")
PY
# Pre-integration: at sf 1 (few samples) segments coloured from the integral functions come
# closer to the reference than point samples, with the same samples per ray (measured: +2.4 dB;
# 0 dB would mean the table is not used, a wrong table loses).
for pre in off on; do
  ocast-render "$S" "${view[@]}" --terrain off --globe off --sf 1 --preintegrate $pre --out pre_$pre.png --stats-json pre_$pre.json
  ocast-compare pre_$pre.png ref.png --json-out precmp_$pre.json > /dev/null
done
ocast-test-validate pre_on.json
python3 - <<'PY'
import json
off, on, c_off, c_on = (json.load(open(f)) for f in ("pre_off.json", "pre_on.json", "precmp_off.json", "precmp_on.json"))
assert on["preintegrate"] is True and off["preintegrate"] is False
assert on["samples_per_ray"]["mean"] == off["samples_per_ray"]["mean"], (on["samples_per_ray"], off["samples_per_ray"])
assert c_on["psnr"] >= c_off["psnr"] + 1.5, (c_on["psnr"], c_off["psnr"])
print(f"sf 1: pre-integrated {c_on['psnr']:.2f} dB against point samples {c_off['psnr']:.2f} dB, {on['samples_per_ray']['mean']:.1f} samples per ray")
PY
