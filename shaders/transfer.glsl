// SPDX-License-Identifier: MIT
// Colour and opacity of a normalized value V in [0, 1], one fetch from the transfer table that
// Renderer::update_transfer_table (renderer/gl/renderer.cpp) builds on the host from
// nonlinear_map, the colormap and opacity_at (tools/format/include/ocast/colour_mapping.hpp):
// texel i holds V = i / (size - 1), so V is rounded to a step of 1/16383 (interval edges move
// by at most half of that). Outside symbols: none.
#ifndef OCAST_TRANSFER_GLSL
#define OCAST_TRANSFER_GLSL

layout(binding = 7) uniform sampler1D u_transfer;  // RGBA32F: colour, opacity per ds_ref

vec4 transfer(float v) {
  int n = textureSize(u_transfer, 0);
  return texelFetch(u_transfer, int(clamp(v, 0.0, 1.0) * float(n - 1) + 0.5), 0);
}

#endif
