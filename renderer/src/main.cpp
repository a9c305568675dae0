// SPDX-License-Identifier: MIT
// ocast-render: spherical adaptive ray casting of an OceanCast scene, headless (EGL) or in a window.
#include <CLI/CLI.hpp>

#include <iostream>

#include "app.hpp"
#include "ocast/error.hpp"
#include "options.hpp"

int main(int argc, char** argv) {
  using namespace ocast::render;
  CLI::App app{"Direct volume rendering of an OceanCast scene on the sphere, fused with the seabed", "ocast-render"};
  app.set_version_flag("--version", std::string("ocast-render ") + OCAST_VERSION);
  RenderOptions o;
  std::string camera, sampling = "adaptive", proxy = "minimal", interp = "seabed", nonlinear = "auto", opacity;
  std::string correction = "on", refine = "on", terrain = "on";
  app.add_option("SCENE", o.scene, "Scene manifest (ocast-manifest's output)")->required();
  app.add_option("--out", o.out, "Output PNG (headless: required; window: the screenshot file)");
  app.add_flag("--window", o.window, "Interactive GLFW window instead of headless EGL");
  app.add_option("--width", o.width, "Image width (default 1280)")->check(CLI::Range(16, 16384));
  app.add_option("--height", o.height, "Image height (default 720)")->check(CLI::Range(16, 16384));
  app.add_option("--camera", camera, "Camera target and view: LON,LAT,RANGE_KM,HEADING,PITCH (pitch from the vertical)");
  app.add_option("--var", o.var, "Variable to draw (default: the manifest's first)");
  app.add_option("--sampling", sampling, "adaptive (formula 2 clamped by the cell, default), paper (formula 2) or uniform")
      ->check(CLI::IsMember({"adaptive", "paper", "uniform"}));
  app.add_option("--sf", o.sf, "Sampling factor sf of Step = D_n / (cos a * sf) (default 4)")->check(CLI::Range(0.01, 1024.0));
  app.add_option("--step-m", o.step_m, "Uniform step along the ray, metres of the exaggerated scene (default: exaggeration x smallest layer interval / sf)")
      ->check(CLI::PositiveNumber);
  app.add_option("--proxy", proxy, "minimal (the manifest's coastline-clipped mesh, default) or shell (double spherical shell)")
      ->check(CLI::IsMember({"minimal", "shell"}));
  app.add_option("--interp", interp, "seabed (valid-renormalized bilinear + seabed rule, default) or trilinear (plain)")
      ->check(CLI::IsMember({"seabed", "trilinear"}));
  app.add_option("--colormap", o.colormap, "auto (thermal for temperature, haline for salinity, else viridis), thermal, haline, viridis")
      ->check(CLI::IsMember({"auto", "thermal", "haline", "viridis"}));
  app.add_option("--nonlinear", nonlinear, "auto (L from the manifest's statistics), off (L = 1) or a number L > 0");
  auto* op = app.add_option("--opacity", opacity, "Interval transfer function on normalized values: \"A-B:ALPHA,...\" (default 0-1:0.02)");
  app.add_option("--tf", o.tf_file, "Transfer function JSON (schemas/tf.schema.json)")->excludes(op);
  app.add_option("--exaggeration", o.exaggeration, "Vertical exaggeration of depths and terrain (default 100)")->check(CLI::Range(1.0, 100000.0));
  app.add_option("--opacity-correction", correction, "on (default) or off: a' = 1 - (1 - a)^(ds / ds_ref)")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--refine", refine, "on (default) or off: halve adaptive steps where the value changes fast")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--terrain", terrain, "on (default) or off: draw the DEM heightfield")->check(CLI::IsMember({"on", "off"}));
  app.add_flag("!--no-legend", o.legend, "Leave the colour legend out of the image");
  app.add_option("--frames", o.frames, "Headless: draw this many frames and report the median time (default 1)")->check(CLI::Range(1, 1000));
  app.add_option("--exit-after", o.exit_after, "Window: close after this many frames, saving the last to --out (scripted runs)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--stats-json", o.stats_json, "Write frame time (GL timer query), samples per ray and covered pixels as JSON");
  try {
    app.parse(argc, argv);
    o.sampling = sampling == "uniform" ? Sampling::uniform : sampling == "paper" ? Sampling::paper : Sampling::adaptive;
    o.proxy = proxy == "shell" ? ProxyKind::shell : ProxyKind::minimal;
    o.interp = interp == "trilinear" ? Interp::trilinear : Interp::seabed;
    o.opacity_correction = correction == "on";
    o.refine = refine == "on";
    o.terrain = terrain == "on";
    if (nonlinear == "off") {
      o.nonlinear_L = 1.0;
    } else if (nonlinear != "auto") {
      std::size_t used = 0;
      double L = 0;
      try { L = std::stod(nonlinear, &used); } catch (const std::exception&) { used = 0; }
      if (used != nonlinear.size() || !(L > 0) || L > 1e6)
        throw ocast::Error(ocast::Exit::usage, "--nonlinear " + nonlinear + ": expected auto, off or a number L > 0");
      o.nonlinear_L = L;
    }
    if (!opacity.empty()) o.opacity = parse_opacity(opacity);
    if (!o.tf_file.empty()) o.opacity = read_transfer_function(o.tf_file);
    if (!camera.empty()) o.camera = parse_camera(camera);
    if (!o.window && o.out.empty()) throw ocast::Error(ocast::Exit::usage, "--out is required (or use --window)");
    if (o.window) run_window(o);
    else run_headless(o);
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "ocast-render: error: " << e.what() << " (see --help)\n";
    return static_cast<int>(ocast::Exit::usage);
  } catch (const ocast::Error& e) {
    std::cerr << "ocast-render: error: " << e.what() << "\n";
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::cerr << "ocast-render: internal error: " << e.what() << "\n";
    return static_cast<int>(ocast::Exit::internal);
  }
}
