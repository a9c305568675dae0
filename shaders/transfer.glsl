// SPDX-License-Identifier: MIT
// Colour and opacity of a normalized value V in [0, 1]: the GPU twin of nonlinear_map and
// opacity_at (tools/format/include/ocast/colour_mapping.hpp; cli.render_nonlinear and the
// golden images compare them). Outside symbols: none. Uniforms set by
// Renderer::set_volume_uniforms (renderer/gl/renderer.cpp).
#ifndef OCAST_TRANSFER_GLSL
#define OCAST_TRANSFER_GLSL

layout(binding = 7) uniform sampler1D u_colormap;  // 256 RGB entries, linear filtering
uniform float u_L;                // nonlinear factor; 1 = linear
const int kMaxIntervals = 16;
uniform int u_intervalCount;
uniform vec3 u_intervals[kMaxIntervals];  // (from, to, alpha) on V; the last matching one wins

// V' = (L^V - 1) / (L - 1), the paper's formula (5); exactly V at L = 1 (series near 1: no 0/0).
float nonlinear(float v, float L) {
  float lnL = log(L);
  if (abs(lnL) < 1e-3) return v * (1.0 + 0.5 * (v - 1.0) * lnL);
  return (exp(v * lnL) - 1.0) / (L - 1.0);
}

vec3 value_color(float v) {
  float c = clamp(nonlinear(v, u_L), 0.0, 1.0);
  return texture(u_colormap, (c * 255.0 + 0.5) / 256.0).rgb;
}

// Opacity per reference length (ds_ref) of the interval transfer function.
float value_alpha(float v) {
  float a = 0.0;
  for (int i = 0; i < u_intervalCount; ++i)
    if (v >= u_intervals[i].x && v <= u_intervals[i].y) a = u_intervals[i].z;
  return a;
}

#endif
