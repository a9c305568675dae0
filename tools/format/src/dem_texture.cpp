// SPDX-License-Identifier: MIT
#include "ocast/dem_texture.hpp"

#include "ocast/error.hpp"
#include "ocast/png.hpp"
#include "ocast/rgb24.hpp"

namespace ocast {

json dem_texture_json(const std::string& file, const std::string& sha256, std::size_t width, std::size_t height,
                      double min, double max) {
  return {{"path", file},        {"sha256", sha256}, {"width", width}, {"height", height},
          {"encoding", "rgb24"}, {"units", "m"},     {"min", min},     {"max", max}};
}

Dem read_dem(const json& dem, const std::filesystem::path& dir, const std::string& where, double fill) {
  Dem d;
  d.lon = axis_from_json(dem.at("grid").at("lon"));
  d.lat = axis_from_json(dem.at("grid").at("lat"));
  const json& tex = dem.at("texture");
  const Image img = read_texture_png(tex, dir, where + ".texture");
  if (static_cast<std::size_t>(img.width) != d.lon.count || static_cast<std::size_t>(img.height) != d.lat.count)
    throw Error(Exit::descriptor, where + ".texture: " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                                      " pixels for a grid of " + std::to_string(d.lon.count) + "x" +
                                      std::to_string(d.lat.count));
  d.min = tex.at("min").get<double>();
  d.max = tex.at("max").get<double>();
  d.elevation_m.assign(static_cast<std::size_t>(img.width) * img.height, fill);
  d.valid.assign(d.elevation_m.size(), 0);
  decode_rgb24_tile(img.rgba.data(), img.width, 0, 0, img.width, img.height, d.min, d.max, d.lat.step < 0, fill,
                    d.elevation_m.data(), d.valid.data());
  return d;
}

}  // namespace ocast
