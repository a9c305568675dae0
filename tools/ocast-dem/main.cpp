// SPDX-License-Identifier: MIT
// ocast-dem: crops and resamples any GDAL elevation raster into an rgb24 PNG.
#include "ocast/cli.hpp"
#include "ocast/dem.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Crop, area-average and encode a GDAL elevation raster (GEBCO, ETOPO, GeoTIFF) as an rgb24 PNG",
               "ocast-dem"};
  ocast::DemOptions o;
  std::optional<ocast::Region> region;
  app.add_option("INPUT", o.input, "Any raster GDAL reads, in geographic lon/lat, or a ROMS file (its h on the curvilinear grid)")->required();
  ocast::add_region(app, region, "Region W,S,E,N (W > E crosses the antimeridian)")->required();
  app.add_option("--out", o.out, "Output PNG; the descriptor is written to OUT.json")->required();
  app.add_option("--max-size", o.max_size,
                 "Longest side in pixels (default 2048: a 1280x720 frame at 1.6 texels per pixel; the tool never "
                 "upsamples)")
      ->check(CLI::Range(2, 16384));
  app.add_option("--var", o.variable, "Subdataset (variable) to read from a multi-variable file; on a ROMS file, its seabed depth (default h)");
  ocast::add_grid_resolution(app, o.resolution);
  ocast::add_memory_limit(app, o.memory_limit);
  return ocast::cli_main(app, argc, argv, [&] {
    o.region = *region;
    ocast::run_dem(o);
  });
}
