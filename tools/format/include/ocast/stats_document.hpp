// SPDX-License-Identifier: MIT
// The statistics artifact (ocast-stats's output, kind "ocast-stats"): a variable's distribution
// (moments, percentiles, histogram) and the nonlinear factor L chosen from its skewness. Written
// by ocast-stats; its colour range and L are read by the scene loader.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "ocast/document.hpp"
#include "ocast/region.hpp"

namespace ocast {

// Moments and order statistics of a sample, in double.
struct Summary {
  std::size_t count = 0;
  double min = 0, max = 0, mean = 0, variance = 0, std = 0, skewness = 0, median = 0;
};

struct StatsDocument {
  json source;  // {file, sha256, time_index}
  std::string name, units, long_name;
  Region region;
  std::vector<double> depths_m;
  Summary summary;
  std::size_t missing = 0;
  std::vector<std::pair<double, double>> percentiles;  // (p, value)
  std::vector<std::size_t> histogram;                  // equal bins over [min, max]
  double L = 1, normalized_median = 0.5;
  std::string weighting;  // empty: every cell counts once; else how cells were weighted
};
json stats_document(const StatsDocument& s);

// What the renderers take from a statistics document: the colour-mapping range and L.
struct ColourStats { double min = 0, max = 1, L = 1; };
ColourStats read_colour_stats(const json& stats);

}  // namespace ocast
