// SPDX-License-Identifier: MIT
// ocast-depthid: the paper's depth-identification texture (Fig 5a).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "ocast/error.hpp"
#include "ocast/tools.hpp"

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

json run_depthid(const DepthIdOptions& o) {
  std::vector<double> all = read_layer_depths(o.input, o.variable);
  std::vector<double> depths;
  for (double d : all)
    if (!o.depth_max || d <= *o.depth_max + 1e-9) depths.push_back(d);
  if (depths.empty())
    throw Error(Exit::selection, o.input + ": no layer at or above --depth-max " + num(*o.depth_max) + " m");
  if (depths.size() > 256)
    throw Error(Exit::selection, o.input + ": " + std::to_string(depths.size()) +
                                     " layers; the R channel holds at most 256 (use --depth-max)");
  if (depths.front() < 0)
    throw Error(Exit::variable, o.input + ": the shallowest layer lies above the sea surface (" +
                                    num(depths.front()) + " m)");
  if (!(o.resolution > 0)) throw Error(Exit::usage, "--resolution must be positive");
  const double depth_max = o.depth_max.value_or(depths.back());
  double max_interval = 0;
  for (std::size_t k = 1; k < depths.size(); ++k) max_interval = std::max(max_interval, depths[k] - depths[k - 1]);
  const double unit = max_interval * 10.0 <= 65535.0 ? 0.1 : 1.0;  // decimetres unless an interval exceeds 6553.5 m
  std::size_t width = 0;
  if (depth_max / o.resolution + 1 > 16384)
    throw Error(Exit::selection, o.input + ": depth range " + num(depth_max) + " m at --resolution " +
                                     num(o.resolution) + " m needs more than 16384 texels; raise --resolution");
  std::vector<std::uint8_t> px = depthid_texels(depths, depth_max, o.resolution, unit, &width);
  std::filesystem::path out(o.out);
  AtomicFile png(out);
  write_png(png, static_cast<int>(width), 1, 3, px);
  json d = {
      {"kind", "ocast-depthid"},
      {"format_version", kFormatVersion},
      {"tool", tool_json("ocast-depthid")},
      {"source", source_json(o.input)},
      {"depths_m", depths},
      {"texture",
       {{"path", out.filename().string()},
        {"sha256", sha256_file(png.temp_path().string())},
        {"width", width},
        {"height", 1},
        {"encoding", "layer-interval"},
        {"resolution_m", o.resolution},
        {"depth_max_m", depth_max},
        {"interval_unit_m", unit}}},
  };
  commit_with_descriptor(png, d, "ocast-depthid");
  std::cerr << "ocast-depthid: wrote " << o.out << " (" << width << " texels, " << depths.size() << " layers, 0.."
            << depth_max << " m)\n";
  return d;
}

}  // namespace ocast
