# SPDX-License-Identifier: MIT
# Shared by the benchmark scripts, sourced as `source "$(dirname "$0")/lib.sh" "$@"`: the source
# folder (here), the build folder (build, the first argument), the second argument (docs), a work
# folder removed at exit, a JSON field reader and the docs page writer.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
docs=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
T=$build/tools R=$build/renderer

# stat FILE EXPR: EXPR of the JSON document d in FILE, printed by Python.
stat() { python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print($2)" "$1"; }

# write_doc NAME TITLE GL ABOUT TABLE: docs/bench/NAME.md (with --docs only): the title, which
# script wrote it when, at which commit, on which GL, what the table holds, and the table.
write_doc() {
  [ "$docs" = --docs ] || return 0
  {
    echo "# $2: last results"
    echo
    echo "Written by \`tests/bench/$1.sh --docs\` on $(date -u +%Y-%m-%d) at commit $(git -C "$here" rev-parse --short HEAD), $3."
    echo "$4"
    echo
    echo "$5"
  } > "$here/docs/bench/$1.md"
}
