// SPDX-License-Identifier: MIT
#include "options.hpp"

#include <cmath>
#include <sstream>

#include "ocast/error.hpp"

namespace ocast::render {
namespace {

double number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw Error(Exit::usage, what + ": '" + text + "' is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

}  // namespace

Camera parse_camera(const std::string& s) {
  const auto p = split(s, ',');
  if (p.size() != 5) throw Error(Exit::usage, "--camera " + s + ": expected LON,LAT,RANGE_KM,HEADING,PITCH");
  Camera c;
  c.lon = number(p[0], "--camera LON");
  c.lat = number(p[1], "--camera LAT");
  c.range_m = number(p[2], "--camera RANGE_KM") * 1000.0;
  c.heading = number(p[3], "--camera HEADING");
  c.pitch = number(p[4], "--camera PITCH");
  if (c.lat < -90 || c.lat > 90) throw Error(Exit::usage, "--camera LAT " + p[1] + ": outside [-90, 90]");
  if (c.range_m <= 0) throw Error(Exit::usage, "--camera RANGE_KM " + p[2] + ": must be positive");
  if (c.pitch < 0 || c.pitch >= 90) throw Error(Exit::usage, "--camera PITCH " + p[4] + ": outside [0, 90) degrees from the vertical");
  return c;
}

std::vector<Interval> parse_opacity(const std::string& s) {
  std::vector<Interval> out;
  for (const auto& item : split(s, ',')) {
    const auto colon = item.find(':');
    const auto dash = item.find('-', 1);
    if (colon == std::string::npos || dash == std::string::npos || dash > colon)
      throw Error(Exit::usage, "--opacity " + s + ": '" + item + "' is not A-B:ALPHA");
    Interval iv{number(item.substr(0, dash), "--opacity " + item + ": A"), number(item.substr(dash + 1, colon - dash - 1), "--opacity " + item + ": B"),
                number(item.substr(colon + 1), "--opacity " + item + ": ALPHA")};
    if (iv.from < 0 || iv.to > 1 || iv.from > iv.to)
      throw Error(Exit::usage, "--opacity " + item + ": the interval must lie in [0, 1] with A <= B");
    if (iv.alpha < 0 || iv.alpha > 1) throw Error(Exit::usage, "--opacity " + item + ": ALPHA outside [0, 1]");
    out.push_back(iv);
  }
  if (out.empty() || out.size() > 16) throw Error(Exit::usage, "--opacity " + s + ": give 1 to 16 intervals");
  return out;
}

std::optional<double> parse_nonlinear(const std::string& s) {
  if (s == "off") return 1.0;
  if (s == "auto") return std::nullopt;
  double L = 0;
  try {
    L = number(s, "--nonlinear");
  } catch (const Error&) {
    L = 0;
  }
  if (!(L > 0) || L > 1e6) throw Error(Exit::usage, "--nonlinear " + s + ": expected auto, off or a number L > 0");
  return L;
}

ColourRange parse_range(const std::string& s) {
  const auto p = split(s, ',');
  if (p.size() != 2) throw Error(Exit::usage, "--range " + s + ": expected MIN,MAX");
  return checked_range(number(p[0], "--range MIN"), number(p[1], "--range MAX"), "--range " + s);
}

namespace {
const char* const kLegendPlaces[] = {"bottom-left", "bottom-right", "top-left", "top-right", "outside-right", "off"};
}

LegendPlace parse_legend_place(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (s == kLegendPlaces[i]) return static_cast<LegendPlace>(i);
  throw Error(Exit::usage, "--legend " + s + ": expected bottom-left, bottom-right, top-left, top-right, outside-right or off");
}

const char* legend_place_name(LegendPlace p) { return kLegendPlaces[static_cast<int>(p)]; }

const char* sampling_name(Sampling s) {
  return s == Sampling::uniform ? "uniform" : s == Sampling::paper ? "paper" : "adaptive";
}

const char* layer_step_name(LayerStep s) {
  return s == LayerStep::paper ? "paper" : s == LayerStep::root ? "root" : "auto";
}

LayerStep layer_step_from(const std::string& name) {
  return name == "root" ? LayerStep::root : name == "paper" ? LayerStep::paper : LayerStep::automatic;
}

}  // namespace ocast::render
