#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs libFuzzer targets for SECONDS each (default 300) from the saved corpus, new inputs going
# to a scratch folder, and writes each run's log to tests/fuzz/logs/TARGET.log (committed: the
# last long runs). Exit 1 when a target reports a finding (its crash file is named in the log).
#   tests/fuzz/run-long.sh [SECONDS] [TARGET...]     (build first: tools/test.sh --fuzz builds build-fuzz)
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
SECONDS_EACH=${1:-300}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(netcdf proxy scene document rgb24 unpack)
mkdir -p "$ROOT/tests/fuzz/logs"
status=0
for t in "${TARGETS[@]}"; do
  bin=$ROOT/build-fuzz/tests/fuzz/fuzz_$t
  [ -x "$bin" ] || { echo "run-long: $bin not built (tools/test.sh --fuzz)" >&2; exit 2; }
  scratch=$(mktemp -d)
  log=$ROOT/tests/fuzz/logs/$t.log
  {
    echo "# fuzz_$t, $SECONDS_EACH s, $(date -u +%Y-%m-%dT%H:%MZ), commit $(git -C "$ROOT" rev-parse --short HEAD)"
    echo "# $(clang++-14 --version | head -1)"
  } > "$log"
  mkdir "$scratch/new"
  extra=()
  # Polygons need many vertices to be interesting: no slow growth of the input length.
  [ "$t" = proxy ] && extra=(-max_len=1024 -len_control=0)
  (cd "$scratch" && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$ROOT/tests/fuzz/lsan.supp "$bin" -max_total_time="$SECONDS_EACH" -timeout=30 -rss_limit_mb=3072 \
      -print_final_stats=1 "${extra[@]}" "$scratch/new" "$ROOT/tests/fuzz/corpus/$t") > "$scratch/out.txt" 2>&1
  rc=$?
  # The log keeps the progress lines, the findings and the final stats (-a: a library may print
  # bytes of the input, and grep would then stop at "binary file matches").
  grep -aE '^#[0-9]+\s+(INITED|DONE|pulse)|ERROR|SUMMARY|escaped|crash-|timeout-|oom-|leak-|^stat::|Done [0-9]+ runs' "$scratch/out.txt" >> "$log"
  echo "# exit $rc" >> "$log"
  [ "$rc" -eq 0 ] || { status=1; cp "$scratch"/crash-* "$scratch"/timeout-* "$scratch"/oom-* "$scratch"/leak-* "$ROOT/tests/fuzz/logs/" 2>/dev/null; }
  echo "run-long: fuzz_$t: exit $rc; $(grep -m1 '^stat::number_of_executed_runs' "$log")"
  rm -rf "$scratch"
done
exit $status
