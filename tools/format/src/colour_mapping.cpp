// SPDX-License-Identifier: MIT
#include "ocast/colour_mapping.hpp"

#include <algorithm>
#include <cmath>

#include "ocast/document.hpp"
#include "ocast/error.hpp"

namespace ocast {

double nonlinear_map(double v, double L) {
  const double lnL = std::log(L);
  if (std::fabs(lnL) < 1e-12) return v;
  return std::expm1(v * lnL) / std::expm1(lnL);
}

double inverse_nonlinear_map(double p, double L) {
  if (std::fabs(std::log(L)) < 1e-6) return p;
  return std::log1p(p * (L - 1)) / std::log(L);
}

double choose_nonlinear_factor(double skewness) {
  // L = 1 + c|s| for s < 0 and its reciprocal for s > 0, with c = 1.7 the least-squares fit
  // through the paper's choices (s = -1.64 -> L = 4, s = -3.0 -> L = 6); capped at 32.
  // Continuous in s, exactly 1 at s = 0, and on the side the paper's sign rule asks for.
  constexpr double c = 1.7, cap = 32.0;
  const double L = std::min(cap, 1.0 + c * std::fabs(skewness));
  return skewness < 0 ? L : 1.0 / L;
}

std::vector<Interval> default_transfer_function() { return {{0.0, 1.0, 0.02}}; }

double opacity_at(const std::vector<Interval>& intervals, double v) {
  double a = 0;
  for (const Interval& iv : intervals)
    if (v >= iv.from && v <= iv.to) a = iv.alpha;
  return a;
}

// Constant between interval bounds, so its values at a, at b and on both sides of each bound
// between them are all the values it takes.
std::array<double, 2> opacity_bounds(const std::vector<Interval>& intervals, double a, double b) {
  std::vector<double> at{a, b};
  for (const Interval& i : intervals)
    for (double e : {i.from, i.to})
      for (double v : {e - 1e-9, e, e + 1e-9})
        if (v > a && v < b) at.push_back(v);
  std::array<double, 2> out{INFINITY, -INFINITY};
  for (double v : at) {
    const double o = opacity_at(intervals, v);
    out = {std::min(out[0], o), std::max(out[1], o)};
  }
  return out;
}

ColourRange checked_range(double min, double max, const std::string& what) {
  if (!std::isfinite(min) || !std::isfinite(max) || !(min < max))
    throw Error(Exit::usage, what + ": MIN " + json(min).dump() + " must be below MAX " + json(max).dump());
  return {min, max};
}

TransferFunction transfer_function_from_json(const json& doc, const std::string& file) {
  TransferFunction tf;
  if (doc.contains("range")) {
    const double lo = doc["range"][0].get<double>(), hi = doc["range"][1].get<double>();
    if (!(lo < hi)) throw Error(Exit::descriptor, file + ": range: MIN " + json(lo).dump() + " must be below MAX " + json(hi).dump());
    tf.range = ColourRange{lo, hi};
  }
  const json list = doc.value("intervals", json::array());
  for (std::size_t i = 0; i < list.size(); ++i) {
    Interval iv{list[i].at("from").get<double>(), list[i].at("to").get<double>(), list[i].at("alpha").get<double>()};
    if (iv.from > iv.to) throw Error(Exit::descriptor, file + ": intervals[" + std::to_string(i) + "]: from > to");
    tf.intervals.push_back(iv);
  }
  return tf;
}

TransferFunction read_transfer_function(const std::string& file) {
  const json doc = read_json_file(file);
  validate_document(doc, file, "ocast-tf");
  return transfer_function_from_json(doc, file);
}

double opacity_reference_length(double exaggeration, double depth_max_m) { return exaggeration * depth_max_m / 100.0; }

}  // namespace ocast
