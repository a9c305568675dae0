#version 450 core
// SPDX-License-Identifier: MIT
// Shared vertex stage of the globe, terrain and proxy passes: positions relative to the scene
// origin (computed in double on the host), an optional normal and a scalar (elevation).
#include "view.glsl"

layout(location = 0) in vec3 a_positionOrigin;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_value;

out vec3 v_positionOrigin;
out vec3 v_positionEye;
out vec3 v_normal;
out float v_value;

void main() {
  vec4 eye = u_originToEye * vec4(a_positionOrigin, 1.0);
  v_positionOrigin = a_positionOrigin;
  v_positionEye = eye.xyz;
  v_normal = a_normal;
  v_value = a_value;
  gl_Position = u_eyeToClip * eye;
}
