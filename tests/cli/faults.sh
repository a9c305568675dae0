# SPDX-License-Identifier: MIT
# Faults and concurrency: SIGKILL mid-write never leaves a partial file under the final name;
# two concurrent `make -j2` runs of the example pipeline into one folder leave valid outputs;
# two clean runs of the pipeline give byte-identical files.
source "$(dirname "$0")/lib.sh"
EX="$OCAST_TESTS/../examples/synthetic-hycom"
H="$SYNTH/hycom.nc"

# --- SIGKILL at many moments of ocast-pack (about 1 s of work, the PNG written at the end) ---
ocast-pack "$H" --var water_temp --out ref.png 2>/dev/null
killed_mid_write=0
kill_and_check() {  # kill_and_check LABEL: SIGKILL the running ocast-pack, then check the folder
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  if ls -a | grep -q '^\.k\.png.*\.tmp'; then killed_mid_write=$((killed_mid_write + 1)); fi
  # Whatever exists under a final name is complete: identical to an uninterrupted run.
  if [ -e k.png ]; then cmp -s k.png ref.png || fail "partial k.png after SIGKILL $1"; fi
  if [ -e k.png.json ]; then cmp -s k.png.json <(sed 's/ref\.png/k.png/' ref.png.json) || fail "partial k.png.json after SIGKILL $1"; fi
  echo "SIGKILL $1: final files: $(ls k.png k.png.json 2>/dev/null | tr '\n' ' ')temporary: $(ls -a | grep -c '^\.k\.png.*\.tmp')"
}
start() { rm -f k.png k.png.json .k.png*.tmp*; ocast-pack "$H" --var water_temp --out k.png 2>/dev/null & pid=$!; }
for delay in 0.05 0.3 0.6 1.0; do  # at fixed moments (reading, encoding, writing, done)
  start; sleep "$delay"; kill_and_check "at ${delay}s"
done
for extra in 0 0.02 0.05 0.1 0.2; do  # while the PNG is being written: as soon as its temporary file appears
  start
  for _ in $(seq 3000); do ls -a | grep -q '^\.k\.png.*\.tmp' && break; sleep 0.01; done
  sleep "$extra"; kill_and_check "${extra}s into the write"
done
[ "$killed_mid_write" -ge 1 ] || fail "no kill landed while a temporary file was being written"
echo "killed mid-write $killed_mid_write times; never a partial file under a final name"

# --- Two concurrent make -j2 runs into one folder, then a check of everything they left ---
run_make() { make -s -C "$EX" -j2 OUT="$1" BIN="$OCAST_BIN" RBIN="$OCAST_RENDER_BIN" >"$2" 2>&1; }
run_make "$T/ref" ref.log
run_make "$T/shared" a.log & a=$!
run_make "$T/shared" b.log & b=$!
wait $a || echo "first concurrent make failed (allowed: the other may have won a race): $(tail -1 a.log)"
wait $b || echo "second concurrent make failed: $(tail -1 b.log)"
run_make "$T/shared" c.log  # a third, sequential run completes whatever a race left
ocast-manifest "$T"/shared/{temp,salt,depth,dem}.png.json "$T"/shared/{temp,salt}.stats.json "$T/shared/proxy.ply.json" --out "$T/check.json" 2>/dev/null \
  || fail "outputs of the concurrent runs do not pass the manifest's checks"
for f in temp.png salt.png depth.png dem.png proxy.ply scene.json temp.png.json proxy.ply.json temp.stats.json temperature.png salinity.png; do
  cmp -s "$T/ref/$f" "$T/shared/$f" || fail "$f differs after concurrent runs"
done
if ls -a "$T/shared" | grep -q '\.tmp[0-9]'; then fail "temporary files left by the concurrent runs"; fi
echo "concurrent make -j2 runs: outputs valid and identical to a single run"

# --- Determinism of the whole pipeline ---
run_make "$T/again" again.log
n=0
for f in "$T"/ref/*; do
  b=$(basename "$f")
  [ "$b" = .dir ] && continue
  case "$b" in
    *.render.json)  # render statistics: equal but for the measured frame times
      python3 - "$f" "$T/again/$b" <<'PY' || fail "$b differs between two clean runs (beyond frame times)"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for d in (a, b):
    d.pop("frame_ms"); d.pop("frame_ms_all")
sys.exit(a != b)
PY
      ;;
    *) cmp -s "$f" "$T/again/$b" || fail "$b differs between two clean runs" ;;
  esac
  n=$((n + 1))
done
echo "two clean pipeline runs: $n files byte-identical"
