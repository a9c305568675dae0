// SPDX-License-Identifier: MIT
#include "view.hpp"


namespace ocast::render {

json read_view(const std::filesystem::path& file) {
  json v = read_json_file(file);
  validate_document(v, file.string(), "ocast-view");
  return v;
}

Camera camera_from(const json& c) {
  Camera cam;
  cam.lon = c.at("lon").get<double>();
  cam.lat = c.at("lat").get<double>();
  cam.range_m = c.at("range_km").get<double>() * 1000.0;
  cam.heading = c.at("heading").get<double>();
  cam.pitch = c.at("pitch").get<double>();
  return cam;
}

namespace {

void apply_method(const json& m, RenderOptions& o, const std::function<bool(const char*)>& given) {
  if (m.contains("sampling") && !given("--sampling")) {
    const std::string s = m["sampling"];
    o.sampling = s == "uniform" ? Sampling::uniform : s == "paper" ? Sampling::paper : Sampling::adaptive;
  }
  if (m.contains("sf") && !given("--sf")) o.sf = m["sf"];
  if (m.contains("step_m") && !given("--step-m")) o.step_m = m["step_m"].get<double>();
  if (m.contains("refine") && !given("--refine")) o.refine = m["refine"];
  if (m.contains("layer_step") && !given("--layer-step")) o.layer_step = layer_step_from(m["layer_step"]);
  if (m.contains("preintegrate") && !given("--preintegrate")) o.preintegrate = m["preintegrate"];
  if (m.contains("tf_refine") && !given("--tf-refine")) o.tf_refine = m["tf_refine"];
  if (m.contains("proxy") && !given("--proxy")) o.proxy = m["proxy"] == "shell" ? ProxyKind::shell : ProxyKind::minimal;
  if (m.contains("interp") && !given("--interp")) o.interp = m["interp"] == "trilinear" ? Interp::trilinear : Interp::seabed;
  if (m.contains("terrain") && !given("--terrain")) o.terrain = m["terrain"];
  if (m.contains("globe") && !given("--globe")) o.globe = m["globe"];
}

void apply_figure(const json& f, RenderOptions& o, const std::function<bool(const char*)>& given) {
  if (f.contains("width") && !given("--width")) o.width = f["width"];
  if (f.contains("height") && !given("--height")) o.height = f["height"];
  if (f.contains("legend") && !given("--legend") && !given("--no-legend")) o.legend = parse_legend_place(f["legend"]);
  if (f.contains("title") && !given("--title")) o.title = f["title"];
  if (f.contains("scale_note") && !given("--scale-note")) o.scale_note = f["scale_note"];
}

}  // namespace

void apply_view(const json& v, const std::string& file, RenderOptions& o, const std::function<bool(const char*)>& given) {
  if (v.contains("camera") && !given("--camera")) o.camera = camera_from(v["camera"]);
  if (v.contains("variable") && !given("--var")) o.var = v["variable"];
  const TransferFunction tf = transfer_function_from_json(v, file);  // the view's range and intervals
  if (tf.range && !given("--range") && !given("--range-from")) o.range = tf.range;
  if (v.contains("colormap") && !given("--colormap")) o.colormap = v["colormap"];
  if (v.contains("nonlinear") && !given("--nonlinear")) {
    const json& n = v["nonlinear"];
    if (n.is_number()) o.nonlinear_L = n.get<double>();
    else if (n == "off") o.nonlinear_L = 1.0;
    else o.nonlinear_L.reset();
  }
  if (!tf.intervals.empty() && !given("--opacity") && !given("--tf")) o.opacity = tf.intervals;
  if (v.contains("exaggeration") && !given("--exaggeration")) o.exaggeration = v["exaggeration"];
  if (v.contains("opacity_correction") && !given("--opacity-correction")) o.opacity_correction = v["opacity_correction"];
  if (v.contains("method")) apply_method(v["method"], o, given);
  if (v.contains("figure")) apply_figure(v["figure"], o, given);
}

json view_document(const RenderOptions& o, const Camera& cam, const std::string& variable, const ColourRange& range, double L) {
  json v = document_head("ocast-view", "ocast-render");
  json method = {{"sampling", sampling_name(o.sampling)},
                 {"sf", o.sf},
                 {"refine", o.refine},
                 {"layer_step", layer_step_name(o.layer_step)},
                 {"preintegrate", o.preintegrate},
                 {"tf_refine", o.tf_refine},
                 {"proxy", o.proxy == ProxyKind::shell ? "shell" : "minimal"},
                 {"interp", o.interp == Interp::trilinear ? "trilinear" : "seabed"},
                 {"terrain", o.terrain},
                 {"globe", o.globe}};
  if (o.step_m) method["step_m"] = *o.step_m;
  json intervals = json::array();
  for (const Interval& iv : effective_opacity(o)) intervals.push_back({{"from", iv.from}, {"to", iv.to}, {"alpha", iv.alpha}});
  json figure = {{"width", o.width}, {"height", o.height}, {"legend", legend_place_name(o.legend)}, {"scale_note", o.scale_note}};
  if (!o.title.empty()) figure["title"] = o.title;
  v.update({{"camera", {{"lon", cam.lon}, {"lat", cam.lat}, {"range_km", cam.range_m / 1000.0}, {"heading", cam.heading}, {"pitch", cam.pitch}}},
            {"variable", variable},
            {"range", {range.min, range.max}},
            {"colormap", o.colormap},
            {"nonlinear", L},
            {"intervals", intervals},
            {"exaggeration", o.exaggeration},
            {"opacity_correction", o.opacity_correction},
            {"method", method},
            {"figure", figure}});
  validate_document(v, "view", "ocast-view");
  return v;
}

}  // namespace ocast::render
