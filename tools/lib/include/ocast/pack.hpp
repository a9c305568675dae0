// SPDX-License-Identifier: MIT
// ocast-pack's work: a NetCDF variable's depth layers as an rgb24 atlas (ocast/atlas.hpp).
#pragma once
#include <optional>
#include <string>

#include "ocast/cf.hpp"
#include "ocast/document.hpp"

namespace ocast {

struct PackOptions {
  std::string input, out;
  ReadRequest read;
  std::optional<std::string> time;  // --time selection (ocast/cf_time.hpp); default: read.time
};
// Writes OUT (the atlas PNG) and OUT.json atomically; returns the descriptor. Several time
// steps are read one at a time (twice: range, then encoding) and written as OUT's stem +
// "_tNNNN" + extension, one atlas each, all on one encoding range.
json run_pack(const PackOptions& o);

}  // namespace ocast
