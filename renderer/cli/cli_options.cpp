// SPDX-License-Identifier: MIT
#include "cli_options.hpp"

#include "ocast/colour_mapping.hpp"
#include "ocast/error.hpp"

namespace ocast::render {

void add_view_options(CLI::App& app, RenderOptions& o, CliText& t) {
  app.add_option("--width", o.width, "Image width (default 1280)")->check(CLI::Range(16, 16384));
  app.add_option("--height", o.height, "Image height (default 720)")->check(CLI::Range(16, 16384));
  app.add_option("--camera", t.camera, "Camera target and view: LON,LAT,RANGE_KM,HEADING,PITCH (pitch from the vertical)");
  app.add_option("--var", o.var, "Variable to draw (default: the manifest's first)");
  app.add_option("--colormap", o.colormap, "auto (thermal for temperature, haline for salinity, else viridis), thermal, haline, viridis")
      ->check(CLI::IsMember({"auto", "thermal", "haline", "viridis"}));
  app.add_option("--nonlinear", t.nonlinear, "auto (L from the manifest's statistics), off (L = 1) or a number L > 0");
  auto* op = app.add_option("--opacity", t.opacity, "Interval transfer function on normalized values: \"A-B:ALPHA,...\" (default 0-1:0.02)");
  app.add_option("--tf", o.tf_file, "Transfer function JSON (schemas/tf.schema.json)")->excludes(op);
  app.add_option("--exaggeration", o.exaggeration, "Vertical exaggeration of depths and terrain (default 100)")->check(CLI::Range(1.0, 100000.0));
  app.add_option("--opacity-correction", t.correction, "on (default) or off: a' = 1 - (1 - a)^(ds / ds_ref)")->check(CLI::IsMember({"on", "off"}));
  app.add_flag("!--no-legend", o.legend, "Leave the colour legend out of the image");
  app.add_option("--stats-json", o.stats_json, "Write the run's measurements as JSON");
}

void finish_view_options(RenderOptions& o, const CliText& t) {
  o.opacity_correction = t.correction == "on";
  if (t.nonlinear == "off") {
    o.nonlinear_L = 1.0;
  } else if (t.nonlinear != "auto") {
    std::size_t used = 0;
    double L = 0;
    try {
      L = std::stod(t.nonlinear, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.nonlinear.size() || !(L > 0) || L > 1e6)
      throw Error(Exit::usage, "--nonlinear " + t.nonlinear + ": expected auto, off or a number L > 0");
    o.nonlinear_L = L;
  }
  if (!t.opacity.empty()) o.opacity = parse_opacity(t.opacity);
  if (!o.tf_file.empty()) o.opacity = read_transfer_function(o.tf_file);
  if (!t.camera.empty()) o.camera = parse_camera(t.camera);
}

}  // namespace ocast::render
