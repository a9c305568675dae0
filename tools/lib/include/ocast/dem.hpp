// SPDX-License-Identifier: MIT
// ocast-dem's work: any GDAL elevation raster cropped to a region, area-averaged down to a
// maximum size and rgb24-encoded (ocast/dem_texture.hpp).
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "ocast/document.hpp"
#include "ocast/region.hpp"

namespace ocast {

struct DemOptions {
  std::string input, out, variable;
  Region region;
  int max_size = 2048;
  std::size_t memory_limit = 0;
  std::optional<double> resolution;  // ROMS files: degrees (default: the median native spacing)
};
json run_dem(const DemOptions& o);

}  // namespace ocast
