# SPDX-License-Identifier: MIT
# The GPU benchmark (tests/bench/gpu.sh, issue 15's item 7) runs only where a GPU is lent, so
# this checks the script itself on llvmpipe, at 160x90 and one frame a row, from the bundle that
# carries it to a machine without the preprocessing libraries (tests/bench/gpu-bundle.sh,
# without its GL packages: no network here). It refuses a software renderer unless asked; from
# the bundle it writes every row, and its stripped ocast-render draws the bundle's scene with the
# same samples per ray as the build's.
source "$(dirname "$0")/lib.sh"
root="$OCAST_TESTS/.."
build=$(cd "$OCAST_BIN/.." && pwd)
OCAST_GPU_GL=0 bash "$root/tests/bench/gpu-bundle.sh" "$build" "$T/bundle" > bundle.txt
grep -q "gpu-bundle.sh: $T/bundle" bundle.txt || fail "no bundle: $(cat bundle.txt)"
[ -x bundle/bin/ocast-render ] && [ -r bundle/scenes/hycom/scene.json ] && [ -r bundle/scenes/big/scene.json ] || fail "the bundle lacks its binary or a scene"
rc=0
OCAST_GPU_BUNDLE="$T/bundle" OCAST_GPU_SIZE=160x90 bash "$root/tests/bench/gpu.sh" - refused 1 > /dev/null 2> refused.err || rc=$?
[ "$rc" -eq 2 ] && grep -q "the GL renderer is software" refused.err || fail "gpu.sh timed llvmpipe without OCAST_GPU_ALLOW_SOFTWARE (exit $rc): $(cat refused.err)"
OCAST_GPU_ALLOW_SOFTWARE=1 OCAST_GPU_BUNDLE="$T/bundle" OCAST_GPU_SIZE=160x90 bash "$root/tests/bench/gpu.sh" - result 1 > /dev/null 2> result.err \
  || fail "gpu.sh from the bundle failed: $(cat result.err)"
ocast-render bundle/scenes/hycom/scene.json --width 160 --height 90 --sf 4 --stats-json sf4.json --out sf4.png 2> /dev/null
python3 - result/gpu.md sf4.json <<'PY' || fail "gpu.md: $(cat result/gpu.md)"
import json, re, sys
md = open(sys.argv[1]).read()
rows = {m[0]: (float(m[1]), float(m[2]), float(m[3])) for m in re.findall(r"^\| ([^|]+?) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \|$", md, re.M)}
sfs = [1, 2, 4, 8, 10, 16, 20]
assert len(rows) == 9 and all(f"adaptive sf {sf}" in rows for sf in sfs), rows
samples = [rows[f"adaptive sf {sf}"][2] for sf in sfs]
assert samples == sorted(samples) and samples[0] > 0, samples  # more samples per ray as sf grows
own = round(json.load(open(sys.argv[2]))["samples_per_ray"]["mean"], 1)
assert rows["adaptive sf 4"][2] == own, (rows["adaptive sf 4"], own)
assert "at 160x90" in md and "2400 x 2400 x 20 volume: level of detail" in md, md
print("gpu.sh from the bundle: samples per ray", samples, "; the build's ocast-render at sf 4:", own)
PY
