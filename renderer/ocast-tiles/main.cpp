// SPDX-License-Identifier: MIT
// ocast-tiles: a scene as a 3D Tiles voxel tileset for CesiumJS, with its proxy and seabed as
// glTF tiles, for the web viewer (examples/web-viewer). See tileset.hpp.
#include <iostream>

#include "cli_options.hpp"
#include "ocast/colour_mapping.hpp"
#include "ocast/error.hpp"
#include "ocast/scene.hpp"
#include "tileset.hpp"

int main(int argc, char** argv) {
  using namespace ocast;
  using namespace ocast::render;
  CLI::App app{"A scene as a 3D Tiles 1.1 voxel tileset (3DTILES_content_voxels, glTF EXT_primitive_voxels, implicit octree) "
               "for CesiumJS, with the proxy mesh and seabed as glTF tiles and the colouring ocast-render would use",
               "ocast-tiles"};
  RenderOptions o;
  TilesOptions t;
  std::string out, camera, opacity, range, nonlinear = "auto";
  app.add_option("SCENE", o.scene, "Scene manifest")->required();
  app.add_option("--out", out, "Tileset folder to write (replaced if it is an earlier ocast-tiles folder)")->required();
  app.add_option("--var", o.var, "Variable (default: the manifest's first)");
  app.add_option("--time", o.time, "Time step: index or ISO 8601 date (default: the first packed step); one tileset per step");
  app.add_option("--levels", t.levels, "Octree levels, each halving the voxel size (default 1: one tile)")->check(CLI::Range(1, 6));
  app.add_option("--exaggeration", t.exaggeration, "Vertical exaggeration baked into the heights (default 100, as ocast-render)")
      ->check(CLI::Range(1.0, 100000.0));
  t.exaggeration = 100;
  app.add_option("--subdivide", t.subdivide, "Voxels per data cell side horizontally, so that the seabed rule follows the DEM's coast (default 1)")
      ->check(CLI::Range(1, 64));
  app.add_option("--max-heights", t.max_heights, "Most uniform height samples (default 256)")->check(CLI::Range(1, 4096));
  app.add_option("--camera", camera, "The viewer's camera: LON,LAT,RANGE_KM,HEADING,PITCH (default: ocast-render's)");
  app.add_option("--colormap", o.colormap, "auto, thermal, haline or viridis (the viewer's colouring)");
  app.add_option("--range", range, "Colour range MIN,MAX (default: the statistics' min..max)");
  app.add_option("--nonlinear", nonlinear, "auto, off or L (as ocast-render)");
  app.add_option("--opacity", opacity, "Interval transfer function \"A-B:ALPHA,...\" (default 0-1:0.02)");
  return ocast::cli_main(app, argc, argv, [&] {
    if (!camera.empty()) o.camera = parse_camera(camera);
    if (!opacity.empty()) o.opacity = parse_opacity(opacity);
    if (!range.empty()) o.range = parse_range(range);
    o.nonlinear_L = parse_nonlinear(nonlinear);
    o.exaggeration = t.exaggeration;
    t.out = out;
    Scene scene = load_scene(o.scene);
    const std::vector<std::size_t> steps = select_scene_steps(scene, o.time);
    if (steps.size() != 1) throw Error(Exit::usage, "--time " + o.time + ": one step per tileset (run once per step)");
    load_time_step(scene, steps.front());
    const std::size_t v = find_variable(scene, o.var);
    if (!scene.proxy)
      throw Error(Exit::usage, o.scene + ": the scene has no proxy mesh; ocast-tiles writes the coastline-clipped proxy beside the "
                                         "voxels (give ocast-manifest an ocast-proxy descriptor)");
    write_tileset(scene, v, o, t);
    std::cerr << "ocast-tiles: wrote " << out << " (" << scene.variables[v].name << ", " << t.levels << " level"
              << (t.levels > 1 ? "s" : "") << ")\n";
  });
}
