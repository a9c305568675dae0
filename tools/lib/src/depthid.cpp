// SPDX-License-Identifier: MIT
// ocast-depthid: the paper's depth-identification texture (Fig 5a; ocast/depthid_texture.hpp).
#include "ocast/depthid.hpp"

#include <filesystem>
#include <iostream>

#include "ocast/cf.hpp"
#include "ocast/depthid_texture.hpp"
#include "ocast/descriptor.hpp"
#include "ocast/error.hpp"
#include "ocast/png.hpp"

namespace ocast {

json run_depthid(const DepthIdOptions& o) {
  std::vector<double> all = read_layer_depths(o.input, o.variable, o.levels);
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
  const double unit = depthid_interval_unit(depths);
  std::size_t width = 0;
  if (depth_max / o.resolution + 1 > 16384)
    throw Error(Exit::selection, o.input + ": depth range " + num(depth_max) + " m at --resolution " +
                                     num(o.resolution) + " m needs more than 16384 texels; raise --resolution");
  std::vector<std::uint8_t> px = depthid_texels(depths, depth_max, o.resolution, unit, &width);
  std::filesystem::path out(o.out);
  AtomicFile png(out);
  write_png(png, static_cast<int>(width), 1, 3, px);
  json d = document_head("ocast-depthid", "ocast-depthid");
  d.update({
      {"source", source_json(o.input)},
      {"depths_m", depths},
      {"texture", depthid_texture_json(out.filename().string(), sha256_file(png.temp_path().string()), width,
                                       o.resolution, depth_max, unit)},
  });
  commit_with_descriptor(png, d, "ocast-depthid");
  std::cerr << "ocast-depthid: wrote " << o.out << " (" << width << " texels, " << depths.size() << " layers, 0.."
            << depth_max << " m)\n";
  return d;
}

}  // namespace ocast
