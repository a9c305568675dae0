// SPDX-License-Identifier: MIT
// ocast-synth: deterministic synthetic inputs shaped like the paper's datasets.
#include "ocast/cli.hpp"
#include "ocast/synth.hpp"

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"Generate deterministic HYCOM-like, ROMS-like, GEBCO-like or land-polygon inputs that agree", "ocast-synth"};
  ocast::SynthOptions o;
  std::optional<ocast::Region> region;
  app.add_option("--kind", o.kind, "hycom | roms | roms-native (a ROMS history file as ROMS writes it) | gebco | land | probe (renderer test field)")
      ->required()
      ->check(CLI::IsMember({"hycom", "roms", "roms-native", "gebco", "land", "probe"}));
  app.add_option("--out", o.out, "Output file (NetCDF, or GeoJSON for land)")->required();
  app.add_option("--seed", o.seed, "Seed of the eddy and seamount field (default 1)");
  app.add_flag("--float-axes", o.float_axes, "hycom, roms: store lon and lat as float32, as Copernicus Marine and most regridded products do");
  std::string size;
  app.add_option("--size", size, "roms-native: rho points and s-levels NXxNYxNZ (default 160x140x20); hycom: points over its region and HYCOM's first NZ (2-40) levels (default 391x463x40)")->type_name("NXxNYxNZ");
  app.add_option("--steps", o.steps, "roms-native: time steps (default 2)")->check(CLI::PositiveNumber);
  app.add_option("--seabed", o.seabed, "roms-native: regular lon/lat relief sampled for h (default: Ferret's ETOPO5)");
  app.add_option("--seabed-var", o.seabed_var, "roms-native: its variable (default ROSE)");
  std::string centre;
  app.add_option("--centre", centre, "roms-native: grid centre LON,LAT (default 122.3,36.4, the Yellow Sea)")->type_name("LON,LAT");
  ocast::add_region(app, region, "Extent of the gebco raster (default: the HYCOM region 98.8,-9,130,28)");
  return ocast::cli_main(app, argc, argv, [&] {
    o.region = region;
    if (!centre.empty() && (std::sscanf(centre.c_str(), "%lf,%lf", &o.centre_lon, &o.centre_lat) != 2 || std::fabs(o.centre_lat) > 80))
      throw ocast::Error(ocast::Exit::usage, "--centre '" + centre + "': expected LON,LAT with |LAT| <= 80");
    if (!size.empty() && std::sscanf(size.c_str(), "%zux%zux%zu", &o.nx, &o.ny, &o.nz) != 3)
      throw ocast::Error(ocast::Exit::usage, "--size '" + size + "': expected NXxNYxNZ, e.g. 1000x800x30");
    o.size_given = !size.empty();
    if (o.size_given && o.kind == "hycom" && (o.nz < 2 || o.nz > 40 || o.nx < 2 || o.ny < 2))
      throw ocast::Error(ocast::Exit::usage, "--size '" + size + "': hycom takes at least 2 x 2 points and 2 to 40 levels");
    ocast::run_synth(o);
  });
}
