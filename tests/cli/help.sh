# SPDX-License-Identifier: MIT
source "$(dirname "$0")/lib.sh"
for t in pack depthid dem stats manifest synth proxy; do
  ocast-$t --help | grep -q "Usage: ocast-$t" || fail "ocast-$t --help"
  [ "$(ocast-$t --version)" = "ocast-$t 0.1.0" ] || fail "ocast-$t --version: $(ocast-$t --version)"
done
echo "help and version ok"
