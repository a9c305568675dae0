// SPDX-License-Identifier: MIT
// ocast-stats: distribution statistics and the nonlinear color-mapping factor L.
#include "ocast/cli.hpp"
#include "ocast/stats.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Statistics (moments, skewness, percentiles, histogram) and the nonlinear factor L of a variable",
               "ocast-stats"};
  ocast::StatsOptions o;
  std::optional<double> depth_max;
  std::optional<ocast::Region> region;
  app.add_option("INPUT", o.input, "NetCDF file (CF conventions; on a ROMS curvilinear grid the native cells are volume-weighted)")->required();
  app.add_option("--var", o.read.variable, "Variable name or standard_name")->required();
  app.add_option("--out", o.out, "Output JSON")->required();
  ocast::add_region(app, region, "Region (default: all)");
  app.add_option("--depth-max", depth_max, "Keep layers at or above this depth (m)")->check(CLI::NonNegativeNumber);
  app.add_option("--time", o.time, "Time step(s), pooled: index I, inclusive range I:J, all, or an ISO 8601 date; default 0");
  app.add_option("--bins", o.bins, "Histogram bins (default 64)")->check(CLI::Range(1, 100000));
  ocast::add_levels(app, o.read.levels);
  ocast::add_memory_limit(app, o.read.memory_limit);
  return ocast::cli_main(app, argc, argv, [&] {
    o.read.region = region;
    o.read.depth_max = depth_max;
    ocast::run_stats(o);
  });
}
