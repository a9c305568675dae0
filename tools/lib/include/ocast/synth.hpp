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
  // roms-native: the seabed raster sampled for h (a regular lon/lat grid ocast reads) and the
  // grid's size (rho points and s-levels) and number of time steps.
  std::string seabed = "/usr/share/ferret-vis/data/etopo5.cdf", seabed_var = "ROSE";
  std::size_t nx = 160, ny = 140, nz = 20, steps = 2;
  bool size_given = false;  // hycom: nx x ny points over its region and HYCOM's first nz levels (size benchmarks)
  double centre_lon = 122.3, centre_lat = 36.4;  // the Yellow Sea
};
void run_synth(const SynthOptions& o);

// --kind roms-native (synth_roms.cpp): a ROMS history file as ROMS writes it (rotated, gently
// curved rho grid over the Yellow and Bohai Seas; Vtransform 2 / Vstretching 4 s-levels with
// their Cs_r and Cs_w; h from the seabed raster, mask_rho, pm, pn, angle, zeta; temp and salt
// on rho points, u on u points) whose fields are these analytic functions of position, depth
// below the surface at rest (m) and time step.
void write_roms_native(const SynthOptions& o);
double roms_native_temperature(double lon, double lat, double depth, std::size_t step);
double roms_native_salinity(double lon, double lat, double depth, std::size_t step);
double roms_native_zeta(double lon, double lat, std::size_t step);

}  // namespace ocast
