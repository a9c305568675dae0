// SPDX-License-Identifier: MIT
#include "ocast/depthid_texture.hpp"

#include <algorithm>
#include <cmath>

#include "ocast/error.hpp"
#include "ocast/png.hpp"

namespace ocast {

std::vector<std::uint8_t> depthid_texels(const std::vector<double>& depths, double depth_max, double resolution,
                                         double unit, std::size_t* width_out) {
  const auto width = static_cast<std::size_t>(std::floor(depth_max / resolution + 1e-9)) + 1;
  std::vector<std::uint8_t> px(width * 3, 0);
  const std::size_t n = depths.size();
  for (std::size_t t = 0; t < width; ++t) {
    const double z = static_cast<double>(t) * resolution;
    // The layer at or above z: the last one whose depth <= z (layer 0 above the first).
    auto it = std::upper_bound(depths.begin(), depths.end(), z + 1e-9);
    std::size_t k = it == depths.begin() ? 0 : static_cast<std::size_t>(it - depths.begin()) - 1;
    // Interval to the next layer; below the deepest layer the last interval repeats.
    double interval = k + 1 < n ? depths[k + 1] - depths[k] : (n > 1 ? depths[n - 1] - depths[n - 2] : 0.0);
    auto q = static_cast<std::uint32_t>(std::lround(interval / unit));
    px[t * 3 + 0] = static_cast<std::uint8_t>(k);
    px[t * 3 + 1] = static_cast<std::uint8_t>(q >> 8);
    px[t * 3 + 2] = static_cast<std::uint8_t>(q & 0xff);
  }
  *width_out = width;
  return px;
}

double depthid_interval_unit(const std::vector<double>& depths) {
  double max_interval = 0;
  for (std::size_t k = 1; k < depths.size(); ++k) max_interval = std::max(max_interval, depths[k] - depths[k - 1]);
  return max_interval * 10.0 <= 65535.0 ? 0.1 : 1.0;
}

json depthid_texture_json(const std::string& file, const std::string& sha256, std::size_t width, double resolution_m,
                          double depth_max_m, double interval_unit_m) {
  return {{"path", file},
          {"sha256", sha256},
          {"width", width},
          {"height", 1},
          {"encoding", "layer-interval"},
          {"resolution_m", resolution_m},
          {"depth_max_m", depth_max_m},
          {"interval_unit_m", interval_unit_m}};
}

DepthIdTable read_depthid(const json& depthid, const std::filesystem::path& dir, std::size_t layers,
                          const std::string& where) {
  const json& tex = depthid.at("texture");
  const Image img = read_texture_png(tex, dir, where + ".texture");
  DepthIdTable d;
  d.resolution_m = tex.at("resolution_m").get<double>();
  const double unit = tex.at("interval_unit_m").get<double>();
  for (int t = 0; t < img.width; ++t) {
    const std::uint8_t* p = &img.rgba[static_cast<std::size_t>(t) * 4];
    if (p[0] >= layers)
      throw Error(Exit::descriptor, where + ".texture: texel " + std::to_string(t) + " names layer " +
                                        std::to_string(p[0]) + " of " + std::to_string(layers));
    d.layer.push_back(p[0]);
    d.interval_m.push_back(static_cast<float>((p[1] * 256 + p[2]) * unit));
  }
  return d;
}

}  // namespace ocast
