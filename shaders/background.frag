#version 450 core
// SPDX-License-Identifier: MIT
// What a pixel the proxy does not cover shows: the surface it ends at (pixel.glsl: the terrain
// or the globe) or the background, and the ray caster's "no samples" in out_aux. raycast.frag
// runs only where the proxy pass drew (Renderer::draw_volume's depth tests): llvmpipe runs
// a shader's every branch on all its SIMD lanes, the lanes masked off, so a ray caster on every
// pixel cost the North Atlantic's 1280x720 frame 35 ms where no ray entered the volume. Outside
// symbols: pixel.glsl, geo.glsl, defines.glsl. Defines (required): GLOBE 0/1.
#extension GL_ARB_gpu_shader_fp64 : enable
#include "defines.glsl"
#if !defined(GLOBE)
#error "background.frag needs GLOBE"
#endif
#include "geo.glsl"
#include "pixel.glsl"

uniform vec3 u_background;

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_aux;  // as raycast.frag's: no samples, opacity 0, debug s -1

void main() {
  vec4 surface;
  vec2 hit;
  pixel_surface(ivec2(gl_FragCoord.xy), pixel_ray(), surface, hit);
  out_color = vec4(surface.a > 0.0 ? surface.rgb : u_background, 1.0);
  out_aux = vec4(0.0, 0.0, 0.0, -1.0);
}
