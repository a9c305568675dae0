// SPDX-License-Identifier: MIT
// ocast-stats's work: a variable's distribution and the nonlinear factor L (ocast/stats_document.hpp).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "ocast/cf.hpp"
#include "ocast/stats_document.hpp"

namespace ocast {

struct StatsOptions {
  std::string input, out;
  ReadRequest read;
  std::optional<std::string> time;  // --time selection (ocast/cf_time.hpp): the steps' values are pooled
  int bins = 64;
};
json run_stats(const StatsOptions& o);

// One streaming pass with Terriberry's updates of the central moments (never raw moments).
Summary summarize(const std::vector<double>& values);
// Weighted population moments (weights: cell volumes), two passes in double.
Summary summarize_weighted(const std::vector<double>& values, const std::vector<double>& weights);
// Weighted percentiles: each value sits at the middle of its share of the total weight, and
// percentiles interpolate linearly between those positions (held beyond the first and last).
class WeightedPercentiles {
 public:
  WeightedPercentiles(const std::vector<double>& values, const std::vector<double>& weights);
  double operator()(double p) const;  // p in [0, 100]

 private:
  std::vector<double> value_, position_;
};
// Linear-interpolated percentile (p in [0, 100]) of sorted values.
double percentile_sorted(const std::vector<double>& sorted, double p);

}  // namespace ocast
