#version 450 core
// SPDX-License-Identifier: MIT
// Globe and terrain: a lit surface writing its colour and, for the ray caster, the distance
// from the eye along the ray and whether it is land. Outside symbols: geo.glsl, view.glsl's
// camera through mesh.vert, defines.glsl. Uniforms set by Renderer::draw_surfaces. Defines
// (required): SURFACE (SURFACE_GLOBE: a sphere, not drawn inside the region; SURFACE_TERRAIN:
// the DEM heightfield, coloured by elevation).
#include "defines.glsl"
#if !defined(SURFACE)
#error "surface.frag needs SURFACE (SURFACE_GLOBE or SURFACE_TERRAIN)"
#endif
#include "geo.glsl"

in vec3 v_positionOrigin;
in vec3 v_positionEye;
in vec3 v_normal;
in float v_value;

uniform vec3 u_originEarth;   // scene origin in the Earth-centred frame (float: only for lon/lat)
uniform vec3 u_lightEarth;    // unit direction towards the light
uniform vec4 u_region;        // west, south, east (continuous from west), north

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec2 out_hit;   // distance from the eye, land flag

vec3 ramp(vec3 a, vec3 b, float t) { return mix(a, b, clamp(t, 0.0, 1.0)); }

void main() {
  vec3 positionEarth = u_originEarth + v_positionOrigin;
#if SURFACE == SURFACE_GLOBE
  vec2 ll = lon_lat(positionEarth, u_region.x);
  if (ll.x <= u_region.z && ll.y >= u_region.y && ll.y <= u_region.w) discard;
  vec3 n = normalize(positionEarth);
  float grid = 0.0;
  vec2 g = abs(fract(ll / 10.0 + 0.5) - 0.5) * 10.0;  // distance to the 10-degree graticule, degrees
  grid = 1.0 - smoothstep(0.0, 0.15, min(g.x * cos(ll.y / kDegrees), g.y));
  vec3 albedo = mix(vec3(0.13, 0.19, 0.30), vec3(0.35, 0.42, 0.52), grid * 0.6);
  float land = 0.0;
#elif SURFACE == SURFACE_TERRAIN
  vec3 n = normalize(v_normal);
  float e = v_value;
  vec3 albedo = e >= 0.0 ? ramp(vec3(0.36, 0.52, 0.30), vec3(0.72, 0.64, 0.50), e / 2000.0)
                         : ramp(vec3(0.78, 0.80, 0.74), vec3(0.20, 0.26, 0.36), sqrt(-e / 5000.0));
  float land = e >= 0.0 ? 1.0 : 0.0;
#else
#error "SURFACE must be SURFACE_GLOBE or SURFACE_TERRAIN"
#endif
  float diffuse = max(dot(n, u_lightEarth), 0.0);
  out_color = vec4(albedo * (0.35 + 0.65 * diffuse), 1.0);
  out_hit = vec2(length(v_positionEye), land);
}
