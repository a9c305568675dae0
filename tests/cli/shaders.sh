# SPDX-License-Identifier: MIT
# Every shader stage, in every define combination the renderer can ask for (GLOBE 0 in fewer:
# see below), compiles with glslangValidator (Debian's glslang-tools), expanded exactly as the
# renderer expands it; every vertex/fragment pair the renderer links (ocast-shader-source
# --programs) links, which compiles both stages again (raycast.frag's 510 combinations are
# compiled that way only); a stage without its required defines fails with its #error.
source "$(dirname "$0")/lib.sh"
command -v glslangValidator >/dev/null || fail "glslangValidator not found (tools/install-deps.sh installs glslang-tools)"
n=0
links=0
check() {  # check STAGE DEFINES...: the stage as the renderer expands it compiles
  local out="$n.${1##*.}"
  n=$((n + 1))
  ocast-shader-source "$@" > "$out"
  glslangValidator "$out" > log.txt 2>&1 || fail "$* does not compile: $(cat log.txt)"
}
link() {  # link VERTEX FRAGMENT DEFINES...: the two stages link into one program
  local v=$1 f=$2; shift 2
  local vf="p$links.${v##*.}" ff="p$links.${f##*.}"
  links=$((links + 1))
  ocast-shader-source "$v" "$@" > "$vf"
  ocast-shader-source "$f" "$@" > "$ff"
  glslangValidator -l "$vf" "$ff" > log.txt 2>&1 || fail "$v + $f with [$*] does not link: $(cat log.txt)"
}
listed=$(ocast-shader-source --list | tr '\n' ' ')
for f in background.frag defines.glsl fullscreen.vert geo.glsl mesh.vert pixel.glsl proxy.frag raycast.frag surface.frag transfer.glsl view.glsl volume.glsl; do
  case " $listed " in *" $f "*) ;; *) fail "$f is not compiled into the renderer";; esac
done
check mesh.vert
check fullscreen.vert
check proxy.frag
check surface.frag
check background.frag "GLOBE 0"
check background.frag "GLOBE 1"
raycast_combos=()
# SKIP (transfer-function skipping) is never asked for with TWEEN, PREINT (pre-integration) only
# with OPACITY_CORRECTION 0, TFEDGE (the transfer function's edges searched) only with adaptive
# sampling and the seabed rule (SAMPLING 2, INTERP 0), where it is 0 or 1: 3 x 2^3 x 3 x 6
# combinations (TWEEN, SKIP, BRICKS: 000, 001, 010, 011, 100, 101), and those 72 again with
# TFEDGE 1, each with GLOBE 1. GLOBE's code (globe_hit, and the
# surface it stands in for at the start of main) reads no other define but INTERP's clip after
# it, so GLOBE 0 is linked with each SAMPLING and INTERP (6 more; all 720 took 200 s, not 84).
for s in 0 1 2; do for i in 0 1; do for oc in 0 1; do for r in 0 1; do for dem in 0 1; do for tw in 0 1; do for sk in 0 1; do for pre in 0 1; do for win in 0 1; do for te in 0 1; do
  [ "$tw$sk" = 11 ] || [ "$oc$pre" = 11 ] || { [ "$te" = 1 ] && [ "$s$i" != 20 ]; } ||
    raycast_combos+=("SAMPLING $s|INTERP $i|OPACITY_CORRECTION $oc|REFINE $r|HAS_DEM $dem|TWEEN $tw|SKIP $sk|PREINT $pre|TFEDGE $te|BRICKS $win|GLOBE 1")
done; done; done; done; done; done; done; done; done; done
for s in 0 1 2; do for i in 0 1; do
  raycast_combos+=("SAMPLING $s|INTERP $i|OPACITY_CORRECTION 1|REFINE 1|HAS_DEM 1|TWEEN 0|SKIP 0|PREINT 0|TFEDGE 0|BRICKS 0|GLOBE 0")
done; done
[ "$n" -eq 6 ] || fail "compiled $n stage/define combinations, expected 6"
echo "compiled $n stage/define combinations"

# Link every program the renderer builds, in every define combination it can ask for.
programs=$(ocast-shader-source --programs)
[ "$(echo "$programs" | wc -l)" -eq 4 ] || fail "expected 4 programs, got: $programs"
while read -r vert frag; do
  case "$frag" in
    background.frag) link "$vert" "$frag" "GLOBE 0"; link "$vert" "$frag" "GLOBE 1" ;;
    raycast.frag) for c in "${raycast_combos[@]}"; do IFS='|' read -r -a d <<<"$c"; link "$vert" "$frag" "${d[@]}"; done ;;
    *) link "$vert" "$frag" ;;
  esac
done <<<"$programs"
[ "$links" -eq 514 ] || fail "linked $links programs, expected 1 + 1 + 2 + 510 (background.frag: GLOBE 0, 1; raycast.frag: 3 x 2^3 x 3 x 6 define combinations, 72 with TFEDGE 1 and 6 with GLOBE 0)"
echo "linked $links programs"

# A stage without its required define must fail with its #error, or this test could not catch anything.
for stage in background.frag raycast.frag; do
  ocast-shader-source "$stage" > bad.frag
  if glslangValidator bad.frag > log.txt 2>&1; then fail "$stage without its defines should not compile"; fi
  grep -q "#error" log.txt || fail "$stage without its defines: no #error in $(cat log.txt)"
done
# Line directives: the #error of raycast.frag is reported at its own file's source-string number and line.
num=$(( $(ocast-shader-source --list | grep -n '^raycast.frag$' | cut -d: -f1) - 1 ))
line=$(grep -n '^#error' "$OCAST_TESTS/../shaders/raycast.frag" | head -1 | cut -d: -f1)
grep -q "$num:$line:" log.txt || fail "raycast.frag's #error is not reported at $num:$line: $(cat log.txt)"
echo "required defines enforced"
