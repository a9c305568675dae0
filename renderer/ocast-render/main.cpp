// SPDX-License-Identifier: MIT
// ocast-render: spherical adaptive ray casting of an OceanCast scene, headless (EGL) or in a window.
#include "app.hpp"
#include "cli_options.hpp"
#include "ocast/error.hpp"

int main(int argc, char** argv) {
  using namespace ocast;
  using namespace ocast::render;
  CLI::App app{"Direct volume rendering of an OceanCast scene on the sphere, fused with the seabed", "ocast-render"};
  RenderOptions o;
  CliText text;
  std::string sampling = "adaptive", proxy = "minimal", interp = "seabed", refine = "on", terrain = "on", globe = "on";
  app.add_option("SCENE", o.scene, "Scene manifest (ocast-manifest's output)")->required();
  app.add_option("--out", o.out, "Output PNG (headless: required; window: the screenshot file)");
  app.add_flag("--window", o.window, "Interactive GLFW window instead of headless EGL");
  add_view_options(app, o, text);
  app.add_option("--sampling", sampling, "adaptive (formula 2 clamped by the cell, default), paper (formula 2) or uniform")
      ->check(CLI::IsMember({"adaptive", "paper", "uniform"}));
  app.add_option("--sf", o.sf, "Sampling factor sf of Step = D_n / (cos a * sf) (default 4)")->check(CLI::Range(0.01, 1024.0));
  app.add_option("--step-m", o.step_m, "Uniform step along the ray, metres of the exaggerated scene (default: exaggeration x smallest layer interval / sf)")
      ->check(CLI::PositiveNumber);
  app.add_option("--proxy", proxy, "minimal (the manifest's coastline-clipped mesh, default) or shell (double spherical shell)")
      ->check(CLI::IsMember({"minimal", "shell"}));
  app.add_option("--interp", interp, "seabed (valid-renormalized bilinear + seabed rule, default) or trilinear (plain)")
      ->check(CLI::IsMember({"seabed", "trilinear"}));
  app.add_option("--refine", refine, "on (default) or off: halve adaptive steps where the value changes fast")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--terrain", terrain, "on (default) or off: draw the DEM heightfield")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--globe", globe, "on (default) or off: draw the globe around the region")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--frames", o.frames, "Headless: draw this many frames and report the median time (default 1)")->check(CLI::Range(1, 1000));
  app.add_option("--exit-after", o.exit_after, "Window: close after this many frames, saving the last to --out (scripted runs)")
      ->check(CLI::Range(1, 100000));
  return ocast::cli_main(app, argc, argv, [&] {
    finish_view_options(o, text);
    o.sampling = sampling == "uniform" ? Sampling::uniform : sampling == "paper" ? Sampling::paper : Sampling::adaptive;
    o.proxy = proxy == "shell" ? ProxyKind::shell : ProxyKind::minimal;
    o.interp = interp == "trilinear" ? Interp::trilinear : Interp::seabed;
    o.refine = refine == "on";
    o.terrain = terrain == "on";
    o.globe = globe == "on";
    if (!o.window && o.out.empty()) throw ocast::Error(ocast::Exit::usage, "--out is required (or use --window)");
    if (o.window) run_window(o);
    else run_headless(o);
  });
}
