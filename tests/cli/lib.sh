# SPDX-License-Identifier: MIT
# Shared helpers for the integration tests; sourced by tests/cli/*.sh.
set -euo pipefail
: "${OCAST_BIN:?}" "${OCAST_WORK:?}"
export PATH="$OCAST_BIN:${OCAST_RENDER_BIN:-$OCAST_BIN}:$OCAST_TEST_BIN:$PATH"
SYNTH="$OCAST_WORK/synth"
T="$OCAST_WORK/$(basename "$0" .sh)"
rm -rf "$T"
mkdir -p "$T"
cd "$T"

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_fail CODE FRAGMENT OUTPUT -- COMMAND...: the command exits CODE, prints exactly one
# line on stderr containing FRAGMENT, and leaves neither OUTPUT, OUTPUT.json nor a temporary file.
expect_fail() {
  local code=$1 fragment=$2 out=$3
  shift 4
  local rc=0
  "$@" 2>"$T/stderr" >/dev/null || rc=$?
  [ "$rc" -eq "$code" ] || fail "$* exited $rc, expected $code; stderr: $(cat "$T/stderr")"
  grep -qF -- "$fragment" "$T/stderr" || fail "$*: stderr lacks '$fragment': $(cat "$T/stderr")"
  [ "$(wc -l <"$T/stderr")" -eq 1 ] || fail "$*: expected one line on stderr, got: $(cat "$T/stderr")"
  [ ! -e "$out" ] || fail "$*: left $out behind"
  [ ! -e "$out.json" ] || fail "$*: left $out.json behind"
  if ls -a "$(dirname "$out")" | grep -q '\.tmp[0-9]'; then fail "$*: left a temporary file"; fi
  echo "ok: exit $code, '$(cat "$T/stderr")'"
}

# json_get FILE EXPR: evaluates a Python expression over the parsed document d.
json_get() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(($2))" "$1"; }

# levitus_scene OUT REGION DEPTH: a scene of any region through the Levitus examples' rules
# (examples/levitus.mk: Levitus, ETOPO5, Natural Earth 10m), written to OUT/scene.json.
levitus_scene() {
  local ex
  ex="$(cd "$OCAST_TESTS/../examples" && pwd)"
  printf 'HERE := %s\nREGION := %s\nDEPTH := %s\ninclude %s\n' "$ex/south-china-sea" "$2" "$3" "$ex/levitus.mk" > "$1.mk"
  make -s -f "$1.mk" OUT="$1" BIN="$OCAST_BIN" RBIN="$OCAST_RENDER_BIN" "$1/scene.json" > "$1.log" 2>&1 || fail "make $1: $(tail -3 "$1.log")"
}

# equator_path FILE T,LON,RANGE_KM...: a camera path over the equator, looking straight down.
equator_path() {
  local out=$1 sep="" t lon km
  shift
  {
    printf '{"kind": "ocast-camera-path", "format_version": "1.0.0", "keyframes": ['
    for key in "$@"; do
      IFS=, read -r t lon km <<< "$key"
      printf '%s\n  {"t": %s, "camera": {"lon": %s, "lat": 0, "range_km": %s, "heading": 0, "pitch": 0}}' "$sep" "$t" "$lon" "$km"
      sep=,
    done
    printf ']}\n'
  } > "$out"
}
