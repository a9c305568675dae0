# SPDX-License-Identifier: MIT
# Every program answers --help with its usage and --version with "PROGRAM VERSION".
source "$(dirname "$0")/lib.sh"
version=$(grep -m1 -oP 'project\(OceanCast VERSION \K[0-9.]+' "$OCAST_TESTS/../CMakeLists.txt")
for t in pack depthid dem stats manifest synth proxy compare render reference bench shader-source; do
  ocast-$t --help | grep -q "Usage: ocast-$t" || fail "ocast-$t --help"
  [ "$(ocast-$t --version)" = "ocast-$t $version" ] || fail "ocast-$t --version: $(ocast-$t --version)"
done
echo "help and version ok for 12 programs (version $version)"
