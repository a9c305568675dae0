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
