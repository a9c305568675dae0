// SPDX-License-Identifier: MIT
// CF-convention reading of gridded ocean variables through netCDF-C.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ocast/cf_time.hpp"
#include "ocast/memory.hpp"
#include "ocast/region.hpp"

namespace ocast {

// How raw (packed) values become physical values, following CF section 2.5 / 8.1:
// _FillValue, missing_value and valid_min/valid_max/valid_range are compared in the
// packed domain (unless valid_* are typed like scale_factor, which CF defines as
// unpacked), then scale_factor and add_offset apply. NaN and Inf are missing.
struct Unpacker {
  std::optional<double> fill;
  std::vector<double> missing;
  std::optional<double> valid_min, valid_max;
  bool valid_unpacked = false;  // valid_* given in the unpacked domain
  double scale = 1.0, offset = 0.0;

  // Returns the physical value, or NaN when raw is missing.
  double unpack(double raw) const;
};

// Reads the unpacking attributes of variable varid (netCDF ids); `what` names it in errors.
Unpacker read_unpacker(int ncid, int varid, const std::string& what);

struct ReadRequest {
  std::string variable;              // name or standard_name
  std::optional<Region> region;      // default: the whole horizontal grid
  std::optional<double> depth_max;   // metres; layers deeper than this are dropped
  std::size_t time = 0;              // index along the T axis, if any
  std::size_t memory_limit = 0;      // bytes; 0 = default_memory_limit()
  // Curvilinear (ROMS) grids only (ocast/native_grid.hpp): the regular grid's spacing in degrees
  // (default: the median native spacing) and depth levels in metres (default: the s-levels'
  // depths in the deepest column); estimate_error also resamples at the cells' corners.
  std::optional<double> resolution;
  std::vector<double> levels;
  bool estimate_error = false;
};

// How a field on a curvilinear grid was resampled onto the regular one (ocast/native_grid.hpp).
struct Resampling {
  std::string lon_variable, lat_variable, mask_variable, depth_variable, zeta_variable;  // "" when absent
  std::string vertical;              // CF standard_name of the vertical coordinate, "depth" or "none"
  std::size_t native_nx = 0, native_ny = 0, native_nz = 0;
  double resolution_deg = 0;
  std::string resolution_rule, levels_rule;
  bool error_estimated = false;      // the next four are set
  double error_max = 0, error_p99 = 0, error_rms = 0;
  std::size_t error_samples = 0;
};

// One variable on the selected regular grid. Row 0 is the northernmost latitude,
// column 0 the westernmost longitude, layer 0 the shallowest depth.
// How a stored coordinate axis fits the regular axis made of it.
struct AxisFit {
  std::string stored_type;   // "double", "float", ...
  double max_deviation = 0;  // largest |stored centre - fitted centre| (degrees)
};

struct Field {
  std::string file, variable, units, long_name, standard_name;
  Region region;                 // the region asked for (or the data's extent)
  RegularAxis lon, lat;          // lat.step < 0; float32 axes fitted by least squares in double
  AxisFit lon_fit, lat_fit;
  std::vector<double> depths;    // metres, positive down, increasing
  std::size_t time = 0;
  std::vector<double> values;    // NaN = missing; index (k * lat.count + j) * lon.count + i
  std::optional<Resampling> resampling;  // set when read from a curvilinear grid
  std::size_t nx() const { return lon.count; }
  std::size_t ny() const { return lat.count; }
  std::size_t nz() const { return depths.size(); }
  double at(std::size_t k, std::size_t j, std::size_t i) const { return values[(k * ny() + j) * nx() + i]; }
};

Field read_field(const std::string& file, const ReadRequest& request);

// The time axis of `variable` decoded by its CF units and calendar (steps without units carry
// no ISO date), or nullopt when the variable has no time axis. Error(variable) for units or a
// calendar CF does not define.
std::optional<TimeAxis> read_time_axis(const std::string& file, const std::string& variable, std::size_t memory_limit = 0);

// Depths (metres, positive down, as stored order-normalized to increasing) of the vertical
// axis of `variable`, or of the only vertical axis in the file when variable is empty. On a
// curvilinear grid: the levels read_field resamples onto (`levels`, else its default).
std::vector<double> read_layer_depths(const std::string& file, const std::string& variable,
                                      const std::vector<double>& levels = {});

}  // namespace ocast
