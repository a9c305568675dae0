// SPDX-License-Identifier: MIT
// ocast-depthid's work: the depth-identification texture of a file's layers (ocast/depthid_texture.hpp).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "ocast/document.hpp"

namespace ocast {

struct DepthIdOptions {
  std::string input, out, variable;
  std::optional<double> depth_max;
  double resolution = 1.0;
  std::vector<double> levels;  // curvilinear (ROMS) grids: the levels ocast-pack --levels was given
};
json run_depthid(const DepthIdOptions& o);

}  // namespace ocast
