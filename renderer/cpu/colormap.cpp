// SPDX-License-Identifier: MIT
#include "colormap.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "ocast/error.hpp"

namespace ocast::render {
namespace {

struct Stop { double at; int r, g, b; };

// Control points from the npm package colormap 2.3.2 (MIT; `npm pack colormap`, colorScale.js):
// its "temperature" and "salinity" are cmocean's thermal and haline (Thyng et al. 2016, MIT),
// its "viridis" is matplotlib's. Interpolated linearly in RGB to 256 entries.
const std::vector<Stop> kThermal = {{0, 4, 35, 51},       {0.13, 23, 51, 122},  {0.25, 85, 59, 157},
                                    {0.38, 129, 79, 143}, {0.5, 175, 95, 130},  {0.63, 222, 112, 101},
                                    {0.75, 249, 146, 66}, {0.88, 249, 196, 65}, {1, 232, 250, 91}};
const std::vector<Stop> kHaline = {{0, 42, 24, 108},      {0.13, 33, 50, 162},  {0.25, 15, 90, 145},
                                   {0.38, 40, 118, 137},  {0.5, 59, 146, 135},  {0.63, 79, 175, 126},
                                   {0.75, 120, 203, 104}, {0.88, 193, 221, 100}, {1, 253, 239, 154}};
const std::vector<Stop> kViridis = {{0, 68, 1, 84},       {0.13, 71, 44, 122},  {0.25, 59, 81, 139},
                                    {0.38, 44, 113, 142}, {0.5, 33, 144, 141},  {0.63, 39, 173, 129},
                                    {0.75, 92, 200, 99},  {0.88, 170, 220, 50}, {1, 253, 231, 37}};

Colormap build(const std::vector<Stop>& stops) {
  Colormap c{};
  for (int i = 0; i < 256; ++i) {
    const double x = i / 255.0;
    std::size_t k = 0;
    while (k + 2 < stops.size() && x > stops[k + 1].at) ++k;
    const Stop &a = stops[k], &b = stops[k + 1];
    const double t = std::clamp((x - a.at) / (b.at - a.at), 0.0, 1.0);
    auto mix = [&](int u, int v) { return static_cast<std::uint8_t>(std::lround(u + (v - u) * t)); };
    c[i] = {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
  }
  return c;
}

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

std::vector<std::string> colormap_names() { return {"thermal", "haline", "viridis"}; }

Colormap colormap(const std::string& name) {
  if (name == "thermal") return build(kThermal);
  if (name == "haline") return build(kHaline);
  if (name == "viridis") return build(kViridis);
  throw Error(Exit::usage, "--colormap " + name + ": expected auto, thermal, haline or viridis");
}

std::string default_colormap(const std::string& name, const std::string& long_name) {
  const std::string s = lower(name + " " + long_name);
  if (s.find("temp") != std::string::npos) return "thermal";
  if (s.find("salin") != std::string::npos || s.find("salt") != std::string::npos) return "haline";
  return "viridis";
}

}  // namespace ocast::render
