#version 450 core
// SPDX-License-Identifier: MIT
// One triangle covering the viewport, at depth 1 (the far plane): drawn with GL_GREATER, it
// reaches only the pixels where the proxy pass wrote a depth, with GL_LEQUAL only the others
// (Renderer::draw_volume). No vertex buffer.
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(p, 1.0, 1.0);
}
