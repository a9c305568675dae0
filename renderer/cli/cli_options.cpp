// SPDX-License-Identifier: MIT
#include "cli_options.hpp"

#include "ocast/colour_mapping.hpp"
#include "ocast/error.hpp"
#include "ocast/stats_document.hpp"
#include "view.hpp"

namespace ocast::render {

void add_view_options(CLI::App& app, RenderOptions& o, CliText& t) {
  app.add_option("--width", o.width, "Image width (default 1280)")->check(CLI::Range(16, 16384));
  app.add_option("--height", o.height, "Image height (default 720)")->check(CLI::Range(16, 16384));
  app.add_option("--camera", t.camera, "Camera target and view: LON,LAT,RANGE_KM,HEADING,PITCH (pitch from the vertical)");
  app.add_option("--var", o.var, "Variable to draw (default: the manifest's first)");
  app.add_option("--colormap", o.colormap, "auto (thermal for temperature, haline for salinity, else viridis), thermal, haline, viridis")
      ->check(CLI::IsMember({"auto", "thermal", "haline", "viridis"}));
  auto* range = app.add_option("--range", t.range, "Colour range MIN,MAX in the variable's units (default: the statistics' min..max); values outside clamp");
  app.add_option("--range-from", t.range_from, "Colour range and L of another scene: its ocast-stats JSON")->excludes(range);
  app.add_option("--nonlinear", t.nonlinear, "auto (L from the manifest's statistics, default), off (L = 1) or a number L > 0");
  auto* op = app.add_option("--opacity", t.opacity, "Interval transfer function on normalized values: \"A-B:ALPHA,...\" (default 0-1:0.02)");
  app.add_option("--tf", o.tf_file, "Transfer function JSON (schemas/tf.schema.json; its range applies unless --range is given)")->excludes(op);
  app.add_option("--exaggeration", o.exaggeration, "Vertical exaggeration of depths and terrain (default 100)")->check(CLI::Range(1.0, 100000.0));
  app.add_option("--opacity-correction", t.correction, "on (default) or off: a' = 1 - (1 - a)^(ds / ds_ref)")->check(CLI::IsMember({"on", "off"}));
  auto* legend = app.add_option("--legend", t.legend, "bottom-left (default), bottom-right, top-left, top-right, outside-right (a strip right of the data) or off")
      ->check(CLI::IsMember({"bottom-left", "bottom-right", "top-left", "top-right", "outside-right", "off"}));
  app.add_flag_callback("--no-legend", [&t] { t.legend = "off"; }, "Same as --legend off")->excludes(legend);
  app.add_option("--title", o.title, "Title drawn in the top-left corner");
  app.add_flag("--scale-note", o.scale_note, "Region, depth range and exaggeration in the top-right corner");
  app.add_option("--view", t.view, "Saved view JSON (schemas/view.schema.json); options given here override its values");
  app.add_option("--stats-json", o.stats_json, "Write the run's measurements as JSON");
}

void add_method_options(CLI::App& app, RenderOptions& o, CliText& t, bool all) {
  app.add_option("--interp", t.interp, "seabed (valid-renormalized bilinear + seabed rule, default) or trilinear (plain)")
      ->check(CLI::IsMember({"seabed", "trilinear"}));
  if (!all) return;
  app.add_option("--sampling", t.sampling, "adaptive (formula 2 clamped by the cell, default), paper (formula 2) or uniform")
      ->check(CLI::IsMember({"adaptive", "paper", "uniform"}));
  app.add_option("--sf", o.sf, "Sampling factor sf of Step = D_n / (cos a * sf) (default 4)")->check(CLI::Range(0.01, 1024.0));
  app.add_option("--step-m", o.step_m, "Uniform step along the ray, metres of the exaggerated scene (default: exaggeration x smallest layer interval / sf)")
      ->check(CLI::PositiveNumber);
  app.add_option("--proxy", t.proxy, "minimal (the manifest's coastline-clipped mesh, default) or shell (double spherical shell)")
      ->check(CLI::IsMember({"minimal", "shell"}));
  app.add_option("--refine", t.refine, "on (default) or off: halve adaptive steps where the value changes fast")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--layer-step", t.layer_step,
                 "Adaptive sampling's layer interval D_n: root (its square root times the mean of the intervals' square roots: "
                 "the same samples down a column, fewer in thin layers), paper (D_n itself) or auto (default: root where the "
                 "transfer function's opacity is one constant, else paper)")
      ->check(CLI::IsMember({"auto", "paper", "root"}));
  app.add_option("--tf-refine", o.tf_refine,
                 "Adaptive sampling: shorten the step up to F times in 8 x 8-cell macrocells where the transfer function's "
                 "opacity changes over their values (default 4; 1: off)")
      ->check(CLI::Range(1.0, 16.0));
  app.add_option("--preintegrate", t.preintegrate,
                 "on or off (default): colour and opacity of each segment between two samples from a pre-integrated table (Engel, Kraus "
                 "and Ertl 2001) instead of the sample's point value")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--terrain", t.terrain, "on (default) or off: draw the DEM heightfield")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--globe", t.globe, "on (default) or off: draw the globe around the region")->check(CLI::IsMember({"on", "off"}));
}

namespace {

void finish_method_options(RenderOptions& o, const CliText& t) {
  if (!t.sampling.empty()) o.sampling = t.sampling == "uniform" ? Sampling::uniform : t.sampling == "paper" ? Sampling::paper : Sampling::adaptive;
  if (!t.proxy.empty()) o.proxy = t.proxy == "shell" ? ProxyKind::shell : ProxyKind::minimal;
  if (!t.interp.empty()) o.interp = t.interp == "trilinear" ? Interp::trilinear : Interp::seabed;
  if (!t.refine.empty()) o.refine = t.refine == "on";
  if (!t.layer_step.empty()) o.layer_step = layer_step_from(t.layer_step);
  if (!t.preintegrate.empty()) o.preintegrate = t.preintegrate == "on";
  if (!t.terrain.empty()) o.terrain = t.terrain == "on";
  if (!t.globe.empty()) o.globe = t.globe == "on";
}

}  // namespace

void finish_view_options(const CLI::App& app, RenderOptions& o, const CliText& t) {
  // Lowest to highest precedence: defaults, the view file, the transfer function file's range,
  // --range-from, the command line's own values.
  if (!t.view.empty())
    apply_view(read_view(t.view), t.view, o, [&app](const char* name) {
      const CLI::Option* opt = app.get_option_no_throw(name);  // a program without the option: not given
      return opt != nullptr && opt->count() > 0;
    });
  if (!t.correction.empty()) o.opacity_correction = t.correction == "on";
  if (!t.nonlinear.empty()) o.nonlinear_L = parse_nonlinear(t.nonlinear);
  if (!t.opacity.empty()) o.opacity = parse_opacity(t.opacity);
  if (!o.tf_file.empty()) {
    TransferFunction tf = read_transfer_function(o.tf_file);
    o.opacity = tf.intervals;
    if (tf.range) o.range = tf.range;
  }
  if (!t.range_from.empty()) {
    const json st = read_json_file(t.range_from);
    validate_document(st, t.range_from, "ocast-stats");
    const ColourStats cs = read_colour_stats(st);
    o.range = checked_range(cs.min, cs.max, "--range-from " + t.range_from);
    if (t.nonlinear.empty()) o.nonlinear_L = cs.L;
  }
  if (!t.range.empty()) o.range = parse_range(t.range);
  if (!t.camera.empty()) o.camera = parse_camera(t.camera);
  if (!t.legend.empty()) o.legend = parse_legend_place(t.legend);
  finish_method_options(o, t);
}

}  // namespace ocast::render
