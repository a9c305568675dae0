// SPDX-License-Identifier: MIT
// Colour and opacity of a normalized value V in [0, 1], one fetch from the transfer table that
// Renderer::update_transfer_table (renderer/gl/renderer.cpp) builds on the host from
// nonlinear_map, the colormap and opacity_at (tools/format/include/ocast/colour_mapping.hpp):
// texel i holds V = i / (size - 1), so V is rounded to a step of 1/16383 (interval edges move
// by at most half of that). Outside symbols: OPACITY_CORRECTION and PREINT (raycast.frag's
// required defines).
#ifndef OCAST_TRANSFER_GLSL
#define OCAST_TRANSFER_GLSL

// RGBA32F: colour, and opacity per ds_ref a, or with OPACITY_CORRECTION log2(1 - min(a, 0.9999)).
layout(binding = 7) uniform sampler1D u_transfer;

vec4 transfer(float v) {
  int n = textureSize(u_transfer, 0);
  return texelFetch(u_transfer, int(clamp(v, 0.0, 1.0) * float(n - 1) + 0.5), 0);
}

// Composites the point value v over a step `len` reference lengths long (its opacity corrected
// to the length with OPACITY_CORRECTION, the defining program's define: 1 - (1 - a)^len).
void composite_point(float v, float len, inout vec3 color, inout float alpha) {
  vec4 tf = transfer(v);
#if OPACITY_CORRECTION
  float a = 1.0 - exp2(len * tf.a);
#else
  float a = tf.a;
#endif
  color += (1.0 - alpha) * a * tf.rgb;
  alpha += (1.0 - alpha) * a;
}

#if PREINT
// Pre-integration through the integral functions (renderer/cpu/preintegration.hpp): K (rgb) and
// T (a) at V, linear between the table's texels.
layout(binding = 10) uniform sampler1D u_integrals;

// Premultiplied colour and opacity of a segment `len` reference lengths long whose value runs
// linearly from `front` to `back`. Nearly equal ends: the point value at the midpoint (the
// difference quotient would be float noise).
vec4 segment_transfer(float front, float back, float len) {
  float dv = back - front;
  if (abs(dv) < 1e-3) {
    vec4 p = transfer(0.5 * (front + back));
    float a = 1.0 - pow(1.0 - min(p.a, 0.9999), len);
    return vec4(p.rgb * a, a);
  }
  float n = float(textureSize(u_integrals, 0));
  vec4 f = texture(u_integrals, (clamp(front, 0.0, 1.0) * (n - 1.0) + 0.5) / n);
  vec4 b = texture(u_integrals, (clamp(back, 0.0, 1.0) * (n - 1.0) + 0.5) / n);
  float depth = b.a - f.a;  // optical depth over the value range, times dv
  float a = 1.0 - exp(-max(depth / dv, 0.0) * len);
  vec3 c = abs(depth) > 1e-9 ? (b.rgb - f.rgb) / depth : vec3(0.0);
  return vec4(c * a, a);
}

// Composites the segment from `front` (-1: none) to the sample `back` (-1: none follows: the ray
// leaves the volume, meets the seabed or a hidden macrocell, and the front's own step takes its
// point value, as without pre-integration), `len` reference lengths long.
void composite_segment(float front, float back, float len, inout vec3 color, inout float alpha) {
  if (front < 0.0) return;
  vec4 seg = segment_transfer(front, back < 0.0 ? front : back, len);
  color += (1.0 - alpha) * seg.rgb;
  alpha += (1.0 - alpha) * seg.a;
}
#endif

#endif
