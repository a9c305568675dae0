# SPDX-License-Identifier: MIT
# No function in the sources, tests or shaders is longer than 120 lines (universal-ctags finds
# each function's first and last line). Prints the five longest.
source "$(dirname "$0")/lib.sh"
command -v ctags >/dev/null || fail "ctags not found (tools/install-deps.sh installs universal-ctags)"
root="$OCAST_TESTS/.."
( cd "$root" && find tools renderer tests shaders -name '*.cpp' -o -name '*.hpp' -o -name '*.frag' -o -name '*.vert' -o -name '*.glsl' ) |
  sort > files.txt
[ "$(wc -l < files.txt)" -gt 50 ] || fail "found only $(wc -l < files.txt) source files under $root"
( cd "$root" && ctags -L - -x --map-C++=+.frag --map-C++=+.vert --map-C++=+.glsl --kinds-C++=f --fields=+ne \
    --_xformat='%{end} %n %N %F' ) < files.txt | awk '$1 != "" {print $1 - $2 + 1, $3, $4 ":" $2}' | sort -rn > lengths.txt
[ "$(wc -l < lengths.txt)" -gt 300 ] || fail "ctags found only $(wc -l < lengths.txt) functions"
head -5 lengths.txt
awk '$1 > 120 {print; bad = 1} END {exit bad}' lengths.txt || fail "functions over 120 lines (above)"
