# SPDX-License-Identifier: MIT
# Every program answers --help with its usage and --version with "PROGRAM VERSION".
source "$(dirname "$0")/lib.sh"
version=$(grep -m1 -oP 'project\(OceanCast VERSION \K[0-9.]+' "$OCAST_TESTS/../CMakeLists.txt")
for t in pack depthid dem stats manifest synth proxy compare render reference tiles bench shader-source; do
  # Captured first: grep -q would close the pipe at its match, and a long help text then dies of
  # SIGPIPE (exit 141 under pipefail).
  help=$(ocast-$t --help) || fail "ocast-$t --help exited $?"
  grep -q "Usage: ocast-$t" <<<"$help" || fail "ocast-$t --help: no usage line"
  [ "$(ocast-$t --version)" = "ocast-$t $version" ] || fail "ocast-$t --version: $(ocast-$t --version)"
done
echo "help and version ok for 13 programs (version $version)"
