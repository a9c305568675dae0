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
// axis of `variable`, or of the only vertical axis in the file when variable is empty.
std::vector<double> read_layer_depths(const std::string& file, const std::string& variable);

}  // namespace ocast
