# SPDX-License-Identifier: MIT
# Golden images: each entry of tests/golden/tolerances.json rendered at 480x270 and compared
# with its reference PNG. OCAST_UPDATE_GOLDEN=1 rewrites the references instead.
source "$(dirname "$0")/lib.sh"
S="$OCAST_WORK/render_scenes"
G="$OCAST_TESTS/golden"
n=$(json_get "$G/tolerances.json" 'len(d["images"])')
for i in $(seq 0 $((n - 1))); do
  name=$(json_get "$G/tolerances.json" "d['images'][$i]['name']")
  scene=$(json_get "$G/tolerances.json" "d['images'][$i]['scene']")
  mapfile -t args < <(json_get "$G/tolerances.json" "'\n'.join(d['images'][$i]['args'])" | sed '/^$/d')
  ocast-render "$S/$scene/scene.json" --width 480 --height 270 "${args[@]}" --out "$name.png"
  if [ "${OCAST_UPDATE_GOLDEN:-0}" = 1 ]; then
    cp "$name.png" "$G/$name.png"
    echo "updated $G/$name.png"
    continue
  fi
  [ -f "$G/$name.png" ] || fail "no reference $G/$name.png (run with OCAST_UPDATE_GOLDEN=1)"
  threshold=$(json_get "$G/tolerances.json" "d['images'][$i]['threshold']")
  ocast-test-imgdiff "$name.png" "$G/$name.png" "$threshold" > "$name.diff.json"
  python3 - "$name.diff.json" "$G/tolerances.json" "$i" "$name" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
t = json.load(open(sys.argv[2]))["images"][int(sys.argv[3])]
share = d["pixels_over"] / d["pixels"]
print(f"{sys.argv[4]}: rmse {d['rmse']:.3f} (max {t['max_rmse']}), share over {t['threshold']}: {share:.5f} (max {t['max_share_over']}), largest difference {d['max']}")
if d["rmse"] > t["max_rmse"] or share > t["max_share_over"]:
    sys.exit(f"FAIL: {sys.argv[4]} differs from its golden image")
PY
done
