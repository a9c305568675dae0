// SPDX-License-Identifier: MIT
// ocast-stats: distribution statistics and the nonlinear color-mapping factor.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "ocast/error.hpp"
#include "ocast/tools.hpp"

namespace ocast {

Summary summarize(const std::vector<double>& values) {
  // Terriberry (2007) / Pebay (2008) one-pass updates of the central moments M2, M3.
  Summary s;
  double n = 0, mean = 0, m2 = 0, m3 = 0;
  s.min = INFINITY;
  s.max = -INFINITY;
  for (double x : values) {
    const double n1 = n;
    n += 1;
    const double delta = x - mean;
    const double delta_n = delta / n;
    const double term1 = delta * delta_n * n1;
    mean += delta_n;
    m3 += term1 * delta_n * (n - 2) - 3 * delta_n * m2;
    m2 += term1;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.count = values.size();
  s.mean = mean;
  s.variance = n > 0 ? m2 / n : 0;
  s.std = std::sqrt(s.variance);
  s.skewness = m2 > 0 ? std::sqrt(n) * m3 / std::pow(m2, 1.5) : 0;
  return s;
}

double percentile_sorted(const std::vector<double>& v, double p) {
  if (v.empty()) return NAN;
  const double h = (static_cast<double>(v.size()) - 1) * p / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double nonlinear_map(double v, double L) {
  if (std::fabs(L - 1.0) < 1e-12) return v;
  const double u = std::log(L);
  return std::expm1(u * v) / std::expm1(u);
}

double choose_nonlinear_factor(double skewness) {
  // L = 1 + c|s| for s < 0 and its reciprocal for s > 0, with c = 1.7 the least-squares fit
  // through the paper's choices (s = -1.64 -> L = 4, s = -3.0 -> L = 6); capped at 32.
  // Continuous in s, exactly 1 at s = 0, and on the side the paper's sign rule asks for.
  constexpr double c = 1.7, cap = 32.0;
  const double L = std::min(cap, 1.0 + c * std::fabs(skewness));
  return skewness < 0 ? L : 1.0 / L;
}

json run_stats(const StatsOptions& o) {
  if (o.bins < 1 || o.bins > 100000) throw Error(Exit::usage, "--bins must lie in 1..100000");
  Field f = read_field(o.input, o.read);
  std::vector<double> v;
  v.reserve(f.values.size());
  for (double x : f.values)
    if (!std::isnan(x)) v.push_back(x);
  if (v.empty())
    throw Error(Exit::selection, o.input + ": variable '" + f.variable + "': every value in region " + f.region.str() +
                                     " is missing");
  Summary s = summarize(v);
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  s.median = percentile_sorted(sorted, 50);
  json pct = json::array();
  for (double p : {1.0, 5.0, 10.0, 25.0, 50.0, 75.0, 90.0, 95.0, 99.0})
    pct.push_back({{"p", p}, {"value", percentile_sorted(sorted, p)}});
  std::vector<std::size_t> counts(static_cast<std::size_t>(o.bins), 0);
  const double range = s.max - s.min;
  for (double x : v) {
    auto b = range > 0 ? static_cast<std::size_t>((x - s.min) / range * o.bins) : 0;
    ++counts[std::min(b, counts.size() - 1)];
  }
  const double m = range > 0 ? (s.median - s.min) / range : 0.5;
  const double L = choose_nonlinear_factor(s.skewness);
  json d = {
      {"kind", "ocast-stats"},
      {"format_version", kFormatVersion},
      {"tool", tool_json("ocast-stats")},
      {"source", source_json(o.input)},
      {"variable", {{"name", f.variable}, {"units", f.units}, {"long_name", f.long_name}}},
      {"region", region_json(f.region)},
      {"depths_m", f.depths},
      {"count", s.count},
      {"missing", f.values.size() - v.size()},
      {"min", s.min},
      {"max", s.max},
      {"mean", s.mean},
      {"std", s.std},
      {"variance", s.variance},
      {"skewness", s.skewness},
      {"median", s.median},
      {"percentiles", pct},
      {"histogram", {{"min", s.min}, {"max", s.max}, {"counts", counts}}},
      {"nonlinear",
       {{"L", L},
        {"normalized_median", m},
        {"rule", "L = min(32, 1 + 1.7 |skewness|) for skewness < 0, its reciprocal for skewness > 0, 1 at 0 (1.7: "
                 "least-squares fit through the paper's choices L = 4 at skewness -1.64 and L = 6 at -3.0)"}}},
      {"method", "population moments by Terriberry/Pebay one-pass updates in double; percentiles by linear "
                 "interpolation between order statistics"},
  };
  d["source"]["time_index"] = f.time;
  validate_document(d, o.out, "ocast-stats");
  AtomicFile out(o.out);
  out.write(dump_json(d));
  out.commit();
  std::cerr << "ocast-stats: wrote " << o.out << " (n=" << s.count << ", mean " << s.mean << ", skewness "
            << s.skewness << ", L " << L << ")\n";
  return d;
}

}  // namespace ocast
