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

json pack_step_texture(const json& pack, std::size_t step, const std::string& where) {
  json tex = pack.at("texture");
  if (!pack.contains("time")) {
    if (step != 0) throw Error(Exit::descriptor, where + ": time step " + std::to_string(step) + " asked of a pack without a time axis");
    return tex;
  }
  const json& steps = pack.at("time").at("steps");
  if (step >= steps.size())
    throw Error(Exit::descriptor, where + ".time.steps: step " + std::to_string(step) + " asked of " + std::to_string(steps.size()));
  tex["path"] = steps[step].at("path");
  tex["sha256"] = steps[step].at("sha256");
  return tex;
}

std::optional<TimeAxis> pack_time_axis(const json& pack, const std::string& where) {
  if (!pack.contains("time")) return std::nullopt;
  const json& t = pack.at("time");
  std::vector<double> values;
  for (const json& s : t.at("steps")) values.push_back(s.at("value").get<double>());
  TimeAxis a;
  if (t.contains("units")) {
    try {
      a = decode_time_axis(t.at("axis"), t.at("units"), t.at("calendar"), t.at("climatology"), values, where + ".time");
    } catch (const Error& e) {
      throw Error(Exit::descriptor, e.what());
    }
  } else {
    a.name = t.at("axis").get<std::string>();
    for (std::size_t i = 0; i < values.size(); ++i) a.steps.push_back({i, values[i], static_cast<double>(i), ""});
  }
  for (std::size_t i = 0; i < a.steps.size(); ++i) a.steps[i].index = t.at("steps")[i].at("index").get<std::size_t>();
  return a;
}

PackVolume read_pack_volume(const json& pack, const std::filesystem::path& dir, const std::string& where, float fill,
                            std::size_t step) {
  PackVolume v;
  const json& var = pack.at("variable");
  v.name = var.at("name").get<std::string>();
  v.units = var.at("units").get<std::string>();
  v.long_name = var.at("long_name").get<std::string>();
  v.lon = axis_from_json(pack.at("grid").at("lon"));
  v.lat = axis_from_json(pack.at("grid").at("lat"));
  v.depths_m = pack.at("grid").at("depths_m").get<std::vector<double>>();
  const json tex = pack_step_texture(pack, step, where);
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
