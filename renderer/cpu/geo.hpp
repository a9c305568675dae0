// SPDX-License-Identifier: MIT
// Double-precision vectors, the Earth-centred frame and the camera. Everything the host
// computes about positions is in double; only camera-relative or origin-relative offsets
// are ever converted to float for the GPU.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>

#include "ocast/earth.hpp"

namespace ocast::render {

struct dvec3 {
  double x = 0, y = 0, z = 0;
  dvec3 operator+(const dvec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  dvec3 operator-(const dvec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  dvec3 operator*(double s) const { return {x * s, y * s, z * s}; }
};
inline double dot(const dvec3& a, const dvec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline dvec3 cross(const dvec3& a, const dvec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(const dvec3& a) { return std::sqrt(dot(a, a)); }
inline dvec3 normalize(const dvec3& a) { return a * (1.0 / length(a)); }

// Earth-centred Cartesian position of (lon, lat) in degrees at distance `radius` from the centre.
inline dvec3 ecef(double lon_deg, double lat_deg, double radius) {
  const double lo = radians(lon_deg), la = radians(lat_deg);
  return {radius * std::cos(la) * std::cos(lo), radius * std::cos(la) * std::sin(lo), radius * std::sin(la)};
}
// The inverse of ecef for p at distance r = length(p): (lon, lat) in degrees, the longitude in
// [west, west + 360) (a scene's frame: Scene::longitude_seam).
inline std::array<double, 2> lon_lat(const dvec3& p, double r, double west) {
  const double lon = degrees(std::atan2(p.y, p.x));
  return {west + std::fmod(std::fmod(lon - west, 360.0) + 360.0, 360.0), degrees(std::asin(std::clamp(p.z / r, -1.0, 1.0)))};
}

// Column-major 4x4 matrix in double (OpenGL's layout).
struct dmat4 {
  std::array<double, 16> m{};
  static dmat4 identity() {
    dmat4 r;
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1;
    return r;
  }
  double& operator()(int row, int col) { return m[col * 4 + row]; }
  double operator()(int row, int col) const { return m[col * 4 + row]; }
  dmat4 operator*(const dmat4& b) const {
    dmat4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += (*this)(i, k) * b(k, j);
        r(i, j) = s;
      }
    return r;
  }
  std::array<float, 16> to_float() const {
    std::array<float, 16> f{};
    for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
    return f;
  }
};

// A camera looking at a target on the sphere. heading: degrees clockwise from north;
// pitch: degrees from the vertical (0 looks straight down, 90 at the horizon).
struct Camera {
  double lon = 0, lat = 0, range_m = 1e6, heading = 0, pitch = 0;
  double fov_y_deg = 40.0;
};

// The camera's frame in the Earth-centred system: position and the right/up/back axes
// (back = -viewing direction). Built in double; the view matrix is this frame relative to an
// origin, so what reaches float is an offset of at most the scene's size.
struct CameraFrame {
  dvec3 eye, right, up, back;
  double tan_half_fov_y = 0, aspect = 1, near_m = 1, far_m = 1;
};

CameraFrame camera_frame(const Camera& c, double earth_radius_m, int width, int height);
// View matrix mapping positions relative to `origin` into eye space.
dmat4 view_matrix(const CameraFrame& f, const dvec3& origin);
dmat4 projection_matrix(const CameraFrame& f);
// Unit direction of the ray through pixel centre (px, py), py counted from the bottom row.
dvec3 pixel_ray(const CameraFrame& f, double px, double py, int width, int height);

}  // namespace ocast::render
