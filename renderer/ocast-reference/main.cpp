// SPDX-License-Identifier: MIT
// ocast-reference: the CPU accuracy oracle for ocast-render (see reference.hpp).
#include <iostream>
#include <thread>

#include "cli_options.hpp"
#include "legend.hpp"
#include "ocast/document.hpp"
#include "ocast/error.hpp"
#include "reference.hpp"
#include "scene_geometry.hpp"

int main(int argc, char** argv) {
  using namespace ocast;
  using namespace ocast::render;
  CLI::App app{"Reference image of an OceanCast scene: double precision CPU ray integration, volume over the background "
               "(compare with ocast-render --terrain off --globe off)",
               "ocast-reference"};
  RenderOptions o;
  CliText text;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  app.add_option("SCENE", o.scene, "Scene manifest")->required();
  app.add_option("--out", o.out, "Output PNG")->required();
  add_view_options(app, o, text);
  add_method_options(app, o, text, false);
  app.add_option("--threads", threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 256));
  app.add_option("--time", o.time, "Time step: index or ISO 8601 date (default: the first packed step)");
  int substeps = 0;
  app.add_option("--substeps", substeps,
                 "Sub-steps per local layer interval and per cell (default 16 for a transfer function of one opacity, 64 where it has "
                 "edges: a step in opacity needs the finer ones to converge)")
      ->check(CLI::Range(1, 4096));
  return ocast::cli_main(app, argc, argv, [&] {
    finish_view_options(app, o, text);
    Scene scene = load_scene(o.scene);
    const std::vector<std::size_t> steps = select_scene_steps(scene, o.time);
    if (steps.size() != 1) throw Error(Exit::usage, "--time " + o.time + ": the reference draws one step");
    load_time_step(scene, steps.front());
    Reference ref(scene, o);
    if (substeps > 0) ref.set_substeps(substeps);
    Camera cam;
    if (o.camera) cam = *o.camera;
    else cam = default_camera(scene);
    ReferenceStats st;
    LegendInfo legend = legend_info(ref.variable(), o, ref.nonlinear_L(), "reference: CPU double, 1/16 cell and layer sub-steps");
    if (!scene_date(scene).empty()) legend.title += ", " + scene_date(scene);
    const Image img = compose_figure(ref.render(cam, scene_width(o, o.width), o.height, threads, st), o, legend, scale_note(scene, o, scene_date(scene)));
    if (!o.stats_json.empty()) write_reference_stats(o.stats_json, st, threads);
    write_png_rgba(o.out, img);
    std::cerr << "ocast-reference: wrote " << o.out << " (" << o.width << "x" << o.height << ", " << st.seconds << " s, "
              << threads << " threads)\n";
  });
}
