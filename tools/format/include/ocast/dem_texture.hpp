// SPDX-License-Identifier: MIT
// The DEM artifact (ocast-dem's output, kind "ocast-dem"): elevation in metres (positive up) as
// one rgb24 RGBA8 PNG on a regular lon/lat grid, row 0 the first latitude. Written by ocast-dem,
// read by the scene loader and ocast-proxy.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "ocast/document.hpp"
#include "ocast/region.hpp"

namespace ocast {

// A DEM, decoded: elevation_m[j * lon.count + i], j along lat; no-data pixels hold `fill` and valid 0.
struct Dem {
  RegularAxis lon, lat;
  double min = 0, max = 0;  // the rgb24 range (the lowest and highest elevation)
  std::vector<double> elevation_m;
  std::vector<std::uint8_t> valid;
  double at(std::size_t j, std::size_t i) const { return elevation_m[j * lon.count + i]; }
};

// The descriptor's "texture" object.
json dem_texture_json(const std::string& file, const std::string& sha256, std::size_t width, std::size_t height,
                      double min, double max);

// Elevation given to no-data DEM pixels by the renderers: deeper than any ocean.
inline constexpr double kNoDataElevation = -11000.0;

// Reads the texture of a validated DEM descriptor (paths relative to dir).
Dem read_dem(const json& dem, const std::filesystem::path& dir, const std::string& where, double fill = kNoDataElevation);

}  // namespace ocast
