// SPDX-License-Identifier: MIT
#include "ocast/atlas.hpp"

#include <algorithm>
#include <cmath>

#include "ocast/error.hpp"
#include "ocast/png.hpp"

namespace ocast {

AtlasLayout AtlasLayout::for_grid(std::size_t nx, std::size_t ny, std::size_t nz) {
  AtlasLayout a;
  auto cols = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(nz * ny) / static_cast<double>(nx))));
  a.columns = std::clamp<std::size_t>(cols, 1, nz);
  a.rows = (nz + a.columns - 1) / a.columns;
  a.tile_width = nx;
  a.tile_height = ny;
  a.layers = nz;
  return a;
}

std::vector<std::uint8_t> encode_atlas(const AtlasLayout& a, const std::vector<double>& values, Quantizer& q) {
  const std::size_t nx = a.tile_width, ny = a.tile_height, width = a.width();
  std::vector<std::uint8_t> px(width * a.height() * 4, 0);
  for (std::size_t k = 0; k < a.layers; ++k) {
    const std::size_t ox = a.tile_x(k), oy = a.tile_y(k);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        if (double v = values[(k * ny + j) * nx + i]; !std::isnan(v)) q.put(v, &px[((oy + j) * width + ox + i) * 4]);
  }
  return px;
}

json atlas_texture_json(const AtlasLayout& a, const std::string& file, const std::string& sha256, double min, double max) {
  return {{"path", file},          {"sha256", sha256},   {"width", a.width()},        {"height", a.height()},
          {"columns", a.columns},  {"rows", a.rows},     {"tile_width", a.tile_width}, {"tile_height", a.tile_height},
          {"layers", a.layers},    {"encoding", "rgb24"}, {"min", min},                {"max", max}};
}

AtlasLayout atlas_layout_from_json(const json& t) {
  AtlasLayout a;
  a.columns = t.at("columns").get<std::size_t>();
  a.rows = t.at("rows").get<std::size_t>();
  a.tile_width = t.at("tile_width").get<std::size_t>();
  a.tile_height = t.at("tile_height").get<std::size_t>();
  a.layers = t.at("layers").get<std::size_t>();
  return a;
}

PackVolume read_pack_volume(const json& pack, const std::filesystem::path& dir, const std::string& where, float fill) {
  PackVolume v;
  const json& var = pack.at("variable");
  v.name = var.at("name").get<std::string>();
  v.units = var.at("units").get<std::string>();
  v.long_name = var.at("long_name").get<std::string>();
  v.lon = axis_from_json(pack.at("grid").at("lon"));
  v.lat = axis_from_json(pack.at("grid").at("lat"));
  v.depths_m = pack.at("grid").at("depths_m").get<std::vector<double>>();
  const json& tex = pack.at("texture");
  v.min = tex.at("min").get<double>();
  v.max = tex.at("max").get<double>();
  const AtlasLayout a = atlas_layout_from_json(tex);
  if (a.tile_width != v.lon.count || a.tile_height != v.lat.count || a.layers != v.depths_m.size() ||
      a.columns * a.rows < a.layers)
    throw Error(Exit::descriptor, where + ".texture: tiles of " + std::to_string(a.tile_width) + "x" +
                                      std::to_string(a.tile_height) + "x" + std::to_string(a.layers) +
                                      " do not match the grid");
  const Image img = read_texture_png(tex, dir, where + ".texture");
  const std::size_t plane = a.tile_width * a.tile_height;
  v.values.assign(plane * a.layers, fill);
  v.valid.assign(plane * a.layers, 0);
  const bool north_first = v.lat.step < 0;
  for (std::size_t k = 0; k < a.layers; ++k)
    decode_rgb24_tile(img.rgba.data(), img.width, static_cast<int>(a.tile_x(k)), static_cast<int>(a.tile_y(k)),
                      static_cast<int>(a.tile_width), static_cast<int>(a.tile_height), v.min, v.max, north_first, fill,
                      &v.values[k * plane], &v.valid[k * plane]);
  return v;
}

}  // namespace ocast
