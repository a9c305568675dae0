// SPDX-License-Identifier: MIT
// ocast-pack: a variable's depth layers as one rgb24 RGBA8 PNG atlas.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "ocast/error.hpp"
#include "ocast/tools.hpp"

namespace ocast {

namespace {
constexpr std::size_t kMaxTexture = 16384;  // GL_MAX_TEXTURE_SIZE of current desktop GPUs and llvmpipe

}  // namespace

json run_pack(const PackOptions& o) {
  Field f = read_field(o.input, o.read);
  const std::size_t nx = f.nx(), ny = f.ny(), nz = f.nz();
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
  // Tiles arranged to make the atlas about square.
  auto cols = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(nz * ny) / static_cast<double>(nx))));
  cols = std::clamp<std::size_t>(cols, 1, nz);
  const std::size_t rows = (nz + cols - 1) / cols;
  const std::size_t width = cols * nx, height = rows * ny;
  if (width > kMaxTexture || height > kMaxTexture)
    throw Error(Exit::selection, o.input + ": atlas of " + std::to_string(width) + " x " + std::to_string(height) +
                                     " pixels exceeds " + std::to_string(kMaxTexture) +
                                     "; choose a smaller --region or --depth-max");
  std::vector<std::uint8_t> px(width * height * 4, 0);
  Quantizer q(vmin, vmax);
  for (std::size_t k = 0; k < nz; ++k) {
    const std::size_t ox = (k % cols) * nx, oy = (k / cols) * ny;
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        if (double v = f.at(k, j, i); !std::isnan(v)) q.put(v, &px[((oy + j) * width + ox + i) * 4]);
  }
  std::filesystem::path out(o.out);
  AtomicFile png(out);
  write_png(png, static_cast<int>(width), static_cast<int>(height), 4, px);
  json d = {
      {"kind", "ocast-pack"},
      {"format_version", kFormatVersion},
      {"tool", tool_json("ocast-pack")},
      {"source", source_json(o.input)},
      {"variable",
       {{"name", f.variable}, {"units", f.units}, {"long_name", f.long_name}, {"standard_name", f.standard_name}}},
      {"region", region_json(f.region)},
      {"grid", {{"lon", axis_json(f.lon)}, {"lat", axis_json(f.lat)}, {"depths_m", f.depths}}},
      {"texture",
       {{"path", out.filename().string()},
        {"sha256", sha256_file(png.temp_path().string())},
        {"width", width},
        {"height", height},
        {"columns", cols},
        {"rows", rows},
        {"tile_width", nx},
        {"tile_height", ny},
        {"layers", nz},
        {"encoding", "rgb24"},
        {"min", vmin},
        {"max", vmax}}},
      {"quantization", q.report(f.values.size() - valid)},
  };
  d["source"]["time_index"] = f.time;
  commit_with_descriptor(png, d, "ocast-pack");
  std::cerr << "ocast-pack: wrote " << o.out << " (" << width << " x " << height << ", " << nz << " layers of " << nx
            << " x " << ny << ", max quantization error " << q.max_error() << " " << f.units << ")\n";
  return d;
}

}  // namespace ocast
