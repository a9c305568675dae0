// SPDX-License-Identifier: MIT
// What a pixel sees before the volume: its ray, and the surface the ray ends at (the surface
// pass's terrain, or the globe). Outside symbols: geo.glsl (lon_lat), defines.glsl (GLOBE).
// Included by raycast.frag and background.frag; uniforms set by Renderer::set_volume_uniforms.
#ifndef OCAST_PIXEL_GLSL
#define OCAST_PIXEL_GLSL

layout(binding = 2) uniform sampler2D u_surfaceColor;  // RGBA8, alpha 0 = nothing drawn
layout(binding = 3) uniform sampler2D u_surfaceHit;    // RG32F distance from the eye, land flag

// Camera in the Earth-centred frame, in double: rays are rebuilt per pixel from these, so the
// sample depth never comes from a float position at Earth scale.
uniform dvec3 u_eyeEarth;
uniform dvec3 u_right;
uniform dvec3 u_up;
uniform dvec3 u_back;
uniform dvec2 u_tanHalfFov;       // x (includes aspect), y
uniform vec2 u_viewport;
uniform double u_earthRadius;

// The pixel's ray direction, unit length, in double.
dvec3 pixel_ray() {
  dvec2 ndc = dvec2(2.0 * dvec2(gl_FragCoord.xy) / dvec2(u_viewport) - 1.0);
  return normalize(u_right * (ndc.x * u_tanHalfFov.x) + u_up * (ndc.y * u_tanHalfFov.y) - u_back);
}

#if GLOBE
uniform vec3 u_lightEarth;        // unit direction towards the light
uniform vec4 u_region;            // the data's west, south, east (continuous from west), north

// The globe round the region: where the ray meets the sphere outside the region, the near side
// or else the far side seen through the region's hole, its lit colour (a 10-degree graticule)
// and distance; false where it meets neither. Met exactly per pixel rather than drawn as a mesh
// in the surface pass: rasterizing the disc cost llvmpipe about 40 ms of a 1280x720 frame (the
// North Atlantic's defaults, 183 ms) whatever its fragments did, and background.frag runs on
// every pixel anyway.
bool globe_hit(dvec3 dir, out vec3 color, out float t) {
  double b = dot(u_eyeEarth, dir);
  double disc = b * b - (dot(u_eyeEarth, u_eyeEarth) - u_earthRadius * u_earthRadius);
  if (disc < 0.0) return false;
  double root = sqrt(disc);
  for (int side = 0; side < 2; ++side) {
    double at = side == 0 ? -b - root : -b + root;
    if (at <= 0.0) continue;
    vec3 p = vec3(u_eyeEarth + dir * at);
    vec2 ll = lon_lat(p, u_region.x);
    if (ll.x <= u_region.z && ll.y >= u_region.y && ll.y <= u_region.w) continue;
    vec3 n = normalize(p);
    vec2 g = abs(fract(ll / 10.0 + 0.5) - 0.5) * 10.0;  // distance to the graticule, degrees
    float grid = 1.0 - smoothstep(0.0, 0.15, min(g.x * cos(ll.y / kDegrees), g.y));
    vec3 albedo = mix(vec3(0.13, 0.19, 0.30), vec3(0.35, 0.42, 0.52), grid * 0.6);
    color = albedo * (0.35 + 0.65 * max(dot(n, u_lightEarth), 0.0));
    t = float(at);
    return true;
  }
  return false;
}
#endif

// The surface the ray ends at: the surface pass's terrain (colour, alpha 0 where none; distance
// and land flag), or the globe where it is nearer, as the depth test had it when the surface
// pass drew the globe too.
void pixel_surface(ivec2 pixel, dvec3 dir, out vec4 surface, out vec2 hit) {
  surface = texelFetch(u_surfaceColor, pixel, 0);
  hit = texelFetch(u_surfaceHit, pixel, 0).rg;
#if GLOBE
  vec3 globe;
  float t;
  if (globe_hit(dir, globe, t) && (surface.a == 0.0 || t < hit.r)) {
    surface = vec4(globe, 1.0);
    hit = vec2(t, 0.0);
  }
#endif
}

#endif
