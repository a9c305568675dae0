// SPDX-License-Identifier: MIT
// ocast-proxy: the coastline-clipped minimal proxy volume (CGAL) for the ray caster.
#include "ocast/cli.hpp"
#include "ocast/proxy.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Mesh the coastline-clipped minimal proxy volume of a region (closed PLY mesh plus a JSON descriptor)",
               "ocast-proxy"};
  ocast::ProxyOptions o;
  std::optional<ocast::Region> region;
  app.add_option("--land", o.land, "Land polygons: any OGR vector source (GeoJSON, TopoJSON, Shapefile, GPKG, GMT)")
      ->required();
  ocast::add_region(app, region, "Region W,S,E,N (W > E crosses the antimeridian)")->required();
  app.add_option("--out", o.out, "Output mesh: NAME.ply (binary PLY, what ocast-manifest takes) or NAME.glb (glTF 2.0 binary for Cesium, Blender, three.js); the descriptor is written to OUT.json")->required();
  app.add_option("--pack", o.pack, "ocast-pack descriptor: clip to cells with data in the top layer, bound the data");
  app.add_option("--dem", o.dem, "ocast-dem descriptor: the bottom follows the deepest seabed around each vertex");
  app.add_option("--depth-max", o.depth_max, "Deepest bottom (m; default: the pack's deepest layer, else the DEM's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--tolerance", o.tolerance, "Largest departure of a top triangle from the sphere (m; default 100)")
      ->check(CLI::PositiveNumber);
  app.add_option("--simplify", o.simplify_deg,
                 "Simplify the coast to this many degrees, keeping each polygon's topology (default: a quarter of the pack's "
                 "cell, else of the DEM's pixel, else 0; 0 keeps every vertex)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--coast-margin", o.coast_margin_deg,
                 "Pull the land back from the sea by this many degrees, so water that the DEM and the data have beyond the "
                 "coast file's coast stays in the proxy (default: one DEM pixel plus --simplify's tolerance with --dem, else 1.5 "
                 "pack cells plus it with --pack, else 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--land-side", o.land_side,
                 "Which side of open coastlines the land lies on: left (GSHHG, gmt coast -M -W, OpenStreetMap) or right")
      ->check(CLI::IsMember({"left", "right"}));
  ocast::add_memory_limit(app, o.memory_limit);
  return ocast::cli_main(app, argc, argv, [&] {
    o.region = *region;
    ocast::run_proxy(o);
  });
}
