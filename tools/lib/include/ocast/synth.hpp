// SPDX-License-Identifier: MIT
// ocast-synth's work: synthetic inputs of known content (model output, bathymetry, land).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "ocast/region.hpp"

namespace ocast {

struct SynthOptions {
  std::string kind, out;
  std::optional<Region> region;  // gebco and land only
  std::uint64_t seed = 1;
  bool float_axes = false;  // hycom and roms: lon/lat stored as float32 (as Copernicus Marine does)
};
void run_synth(const SynthOptions& o);

}  // namespace ocast
