// SPDX-License-Identifier: MIT
// ocast-test-agree OCEAN.nc VAR GEBCO.nc LAND.geojson: checks that ocast-synth's outputs
// agree. No valid top-layer cell lies inside a land polygon; a cell has data at depth z
// exactly where the DEM's nearest pixel lies deeper than z, up to cells whose nearest DEM
// pixel (at most 0.7 arc-minute away) sees a different slope: those must stay under 1%.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ocast/cf.hpp"

using nlohmann::json;

namespace {
using Ring = std::vector<std::pair<double, double>>;
bool inside(const Ring& r, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
    if ((r[i].second > y) != (r[j].second > y) &&
        x < (r[j].first - r[i].first) * (y - r[i].second) / (r[j].second - r[i].second) + r[i].first)
      in = !in;
  return in;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: ocast-test-agree OCEAN.nc VAR GEBCO.nc LAND.geojson\n");
    return 2;
  }
  ocast::Field ocean = ocast::read_field(argv[1], ocast::ReadRequest{argv[2]});
  ocast::Field dem = ocast::read_field(argv[3], ocast::ReadRequest{"elevation"});
  std::vector<Ring> land;
  const json geojson = json::parse(std::ifstream(argv[4]));  // named: a temporary would die before the loop
  for (const json& f : geojson["features"]) {
    Ring r;
    for (const json& p : f["geometry"]["coordinates"][0]) r.emplace_back(p[0], p[1]);
    land.push_back(r);
  }
  std::size_t valid = 0, on_land = 0, slope = 0, cells = 0;
  for (std::size_t j = 0; j < ocean.ny(); ++j)
    for (std::size_t i = 0; i < ocean.nx(); ++i) {
      const double lon = ocean.lon.value(i), lat = ocean.lat.value(j);
      auto di = std::lround((lon - dem.lon.first) / dem.lon.step), dj = std::lround((lat - dem.lat.first) / dem.lat.step);
      if (di < 0 || dj < 0 || di >= static_cast<long>(dem.nx()) || dj >= static_cast<long>(dem.ny())) continue;
      const double elevation = dem.at(0, static_cast<std::size_t>(dj), static_cast<std::size_t>(di));
      bool wet_top = !std::isnan(ocean.at(0, j, i));
      if (wet_top)
        for (const Ring& r : land) on_land += inside(r, lon, lat);
      for (std::size_t k = 0; k < ocean.nz(); ++k) {
        ++cells;
        bool wet = !std::isnan(ocean.at(k, j, i));
        valid += wet;
        if (wet != (elevation < -ocean.depths[k])) ++slope;
      }
    }
  const double share = static_cast<double>(slope) / static_cast<double>(cells);
  std::printf("%s vs %s and %s: %zu cells, %zu valid; %zu valid top cells inside land polygons; "
              "%zu cells (%.3f%%) disagree with the nearest DEM pixel on wet/dry\n",
              argv[1], argv[3], argv[4], cells, valid, on_land, slope, 100 * share);
  return on_land == 0 && share < 0.01 && valid > 0 ? 0 : 1;
}
