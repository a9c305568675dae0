// SPDX-License-Identifier: MIT
// Positions on the sphere. Outside symbols: none (included by every stage that needs them).
#ifndef OCAST_GEO_GLSL
#define OCAST_GEO_GLSL

const float kPi = 3.14159265358979;
const float kDegrees = 57.2957795130823;

// Longitude continuous from `west` (degrees, in [west, west + 360)) and latitude of an
// Earth-centred position.
vec2 lon_lat(vec3 positionEarth, float west) {
  float lon = atan(positionEarth.y, positionEarth.x) * kDegrees;
  lon = west + mod(lon - west, 360.0);
  float lat = atan(positionEarth.z, length(positionEarth.xy)) * kDegrees;
  return vec2(lon, lat);
}

#endif
