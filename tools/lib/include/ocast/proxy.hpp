// SPDX-License-Identifier: MIT
// ocast-proxy's work: the paper's coastline-clipped minimal proxy volume (ocast/proxy_mesh.hpp).
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "ocast/document.hpp"
#include "ocast/region.hpp"

namespace ocast {

struct ProxyOptions {
  std::string land, out, pack, dem;
  Region region;
  std::optional<double> depth_max;
  double tolerance = 100.0;  // metres
  // Coast simplification (degrees; Douglas-Peucker keeping each polygon's topology). Unset: a
  // quarter of the pack's cell, else of the DEM's pixel (the data cannot show finer coasts);
  // 0 keeps every vertex.
  std::optional<double> simplify_deg;
  // The land pulled back from the sea by this many degrees (unset: one DEM pixel plus the simplification
  // with --dem, else 0), so that water the DEM and the data have beyond the coast file's coast stays in the proxy.
  std::optional<double> coast_margin_deg;
  std::size_t memory_limit = 0;  // bytes; 0: default_memory_limit()
  std::string land_side = "left";  // open coastlines: the land's side ("left" as GSHHG and OSM, or "right")
};
json run_proxy(const ProxyOptions& o);

}  // namespace ocast
