// SPDX-License-Identifier: MIT
// ocast-pack: a variable's depth layers as one rgb24 RGBA8 PNG atlas (ocast/atlas.hpp).
#include "ocast/pack.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "ocast/atlas.hpp"
#include "ocast/descriptor.hpp"
#include "ocast/error.hpp"
#include "ocast/png.hpp"

namespace ocast {

namespace {
constexpr std::size_t kMaxTexture = 16384;  // GL_MAX_TEXTURE_SIZE of current desktop GPUs and llvmpipe

json axis_fit_json(const AxisFit& a) { return {{"stored_type", a.stored_type}, {"max_deviation_deg", a.max_deviation}}; }

}  // namespace

json run_pack(const PackOptions& o) {
  Field f = read_field(o.input, o.read);
  double vmin = INFINITY, vmax = -INFINITY;
  std::size_t valid = 0;
  for (double v : f.values)
    if (!std::isnan(v)) {
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
      ++valid;
    }
  if (valid == 0)
    throw Error(Exit::selection, o.input + ": variable '" + f.variable + "': every value in region " + f.region.str() +
                                     " is missing (_FillValue / missing_value / valid range)");
  const AtlasLayout layout = AtlasLayout::for_grid(f.nx(), f.ny(), f.nz());
  const std::size_t width = layout.width(), height = layout.height();
  if (width > kMaxTexture || height > kMaxTexture)
    throw Error(Exit::selection, o.input + ": atlas of " + std::to_string(width) + " x " + std::to_string(height) +
                                     " pixels exceeds " + std::to_string(kMaxTexture) +
                                     "; choose a smaller --region or --depth-max");
  Quantizer q(vmin, vmax);
  const std::vector<std::uint8_t> px = encode_atlas(layout, f.values, q);
  std::filesystem::path out(o.out);
  AtomicFile png(out);
  write_png(png, static_cast<int>(width), static_cast<int>(height), 4, px);
  json d = document_head("ocast-pack", "ocast-pack");
  d.update({
      {"source", source_json(o.input)},
      {"variable",
       {{"name", f.variable}, {"units", f.units}, {"long_name", f.long_name}, {"standard_name", f.standard_name}}},
      {"region", region_json(f.region)},
      {"grid", {{"lon", axis_json(f.lon)}, {"lat", axis_json(f.lat)}, {"depths_m", f.depths}}},
      {"texture", atlas_texture_json(layout, out.filename().string(), sha256_file(png.temp_path().string()), vmin, vmax)},
      {"quantization", q.report(f.values.size() - valid)},
      {"grid_fit", {{"lon", axis_fit_json(f.lon_fit)}, {"lat", axis_fit_json(f.lat_fit)}}},
  });
  d["source"]["time_index"] = f.time;
  commit_with_descriptor(png, d, "ocast-pack");
  std::cerr << "ocast-pack: wrote " << o.out << " (" << width << " x " << height << ", " << f.nz() << " layers of "
            << f.nx() << " x " << f.ny() << ", max quantization error " << q.max_error() << " " << f.units << ")\n";
  return d;
}

}  // namespace ocast
