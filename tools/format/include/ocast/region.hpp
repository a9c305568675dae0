// SPDX-License-Identifier: MIT
// Geographic regions W,S,E,N and the selection of grid cells whose centres lie inside them.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace ocast {

// A region in degrees. west > east means the region crosses the antimeridian.
// Longitudes may use any convention; membership is decided modulo 360.
struct Region {
  double west = -180, south = -90, east = 180, north = 90;

  // Parses "W,S,E,N". Throws Error(usage) naming the text on malformed input.
  static Region parse(const std::string& text);
  // Eastward extent in degrees, in (0, 360] (a full circle when |E - W| >= 360).
  double width() const;
  // The east edge continuous from the west edge: west + width() (may exceed 180).
  double east_unwrapped() const { return west + width(); }
  // Eastward distance from the west edge to lon, in [0, 360).
  double offset(double lon) const;
  bool contains_lon(double lon) const;
  bool contains_lat(double lat) const;
  std::string str() const;
};

// A regular axis of cell centres: value(i) = first + i * step, i in [0, count). The one axis
// type of the tools, the scene model and the renderers.
struct RegularAxis {
  double first = 0, step = 0;
  std::size_t count = 0;
  // The coordinate at (fractional) index i.
  double value(double i) const { return first + i * step; }
  // The (fractional) index of coordinate x.
  double index(double x) const { return (x - first) / step; }
  // The last cell centre.
  double last() const { return value(static_cast<double>(count) - 1); }
  int size() const { return static_cast<int>(count); }
};

// Selected source indices in output order plus the regular axis they form.
struct AxisPick {
  std::vector<std::size_t> source;
  RegularAxis axis;             // end points (exact centres) or least squares (rounded ones)
  double max_deviation = 0;     // largest |centre - axis.value(i)| over the picked centres
};

// Longitudes whose centres lie in the region, ordered west to east starting at the
// region's west edge; duplicates modulo 360 are dropped. Output longitudes are
// continuous (they may pass 180) and the first is normalized to [-180, 180).
// Throws Error(selection) when empty and Error(variable) when a picked centre departs from
// the fitted axis by more than 1e-6 of the step plus twice `resolution`, the precision the
// centres were stored with (0: exact, e.g. double; float32_resolution() for float32 axes).
// `what` names the file and axis in messages.
AxisPick pick_longitudes(const std::vector<double>& centres, const Region& region,
                         const std::string& what, double resolution = 0);
// Latitudes in [south, north], ordered north to south (step < 0).
AxisPick pick_latitudes(const std::vector<double>& centres, const Region& region,
                        const std::string& what, double resolution = 0);
// One float32 unit in the last place at the largest magnitude of values: the resolution of a
// coordinate axis stored as float32.
double float32_resolution(const std::vector<double>& values);

// Checks that values are finite and strictly monotonic; throws Error(variable) naming what.
void require_monotonic(const std::vector<double>& values, const std::string& what);

}  // namespace ocast
