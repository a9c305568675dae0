// SPDX-License-Identifier: MIT
// ocast-synth: deterministic synthetic inputs shaped like the paper's datasets.
#include "ocast/cli.hpp"
#include "ocast/synth.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Generate deterministic HYCOM-like, ROMS-like, GEBCO-like or land-polygon inputs that agree", "ocast-synth"};
  ocast::SynthOptions o;
  std::optional<ocast::Region> region;
  app.add_option("--kind", o.kind, "hycom | roms | gebco | land | probe (renderer test field)")
      ->required()
      ->check(CLI::IsMember({"hycom", "roms", "gebco", "land", "probe"}));
  app.add_option("--out", o.out, "Output file (NetCDF, or GeoJSON for land)")->required();
  app.add_option("--seed", o.seed, "Seed of the eddy and seamount field (default 1)");
  app.add_flag("--float-axes", o.float_axes, "hycom, roms: store lon and lat as float32, as Copernicus Marine and most regridded products do");
  ocast::add_region(app, region, "Extent of the gebco raster (default: the HYCOM region 98.8,-9,130,28)");
  return ocast::cli_main(app, argc, argv, [&] {
    o.region = region;
    ocast::run_synth(o);
  });
}
