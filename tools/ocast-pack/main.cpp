// SPDX-License-Identifier: MIT
// ocast-pack: packs a NetCDF variable's depth layers into one rgb24 RGBA8 PNG atlas.
#include "ocast/cli.hpp"
#include "ocast/pack.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Pack a NetCDF variable's depth layers into an rgb24 PNG atlas plus a JSON descriptor", "ocast-pack"};
  ocast::PackOptions o;
  std::optional<double> depth_max;
  std::optional<ocast::Region> region;
  app.add_option("INPUT", o.input, "NetCDF file (CF conventions; regular or ROMS curvilinear grid)")->required();
  app.add_option("--var", o.read.variable, "Variable name or standard_name")->required();
  app.add_option("--out", o.out, "Output PNG; the descriptor is written to OUT.json")->required();
  ocast::add_region(app, region, "Region; cells whose centres lie inside, edges included (default: all)");
  app.add_option("--depth-max", depth_max, "Keep layers at or above this depth (m)")->check(CLI::NonNegativeNumber);
  app.add_option("--time", o.time, "Time step(s): index I, inclusive range I:J, all, or an ISO 8601 date (nearest step); default 0");
  ocast::add_grid_resolution(app, o.read.resolution);
  ocast::add_levels(app, o.read.levels);
  ocast::add_memory_limit(app, o.read.memory_limit);
  return ocast::cli_main(app, argc, argv, [&] {
    o.read.region = region;
    o.read.depth_max = depth_max;
    ocast::run_pack(o);
  });
}
