// SPDX-License-Identifier: MIT
#include "ocast/region.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "ocast/error.hpp"

namespace ocast {
namespace {
constexpr double kEps = 1e-9;

double normalize180(double lon) {
  double x = std::fmod(lon + 180.0, 360.0);
  if (x < 0) x += 360.0;
  return x - 180.0;
}

// The regular axis formed by values (already in output order) and the largest deviation of a
// value from it. Exactly stored centres (resolution 0) define it by their end points, as ever;
// rounded ones (float32: `resolution` is one unit in the last place) by a least-squares fit in
// double, which no single rounded value decides. Throws Error(variable) when a deviation exceeds
// 1e-6 of the step plus twice the resolution.
AxisPick regular(const std::vector<double>& values, double fallback_step, double resolution, const std::string& what) {
  AxisPick p;
  RegularAxis& a = p.axis;
  a.count = values.size();
  a.first = values.front();
  a.step = fallback_step;
  const std::size_t n = values.size();
  if (n > 1 && resolution == 0) {
    a.step = (values.back() - values.front()) / static_cast<double>(n - 1);
  } else if (n > 1) {
    const double mi = (static_cast<double>(n) - 1) / 2;
    double mv = 0;
    for (double v : values) mv += v;
    mv /= static_cast<double>(n);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double di = static_cast<double>(i) - mi;
      sxy += di * (values[i] - mv);
      sxx += di * di;
    }
    a.step = sxy / sxx;
    a.first = mv - a.step * mi;
  }
  const double tolerance = 1e-6 * std::fabs(a.step) + kEps + 2 * resolution;
  for (std::size_t i = 0; i < n; ++i) {
    const double err = std::fabs(values[i] - a.value(i));
    p.max_deviation = std::max(p.max_deviation, err);
    if (err > tolerance)
      throw Error(Exit::variable, what + ": cell centres are not evenly spaced (value " + num(values[i]) +
                                      " at index " + std::to_string(i) + ", expected " + num(a.value(i)) +
                                      " within " + num(tolerance) + "); a regular grid is required");
  }
  return p;
}

double mean_spacing(const std::vector<double>& c) {
  return c.size() > 1 ? std::fabs(c.back() - c.front()) / static_cast<double>(c.size() - 1) : 0.0;
}
}  // namespace

Region Region::parse(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      double x = std::stod(item, &used);
      while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
      if (used != item.size() || !std::isfinite(x)) throw std::invalid_argument(item);
      v.push_back(x);
    } catch (const std::exception&) {
      throw Error(Exit::usage, "--region '" + text + "': '" + item + "' is not a number (expected W,S,E,N in degrees)");
    }
  }
  if (v.size() != 4) throw Error(Exit::usage, "--region '" + text + "': expected 4 numbers W,S,E,N");
  Region r{v[0], v[1], v[2], v[3]};
  if (r.south < -90 || r.north > 90 || r.south > r.north)
    throw Error(Exit::usage, "--region '" + text + "': need -90 <= S <= N <= 90");
  if (r.west < -360 || r.west > 360 || r.east < -360 || r.east > 360)
    throw Error(Exit::usage, "--region '" + text + "': longitudes must lie in [-360, 360]");
  return r;
}

double Region::width() const {
  double w = east - west;
  if (w >= 360.0 - kEps) return 360.0;
  if (w < 0) w += 360.0;  // crosses the antimeridian
  return w;
}

double Region::offset(double lon) const {
  double d = std::fmod(lon - west, 360.0);
  if (d < 0) d += 360.0;
  if (d >= 360.0 - kEps) d = 0.0;  // lon == west modulo 360, up to rounding
  return d;
}

bool Region::contains_lon(double lon) const {
  return width() >= 360.0 || offset(lon) <= width() + kEps;
}

bool Region::contains_lat(double lat) const { return lat >= south - kEps && lat <= north + kEps; }

std::string Region::str() const { return num(west) + "," + num(south) + "," + num(east) + "," + num(north); }

void require_monotonic(const std::vector<double>& v, const std::string& what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw Error(Exit::variable, what + ": value at index " + std::to_string(i) + " is not finite");
  if (v.size() < 2) return;
  bool up = v[1] > v[0];
  for (std::size_t i = 1; i < v.size(); ++i) {
    bool ok = up ? v[i] > v[i - 1] : v[i] < v[i - 1];
    if (!ok)
      throw Error(Exit::variable, what + ": axis is not strictly monotonic (value " + num(v[i]) + " at index " +
                                      std::to_string(i) + " after " + num(v[i - 1]) + ")");
  }
}

AxisPick pick_longitudes(const std::vector<double>& c, const Region& region, const std::string& what, double resolution) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (region.contains_lon(c[i])) idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return region.offset(c[a]) < region.offset(c[b]); });
  AxisPick p;
  std::vector<double> out;
  // The same meridian twice (a cyclic column): centres closer than a thousandth of the step (a
  // float32 axis's repeated column differs from the first by its rounding, e.g. 7.6e-6 degrees).
  const double same = std::max(1e-7, 1e-3 * mean_spacing(c));
  for (std::size_t i : idx) {
    double d = region.offset(c[i]);
    if (!out.empty() && std::fabs(region.west + d - out.back()) < same) continue;
    p.source.push_back(i);
    out.push_back(region.west + d);
  }
  if (out.empty())
    throw Error(Exit::selection, what + ": region " + region.str() + " contains no longitude cell centre (axis " +
                                     num(c.front()) + " .. " + num(c.back()) + ")");
  double shift = normalize180(out.front()) - out.front();
  for (double& x : out) x += shift;
  AxisPick fit = regular(out, mean_spacing(c), resolution, what);
  fit.source = std::move(p.source);
  return fit;
}

AxisPick pick_latitudes(const std::vector<double>& c, const Region& region, const std::string& what, double resolution) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (region.contains_lat(c[i])) idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return c[a] > c[b]; });
  if (idx.empty())
    throw Error(Exit::selection, what + ": region " + region.str() + " contains no latitude cell centre (axis " +
                                     num(c.front()) + " .. " + num(c.back()) + ")");
  std::vector<double> out;
  for (std::size_t i : idx) out.push_back(c[i]);
  AxisPick fit = regular(out, -mean_spacing(c), resolution, what);
  fit.source = idx;
  return fit;
}

double float32_resolution(const std::vector<double>& values) {
  double m = 0;
  for (double v : values) m = std::max(m, std::fabs(v));
  return m > 0 ? std::ldexp(1.0, std::ilogb(m) - 23) : 0.0;
}

}  // namespace ocast
