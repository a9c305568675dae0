#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# run_case.sh NAME: runs one line of cases.txt and checks exit code, message and outputs.
set -euo pipefail
name=$1
line=$(grep -E "^$name +\|" "$OCAST_TESTS/corpus/cases.txt") || { echo "no case $name"; exit 1; }
IFS='|' read -r _ code fragment output command <<<"$line"
trim() { sed -e 's/^ *//' -e 's/ *$//' <<<"$1"; }
code=$(trim "$code"); fragment=$(trim "$fragment"); output=$(trim "$output"); command=$(trim "$command")
export C="$OCAST_WORK/corpus" S="$OCAST_WORK/synth" O="$OCAST_WORK/corpus-out/$name"
export PATH="$OCAST_BIN:$PATH"
rm -rf "$O" && mkdir -p "$O"
output=$(eval echo "$output")
rc=0
eval "$command" 2>"$O.stderr" >/dev/null || rc=$?
echo "$name: exit $rc: $(cat "$O.stderr")"
[ "$rc" -eq "$code" ] || { echo "FAIL: expected exit $code"; exit 1; }
grep -qF -- "$fragment" "$O.stderr" || { echo "FAIL: message lacks '$fragment'"; exit 1; }
if [ "$code" -eq 0 ]; then
  [ -s "$output" ] && [ -s "$output.json" ] || { echo "FAIL: $output not written"; exit 1; }
else
  [ "$(grep -vc '^Warning' "$O.stderr")" -eq 1 ] || { echo "FAIL: expected one error line"; exit 1; }
  [ ! -e "$output" ] && [ ! -e "$output.json" ] || { echo "FAIL: left $output behind"; exit 1; }
  if ls -a "$(dirname "$output")" 2>/dev/null | grep -q '\.tmp[0-9]'; then echo "FAIL: left a temporary file"; exit 1; fi
fi
echo "ok"
