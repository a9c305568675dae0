# SPDX-License-Identifier: MIT
# Every shader stage, in every define combination the renderer can ask for, compiles with
# glslangValidator (Debian's glslang-tools), expanded exactly as the renderer expands it.
source "$(dirname "$0")/lib.sh"
command -v glslangValidator >/dev/null || fail "glslangValidator not found (tools/install-deps.sh installs glslang-tools)"
n=0
check() {  # check STAGE DEFINES...
  local stage=$1; shift
  local out="$n.${stage##*.}"
  ocast-shader-source "$stage" "$@" > "$out"
  glslangValidator "$out" > log.txt 2>&1 || fail "$stage with [$*] does not compile: $(cat log.txt)"
  n=$((n + 1))
}
listed=$(ocast-shader-source --list | tr '\n' ' ')
for f in fullscreen.vert geo.glsl mesh.vert proxy.frag raycast.frag surface.frag transfer.glsl view.glsl volume.glsl; do
  case " $listed " in *" $f "*) ;; *) fail "$f is not compiled into the renderer";; esac
done
check mesh.vert
check fullscreen.vert
check proxy.frag
check surface.frag SURFACE_GLOBE
check surface.frag SURFACE_TERRAIN
for s in SAMPLING_UNIFORM SAMPLING_PAPER SAMPLING_ADAPTIVE; do
  for i in INTERP_SEABED INTERP_TRILINEAR; do
    for oc in 0 1; do for r in 0 1; do for dem in 0 1; do
      check raycast.frag $s $i "OPACITY_CORRECTION $oc" "REFINE $r" "HAS_DEM $dem"
    done; done; done
  done
done
# A stage without its required define must fail, or this test could not catch anything.
ocast-shader-source surface.frag > bad.frag
if glslangValidator bad.frag > /dev/null 2>&1; then fail "surface.frag without a SURFACE_ define should not compile"; fi
echo "compiled $n stage/define combinations"
