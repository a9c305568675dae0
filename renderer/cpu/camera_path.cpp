// SPDX-License-Identifier: MIT
#include "camera_path.hpp"

#include <algorithm>
#include <cmath>

#include "ocast/document.hpp"
#include "ocast/error.hpp"
#include "view.hpp"

namespace ocast::render {
namespace {

// Unwraps angles (degrees) so that each differs from the one before by at most 180.
std::vector<double> unwrapped(std::vector<double> a) {
  for (std::size_t i = 1; i < a.size(); ++i) a[i] = a[i - 1] + std::remainder(a[i] - a[i - 1], 360.0);
  return a;
}

// Catmull-Rom (cubic Hermite with centred finite-difference tangents, one-sided at the ends;
// non-uniform times) through (t[i], p[i]) at time s within [t[i], t[i+1]].
double hermite(const std::vector<double>& t, const std::vector<double>& p, std::size_t i, double s) {
  auto tangent = [&](std::size_t k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, t.size() - 1);
    return (p[b] - p[a]) / (t[b] - t[a]);
  };
  const double h = t[i + 1] - t[i], u = (s - t[i]) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p[i] + (u3 - 2 * u2 + u) * h * tangent(i) + (-2 * u3 + 3 * u2) * p[i + 1] +
         (u3 - u2) * h * tangent(i + 1);
}

}  // namespace

CameraPath::CameraPath(std::vector<double> t, std::vector<Camera> keys) : t_(std::move(t)), fov_y_deg_(keys.at(0).fov_y_deg) {
  std::vector<double> lon, heading;
  for (const Camera& c : keys) {
    lon.push_back(c.lon);
    lat_.push_back(c.lat);
    log_range_.push_back(std::log(c.range_m));
    heading.push_back(c.heading);
    pitch_.push_back(c.pitch);
  }
  lon_ = unwrapped(lon);
  heading_ = unwrapped(heading);
}

Camera CameraPath::at(double s) const {
  std::size_t i = 0;
  if (t_.size() > 1) {
    s = std::clamp(s, t_.front(), t_.back());
    i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), s) - t_.begin());
    i = std::min(i == 0 ? 0 : i - 1, t_.size() - 2);
  }
  auto value = [&](const std::vector<double>& p) { return t_.size() == 1 ? p[0] : hermite(t_, p, i, s); };
  Camera c;
  c.fov_y_deg = fov_y_deg_;
  c.lon = std::remainder(value(lon_), 360.0);
  if (c.lon >= 180) c.lon -= 360;
  c.lat = std::clamp(value(lat_), -89.9, 89.9);
  c.range_m = std::exp(value(log_range_));
  c.heading = std::fmod(std::fmod(value(heading_), 360.0) + 360.0, 360.0);
  c.pitch = std::clamp(value(pitch_), 0.0, 89.0);
  return c;
}

CameraPath read_camera_path(const std::filesystem::path& file) {
  const json doc = read_json_file(file);
  validate_document(doc, file.string(), "ocast-camera-path");
  std::vector<double> t;
  std::vector<Camera> keys;
  const json& k = doc.at("keyframes");
  for (std::size_t i = 0; i < k.size(); ++i) {
    const double ti = k[i].at("t").get<double>();
    if (!t.empty() && !(ti > t.back()))
      throw Error(Exit::descriptor, file.string() + ": keyframes[" + std::to_string(i) + "].t: " + num(ti) +
                                        " does not come after the keyframe before it (" + num(t.back()) + ")");
    t.push_back(ti);
    keys.push_back(camera_from(k[i].at("camera")));
  }
  return CameraPath(std::move(t), std::move(keys));
}

}  // namespace ocast::render
