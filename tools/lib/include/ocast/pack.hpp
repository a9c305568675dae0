// SPDX-License-Identifier: MIT
// ocast-pack's work: a NetCDF variable's depth layers as an rgb24 atlas (ocast/atlas.hpp).
#pragma once
#include <string>

#include "ocast/cf.hpp"
#include "ocast/document.hpp"

namespace ocast {

struct PackOptions {
  std::string input, out;
  ReadRequest read;
};
// Writes OUT (the atlas PNG) and OUT.json atomically; returns the descriptor.
json run_pack(const PackOptions& o);

}  // namespace ocast
