#version 450 core
// SPDX-License-Identifier: MIT
// Terrain: the DEM heightfield, lit and coloured by elevation, writing its colour and, for the
// ray caster, the distance from the eye along the ray and whether it is land. The globe round
// it is met per pixel after this pass (pixel.glsl, globe_hit). Outside symbols: view.glsl's
// camera through mesh.vert. Uniforms set by Renderer::draw_surfaces.

in vec3 v_positionOrigin;
in vec3 v_positionEye;
in vec3 v_normal;
in float v_value;

uniform vec3 u_lightEarth;    // unit direction towards the light

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec2 out_hit;   // distance from the eye, land flag

vec3 ramp(vec3 a, vec3 b, float t) { return mix(a, b, clamp(t, 0.0, 1.0)); }

void main() {
  vec3 n = normalize(v_normal);
  float e = v_value;
  vec3 albedo = e >= 0.0 ? ramp(vec3(0.36, 0.52, 0.30), vec3(0.72, 0.64, 0.50), e / 2000.0)
                         : ramp(vec3(0.78, 0.80, 0.74), vec3(0.20, 0.26, 0.36), sqrt(-e / 5000.0));
  float land = e >= 0.0 ? 1.0 : 0.0;
  float diffuse = max(dot(n, u_lightEarth), 0.0);
  out_color = vec4(albedo * (0.35 + 0.65 * diffuse), 1.0);
  out_hit = vec2(length(v_positionEye), land);
}
