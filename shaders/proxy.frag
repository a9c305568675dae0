#version 450 core
// SPDX-License-Identifier: MIT
// Ray entry and exit: front faces write the nearest, back faces the farthest distance from the
// eye (the host blends attachment 0 with MIN and attachment 1 with MAX; no depth test).
in vec3 v_positionOrigin;
in vec3 v_positionEye;
in vec3 v_normal;
in float v_value;

layout(location = 0) out float out_entry;
layout(location = 1) out float out_exit;

const float kFar = 3.0e38;

void main() {
  float t = length(v_positionEye);
  out_entry = gl_FrontFacing ? t : kFar;
  out_exit = gl_FrontFacing ? -kFar : t;
}
