// SPDX-License-Identifier: MIT
// ocast-stats: distribution statistics and the nonlinear color-mapping factor (ocast/stats_document.hpp).
#include "ocast/stats.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "ocast/colour_mapping.hpp"
#include "ocast/descriptor.hpp"
#include "ocast/error.hpp"
#include "ocast/native_grid.hpp"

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

Summary summarize_weighted(const std::vector<double>& values, const std::vector<double>& weights) {
  // Two passes in double: the weighted mean, then the weighted central moments.
  Summary s;
  double W = 0, sum = 0;
  s.min = INFINITY;
  s.max = -INFINITY;
  for (std::size_t i = 0; i < values.size(); ++i) {
    W += weights[i];
    sum += weights[i] * values[i];
    s.min = std::min(s.min, values[i]);
    s.max = std::max(s.max, values[i]);
  }
  s.count = values.size();
  if (!(W > 0)) return s;
  s.mean = sum / W;
  double m2 = 0, m3 = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double d = values[i] - s.mean;
    m2 += weights[i] * d * d;
    m3 += weights[i] * d * d * d;
  }
  m2 /= W;
  m3 /= W;
  s.variance = m2;
  s.std = std::sqrt(m2);
  s.skewness = m2 > 0 ? m3 / std::pow(m2, 1.5) : 0;
  return s;
}

WeightedPercentiles::WeightedPercentiles(const std::vector<double>& values, const std::vector<double>& weights) {
  std::vector<std::size_t> order(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  double W = 0;
  for (double x : weights) W += x;
  double before = 0;
  for (std::size_t i : order) {
    value_.push_back(values[i]);
    position_.push_back((before + weights[i] / 2) / W);
    before += weights[i];
  }
}

double WeightedPercentiles::operator()(double p) const {
  if (value_.empty()) return NAN;
  const double q = p / 100;
  if (q <= position_.front()) return value_.front();
  if (q >= position_.back()) return value_.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(position_.begin(), position_.end(), q) - position_.begin());
  const std::size_t lo = hi - 1;
  const double t = position_[hi] > position_[lo] ? (q - position_[lo]) / (position_[hi] - position_[lo]) : 0;
  return value_[lo] + t * (value_[hi] - value_[lo]);
}

json run_stats(const StatsOptions& o) {
  if (o.bins < 1 || o.bins > 100000) throw Error(Exit::usage, "--bins must lie in 1..100000");
  const std::optional<TimeAxis> axis = read_time_axis(o.input, o.read.variable, o.read.memory_limit);
  const TimeSelection sel = parse_time_selection(o.time.value_or(std::to_string(o.read.time)));
  std::vector<std::size_t> steps{0};
  if (axis) steps = select_steps(sel, *axis, o.input + ": variable '" + o.read.variable + "'");
  else if (!(sel.kind == TimeSelection::Kind::all || (sel.kind == TimeSelection::Kind::index && sel.first == 0)))
    throw Error(Exit::selection, o.input + ": variable '" + o.read.variable + "': --time " + sel.text + " given but the variable has no time axis");
  // The valid values of every selected step, pooled (one step's field in memory at a time); on
  // a curvilinear grid the native cells with their volumes.
  const bool native = is_curvilinear(o.input, o.read.variable);
  std::vector<double> v, w;
  std::string weighting;
  Field f;
  std::size_t cells = 0;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    ReadRequest r = o.read;
    r.time = axis ? axis->steps[steps[n]].index : 0;
    if (native) {
      NativeCells c = read_native_cells(o.input, r);
      cells += c.cells;
      v.insert(v.end(), c.values.begin(), c.values.end());
      w.insert(w.end(), c.weights.begin(), c.weights.end());
      weighting = c.weighting;
      if (n == 0) f = std::move(c.field);
      if (steps.size() > 1) std::cerr << "ocast-stats: read step " << n + 1 << " of " << steps.size() << "\n";
      continue;
    }
    Field step = read_field(o.input, r);
    if (n == 0) {
      const std::size_t limit = o.read.memory_limit ? o.read.memory_limit : default_memory_limit();
      check_memory(2.0 * static_cast<double>(step.values.size()) * static_cast<double>(steps.size()) * sizeof(double), limit,
                   o.input + ": variable '" + step.variable + "': values of " + std::to_string(steps.size()) + " steps");
      v.reserve(step.values.size() * steps.size());
    }
    cells += step.values.size();
    for (double x : step.values)
      if (!std::isnan(x)) v.push_back(x);
    if (steps.size() > 1) std::cerr << "ocast-stats: read step " << n + 1 << " of " << steps.size() << "\n";
    if (n == 0) {
      std::vector<double>().swap(step.values);
      f = std::move(step);
    }
  }
  if (v.empty())
    throw Error(Exit::selection, o.input + ": variable '" + f.variable + "': every value in region " + f.region.str() +
                                     " is missing");
  StatsDocument doc;
  Summary s;
  if (native) {
    s = summarize_weighted(v, w);
    WeightedPercentiles wp(v, w);
    s.median = wp(50);
    for (double p : {1.0, 5.0, 10.0, 25.0, 50.0, 75.0, 90.0, 95.0, 99.0}) doc.percentiles.emplace_back(p, wp(p));
    doc.weighting = weighting + "; the histogram counts native cells";
  } else {
    s = summarize(v);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    s.median = percentile_sorted(sorted, 50);
    for (double p : {1.0, 5.0, 10.0, 25.0, 50.0, 75.0, 90.0, 95.0, 99.0}) doc.percentiles.emplace_back(p, percentile_sorted(sorted, p));
  }
  doc.histogram.assign(static_cast<std::size_t>(o.bins), 0);
  const double range = s.max - s.min;
  for (double x : v) {
    auto b = range > 0 ? static_cast<std::size_t>((x - s.min) / range * o.bins) : 0;
    ++doc.histogram[std::min(b, doc.histogram.size() - 1)];
  }
  doc.normalized_median = range > 0 ? (s.median - s.min) / range : 0.5;
  doc.L = choose_nonlinear_factor(s.skewness);
  doc.source = source_json(o.input);
  doc.source["time_index"] = f.time;
  if (axis) {
    json idx = json::array();
    for (std::size_t p : steps) idx.push_back(axis->steps[p].index);
    doc.source["time_steps"] = idx;
    if (!axis->steps[steps.front()].iso.empty())
      doc.source["time_iso"] = {axis->steps[steps.front()].iso, axis->steps[steps.back()].iso};
  }
  doc.name = f.variable;
  doc.units = f.units;
  doc.long_name = f.long_name;
  doc.region = f.region;
  doc.depths_m = f.depths;
  doc.summary = s;
  doc.missing = cells - v.size();
  const json d = stats_document(doc);
  validate_document(d, o.out, "ocast-stats");
  write_text_atomic(o.out, dump_json(d));
  std::cerr << "ocast-stats: wrote " << o.out << " (n=" << s.count << ", mean " << s.mean << ", skewness "
            << s.skewness << ", L " << doc.L << ")\n";
  return d;
}

}  // namespace ocast
