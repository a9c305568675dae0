# SPDX-License-Identifier: MIT
# Precision at Earth scale: at exaggeration 1, the depth the shader computes for each ray's last
# contributing sample matches the depth recomputed in long double on the host from the same ray
# within 1% of the smallest layer interval (2 m here); a float32 position at Earth scale does not.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes"
for run in "hycom 110,10,1900,0,0" "hycom 107,9,400,60,70" "hycom 112,12,150,250,85" "roms 122.35,36.45,1300,0,0"; do
  set -- $run
  ocast-render "$S/$1/scene.json" --exaggeration 1 --camera $2 --width 320 --height 180 --out p.png --stats-json p.json
  ocast-test-validate p.json
  json_get p.json 'd["depth_check"]'
  python3 - p.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["depth_check"]
limit = 0.01 * c["min_layer_interval_m"]
assert c["samples"] > 5000, "too few rays checked"
assert c["max_abs_error_m"] <= limit, f"shader depth off by {c['max_abs_error_m']} m > {limit} m"
assert c["naive_float32_max_abs_error_m"] > limit, "float32 positions should fail this check"
PY
done
