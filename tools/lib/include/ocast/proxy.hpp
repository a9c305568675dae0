// SPDX-License-Identifier: MIT
// ocast-proxy's work: the paper's coastline-clipped minimal proxy volume (ocast/proxy_mesh.hpp).
#pragma once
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
};
json run_proxy(const ProxyOptions& o);

}  // namespace ocast
