// SPDX-License-Identifier: MIT
#include "geo.hpp"

#include <algorithm>

namespace ocast::render {

CameraFrame camera_frame(const Camera& c, double earth_radius_m, int width, int height) {
  const double lo = radians(c.lon), la = radians(c.lat);
  const dvec3 target = ecef(c.lon, c.lat, earth_radius_m);
  const dvec3 vertical{std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
  const dvec3 east{-std::sin(lo), std::cos(lo), 0};
  const dvec3 north = cross(vertical, east);
  const double h = radians(c.heading), p = radians(c.pitch);
  // Horizontal direction the camera faces, then tilt the view from straight down by pitch.
  const dvec3 forward_h = north * std::cos(h) + east * std::sin(h);
  const dvec3 view = vertical * -std::cos(p) + forward_h * std::sin(p);
  CameraFrame f;
  f.eye = target - view * c.range_m;
  f.back = view * -1.0;
  // Up on screen: the horizontal forward direction tilted with the view (well defined at pitch 0).
  const dvec3 up = vertical * std::sin(p) + forward_h * std::cos(p);
  f.up = normalize(up);
  f.right = normalize(cross(f.up, f.back));
  f.tan_half_fov_y = std::tan(radians(c.fov_y_deg) / 2);
  f.aspect = static_cast<double>(width) / height;
  const double altitude = length(f.eye) - earth_radius_m;
  f.near_m = std::max(1.0, 0.2 * std::min(c.range_m, std::max(altitude, 1.0)));
  f.far_m = c.range_m + 2.0 * earth_radius_m;
  return f;
}

dmat4 view_matrix(const CameraFrame& f, const dvec3& origin) {
  const dvec3 e = f.eye - origin;
  dmat4 v = dmat4::identity();
  const dvec3 axes[3] = {f.right, f.up, f.back};
  for (int r = 0; r < 3; ++r) {
    v(r, 0) = axes[r].x;
    v(r, 1) = axes[r].y;
    v(r, 2) = axes[r].z;
    v(r, 3) = -dot(axes[r], e);
  }
  return v;
}

dmat4 projection_matrix(const CameraFrame& f) {
  dmat4 p;
  const double n = f.near_m, fa = f.far_m;
  p(0, 0) = 1.0 / (f.tan_half_fov_y * f.aspect);
  p(1, 1) = 1.0 / f.tan_half_fov_y;
  p(2, 2) = -(fa + n) / (fa - n);
  p(2, 3) = -2.0 * fa * n / (fa - n);
  p(3, 2) = -1.0;
  return p;
}

dvec3 pixel_ray(const CameraFrame& f, double px, double py, int width, int height) {
  const double x = (2.0 * px / width - 1.0) * f.tan_half_fov_y * f.aspect;
  const double y = (2.0 * py / height - 1.0) * f.tan_half_fov_y;
  return normalize(f.right * x + f.up * y - f.back);
}

}  // namespace ocast::render
