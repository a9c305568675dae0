// SPDX-License-Identifier: MIT
#include "bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "gl_context.hpp"
#include "ocast/colour_mapping.hpp"
#include "ocast/dem.hpp"
#include "ocast/depthid.hpp"
#include "ocast/error.hpp"
#include "ocast/manifest.hpp"
#include "ocast/metrics.hpp"
#include "ocast/pack.hpp"
#include "ocast/proxy.hpp"
#include "ocast/stats.hpp"
#include "ocast/synth.hpp"
#include "reference.hpp"
#include "peer.hpp"
#include "renderer.hpp"
#include "scene_geometry.hpp"
#include "view.hpp"

namespace ocast::render {
namespace {
namespace fs = std::filesystem;

// HYCOM's 40 levels, as ocast-synth writes them (for the layer-count scenes' depth limits).
const double kHycomLevels[] = {0,   2,   4,   6,   8,   10,  12,  15,   20,   25,   30,   35,   40,   45,
                               50,  60,  70,  80,  90,  100, 125, 150,  200,  250,  300,  350,  400,  500,
                               600, 700, 800, 900, 1000, 1250, 1500, 2000, 2500, 3000, 4000, 5000};

struct SceneSpec {
  std::string name, source;  // source: hycom or roms
  std::string region;
  std::optional<double> depth_max;
  bool main = false;         // swept fully (all methods, sf, views)
  bool angles = false;       // the error-against-view-angle chart
};

struct View { std::string name; double pitch, heading; };

struct Config {
  std::string method;  // uniform, paper, adaptive, adaptive-norefine, adaptive-nocorrection
  Sampling sampling;
  double sf;
  std::optional<double> step;  // uniform
  bool refine = true, correction = true;
};

// The transfer functions swept: the default semi-transparent one, where the image is an average
// over the whole water column, and the paper's feature extraction (Fig 12's warm pool), where
// a thin layer decides the picture.
struct Tf { std::string name; std::vector<Interval> intervals; };
const std::vector<Tf> kTfs = {{"default", default_transfer_function()}, {"warm-pool", {{0.9, 1.0, 1.0}}}};

struct Row {
  std::string scene, view, tf, method;
  int layers;
  double pitch, sf, step, frame_ms, samples_mean, samples_max, nyquist, psnr, ssim, rmse;
  long covered;
};

void prepare_sources(const fs::path& src) {
  fs::create_directories(src);
  auto synth = [&](const std::string& kind, const std::string& file, std::optional<Region> region) {
    if (fs::exists(src / file)) return;
    SynthOptions s;
    s.kind = kind;
    s.out = (src / file).string();
    s.region = region;
    run_synth(s);
  };
  synth("hycom", "hycom.nc", std::nullopt);
  synth("roms", "roms.nc", std::nullopt);
  synth("gebco", "gebco.nc", std::nullopt);
  synth("gebco", "gebco-roms.nc", Region::parse("117.6,31.9,127.1,41"));
  synth("land", "land.geojson", std::nullopt);
}

fs::path prepare_scene(const fs::path& dir, const fs::path& src, const SceneSpec& s) {
  const fs::path d = dir / s.name, manifest = d / "scene.json";
  if (fs::exists(manifest)) return manifest;
  fs::create_directories(d);
  const bool hycom = s.source == "hycom";
  const std::string nc = (src / (hycom ? "hycom.nc" : "roms.nc")).string();
  const Region region = Region::parse(s.region);
  ReadRequest read;
  read.variable = hycom ? "water_temp" : "temp";
  read.region = region;
  read.depth_max = s.depth_max;
  PackOptions pack{nc, (d / "t.png").string(), read};
  run_pack(pack);
  DepthIdOptions did;
  did.input = nc;
  did.out = (d / "d.png").string();
  did.depth_max = s.depth_max;
  run_depthid(did);
  StatsOptions st;
  st.input = nc;
  st.out = (d / "t.stats.json").string();
  st.read = read;
  run_stats(st);
  DemOptions dem;
  dem.input = (src / (hycom ? "gebco.nc" : "gebco-roms.nc")).string();
  dem.out = (d / "dem.png").string();
  dem.region = region;
  dem.max_size = 1024;
  run_dem(dem);
  ProxyOptions px;
  px.land = (src / "land.geojson").string();
  px.out = (d / "proxy.ply").string();
  px.region = region;
  px.pack = pack.out + ".json";
  px.dem = dem.out + ".json";
  run_proxy(px);
  ManifestOptions m;
  m.descriptors = {pack.out + ".json", did.out + ".json", dem.out + ".json", st.out, px.out + ".json"};
  m.out = manifest.string();
  run_manifest(m);
  return manifest;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void write_file(const fs::path& file, const std::string& text) { write_text_atomic(file, text); }

// Rows matching a filter as "x y" lines, sorted by x.
std::string series(const std::vector<Row>& rows, const std::function<bool(const Row&)>& keep,
                   const std::function<double(const Row&)>& x, const std::function<double(const Row&)>& y) {
  std::vector<std::pair<double, double>> p;
  for (const Row& r : rows)
    if (keep(r)) p.emplace_back(x(r), y(r));
  std::sort(p.begin(), p.end());
  std::string s;
  for (auto [a, b] : p) s += fmt(a) + " " + fmt(b) + "\n";
  return s.empty() ? "nan nan\n" : s;
}

struct Curve { std::string title, data; };

void chart(const fs::path& out, const std::string& name, const std::string& title, const std::string& xlabel,
           const std::string& ylabel, const std::vector<Curve>& curves, const std::string& extra = "") {
  std::string gp = "set terminal pngcairo size 900,560 font 'DejaVu Sans,11'\nset output '" + (out / (name + ".png")).string() +
                   "'\nset title \"" + title + "\"\nset xlabel \"" + xlabel + "\"\nset ylabel \"" + ylabel +
                   "\"\nset grid\nset key outside right\n" + extra + "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const fs::path dat = out / (name + "_" + std::to_string(i) + ".dat");
    write_file(dat, curves[i].data);
    gp += (i ? ", " : "") + std::string("'") + dat.string() + "' using 1:2 with linespoints lw 2 pt 7 title \"" + curves[i].title + "\"";
  }
  gp += "\n";
  const fs::path script = out / (name + ".gp");
  write_file(script, gp);
  const std::string cmd = "gnuplot '" + script.string() + "'";
  if (std::system(cmd.c_str()) != 0)
    throw Error(Exit::output, script.string() + ": gnuplot failed (tools/install-deps.sh installs gnuplot-nox)");
}

struct Sweep {
  std::vector<SceneSpec> specs;
  std::vector<double> sfs, uniform_sfs, angle_pitches;
  std::vector<View> views;
  std::vector<Tf> tfs = kTfs;
  RenderOptions base;  // colour range, L, colormap, exaggeration, interpolation (defaults, or --view's)
  std::string reference_key;  // "" or "_view" + a hash of the view: cached references follow the view
};

Sweep sweep_of(bool quick) {
  Sweep w;
  if (quick) {
    w.specs = {{"hycom25", "hycom", "104,4,116,16", 300.0, true, true},
               {"hycom10", "hycom", "104,4,116,16", kHycomLevels[9], false, false},
               {"hycom20", "hycom", "104,4,116,16", kHycomLevels[19], false, false}};
  } else {
    w.specs = {{"hycom40", "hycom", "98.8,-9,130,28", std::nullopt, true, true},
               {"roms", "roms", "117.6,31.9,127.1,41", std::nullopt, true, false},
               {"hycom10", "hycom", "98.8,-9,130,28", kHycomLevels[9], false, false},
               {"hycom20", "hycom", "98.8,-9,130,28", kHycomLevels[19], false, false},
               {"hycom30", "hycom", "98.8,-9,130,28", kHycomLevels[29], false, false}};
  }
  // Down to sf 1/64: with trapezoid weights every method passes 50 dB at sf 1 with the default
  // transfer function, and at 1/16 adaptive still passed 50 dB on every view, so a sweep that
  // starts there compares the methods' floors, not their samples at equal PSNR. 0.35 and 0.7
  // between the warm pool's crossings of 45 dB.
  w.sfs = quick ? std::vector<double>{1, 4, 16}
                : std::vector<double>{0.015625, 0.03125, 0.0625, 0.125, 0.25, 0.35, 0.5, 0.7, 1, 2, 4, 8, 16, 20, 32};
  w.uniform_sfs = quick ? std::vector<double>{1, 4, 16, 64}
                        : std::vector<double>{0.015625, 0.03125, 0.0625, 0.125, 0.25, 0.5, 1, 2, 4, 8, 16, 20, 32, 64, 128};
  // One heading for every view, so that the error-against-angle chart varies the pitch only.
  w.views = {{"top", 0, 20}, {"oblique", 45, 20}, {"grazing", 80, 20}};
  w.angle_pitches = quick ? std::vector<double>{0, 45, 80} : std::vector<double>{0, 20, 45, 60, 70, 80, 85};
  return w;
}

bool is_main_view(const View& v) { return v.name == "top" || v.name == "oblique" || v.name == "grazing"; }

// The configurations a scene and view need.
std::vector<Config> configs_for(const Sweep& w, const SceneSpec& spec, const View& view, const Scene& scene, double K) {
  const double mean_interval = scene.depth_max() / std::max<std::size_t>(1, scene.depths_m.size() - 1);
  std::vector<Config> configs;
  if (spec.main && is_main_view(view)) {
    for (double sf : w.uniform_sfs) configs.push_back({"uniform", Sampling::uniform, sf, K * mean_interval / sf});
    for (double sf : w.sfs) configs.push_back({"paper", Sampling::paper, sf, std::nullopt});
    for (double sf : w.sfs) configs.push_back({"adaptive", Sampling::adaptive, sf, std::nullopt});
    if (view.name == "oblique" && spec.angles)
      for (double sf : w.sfs) {
        configs.push_back({"adaptive-norefine", Sampling::adaptive, sf, std::nullopt, false, true});
        configs.push_back({"adaptive-nocorrection", Sampling::adaptive, sf, std::nullopt, true, false});
      }
  } else if (is_main_view(view)) {
    configs.push_back({"adaptive", Sampling::adaptive, 4, std::nullopt});  // the default settings
  } else {
    configs.push_back({"paper", Sampling::paper, 4, std::nullopt});
    configs.push_back({"adaptive", Sampling::adaptive, 4, std::nullopt});
    configs.push_back({"uniform", Sampling::uniform, 4, K * mean_interval / 4});
  }
  if (view.name == "oblique") configs.push_back({"uniform-fine", Sampling::uniform, 0, K * scene.min_interval() / 2});
  return configs;
}

// --view: the view's colour range, L, colormap, exaggeration, interpolation and opacity
// correction become the sweep's base options; its transfer function is swept as "view" besides
// the two built-in ones, and its camera's pitch and heading as a camera "view" (aimed, like the
// others, at each scene's centre). Its method options are ignored: the sweep varies them.
void apply_bench_view(const std::string& file, Sweep& w) {
  const json v = read_view(file);
  apply_view(v, file, w.base, [](const char*) { return false; });
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the document as parsed
  for (const char c : v.dump()) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char key[32];
  std::snprintf(key, sizeof key, "_view%016llx", static_cast<unsigned long long>(h));
  w.reference_key = key;
  if (v.contains("intervals")) w.tfs.push_back({"view", w.base.opacity});
  if (v.contains("camera")) w.views.push_back({"view", w.base.camera->pitch, w.base.camera->heading});
  w.base.opacity.clear();
  w.base.camera.reset();
  w.base.sampling = Sampling::adaptive;
  w.base.sf = 4;
  w.base.step_m.reset();
  w.base.refine = true;
  w.base.proxy = ProxyKind::minimal;
}

// The reference image of a view, cached as PNG + ocast-reference-stats under refs (the key
// names the sub-steps: Reference::default_substeps of the transfer function).
Image reference_image(const fs::path& refs, std::string key, const Scene& scene, const RenderOptions& base,
                      const Camera& cam, const BenchOptions& o, int threads, ReferenceStats& rst) {
  key += "_s" + std::to_string(Reference::default_substeps(base.opacity));
  const fs::path ref_png = refs / (key + ".png"), ref_json = refs / (key + ".json");
  if (fs::exists(ref_png) && fs::exists(ref_json)) {
    const json j = read_json_file(ref_json);
    validate_document(j, ref_json.string(), "ocast-reference-stats");
    rst.nyquist_mean = j.at("nyquist_samples_per_ray").get<double>();
    return read_png_rgba(ref_png);
  }
  const Reference ref(scene, base);
  Image img = ref.render(cam, o.width, o.height, threads, rst);
  write_png_rgba(ref_png, img);
  write_reference_stats(ref_json.string(), rst, threads);
  std::cerr << "ocast-bench: reference " << key << " in " << rst.seconds << " s\n";
  return img;
}

// Renders every configuration of one view and compares it with the reference.
void measure_view(Renderer& gpu, const std::vector<Config>& configs, const Camera& cam, const Image& ref_img,
                  const ReferenceStats& rst, const SceneSpec& spec, const View& view, const Tf& tf, int layers,
                  const BenchOptions& o, std::vector<Row>& rows) {
  for (const Config& c : configs) {
    RenderOptions& ro = gpu.options();
    ro.sampling = c.sampling;
    ro.sf = c.sf > 0 ? c.sf : 4;
    ro.step_m = c.step;
    ro.refine = c.refine;
    ro.opacity_correction = c.correction;
    gpu.draw(cam, o.width, o.height);  // warm-up (shader compilation, caches)
    std::vector<double> t;
    for (int f = 0; f < o.frames; ++f) t.push_back(gpu.draw(cam, o.width, o.height));
    std::sort(t.begin(), t.end());
    FrameStats fs_;
    const Image img = gpu.read_image(fs_);
    const ImageMetrics m = image_metrics(img.rgba.data(), ref_img.rgba.data(), o.width, o.height, 4, 1.0 / 255);
    Row r{spec.name, view.name, tf.name, c.method, layers, view.pitch, c.sf, c.step.value_or(0), t[t.size() / 2],
          fs_.samples_mean, fs_.samples_max, rst.nyquist_mean, m.psnr, m.ssim, m.rmse, fs_.covered_pixels};
    rows.push_back(r);
    std::fprintf(stderr, "ocast-bench: %-8s %-8s %-9s %-22s sf %-5s step %-8s %9.2f ms %7.1f samples/ray  PSNR %6.2f dB  SSIM %.4f\n",
                 spec.name.c_str(), view.name.c_str(), tf.name.c_str(), c.method.c_str(), fmt(c.sf).c_str(),
                 fmt(c.step.value_or(0)).c_str(), r.frame_ms, r.samples_mean, r.psnr, r.ssim);
  }
}

// Every view and transfer function of one scene.
void measure_scene(const Sweep& w, const SceneSpec& spec, const fs::path& scenes_dir, const fs::path& src,
                   const fs::path& refs, const BenchOptions& o, int threads, std::vector<Row>& rows) {
  const fs::path manifest = prepare_scene(scenes_dir, src, spec);
  const Scene scene = load_scene(manifest);
  RenderOptions base = w.base;
  base.scene = manifest.string();
  base.terrain = false;
  base.globe = false;
  base.legend = LegendPlace::off;
  base.width = o.width;
  base.height = o.height;
  Renderer gpu(scene, base);
  const int layers = static_cast<int>(scene.depths_m.size());
  std::vector<View> scene_views = w.views;
  if (spec.angles)
    for (double p : w.angle_pitches)
      if (std::none_of(scene_views.begin(), scene_views.end(), [&](const View& v) { return v.pitch == p; }))
        scene_views.push_back({"pitch" + fmt(p), p, 20});
  for (const View& view : scene_views)
    for (const Tf& tf : w.tfs) {
      if (!spec.main && tf.name != "default") continue;
      base.opacity = tf.intervals;
      gpu.options().opacity = tf.intervals;
      Camera cam = default_camera(scene);
      cam.pitch = view.pitch;
      cam.heading = view.heading;
      ReferenceStats rst;
      const Image ref_img = reference_image(refs, spec.name + "_" + view.name + "_" + tf.name + w.reference_key, scene, base, cam, o, threads, rst);
      measure_view(gpu, configs_for(w, spec, view, scene, base.exaggeration), cam, ref_img, rst, spec, view, tf, layers, o, rows);
    }
}

void write_csv(const fs::path& out, const std::vector<Row>& rows) {
  std::string csv = "scene,layers,view,pitch_deg,tf,method,sf,uniform_step_m,frame_ms,samples_per_ray_mean,samples_per_ray_max,"
                    "nyquist_samples_per_ray,samples_over_nyquist,psnr_db,ssim,rmse,covered_pixels\n";
  for (const Row& r : rows)
    csv += r.scene + "," + std::to_string(r.layers) + "," + r.view + "," + fmt(r.pitch) + "," + r.tf + "," + r.method + "," + fmt(r.sf) + "," +
           fmt(r.step) + "," + fmt(r.frame_ms) + "," + fmt(r.samples_mean) + "," + fmt(r.samples_max) + "," + fmt(r.nyquist) + "," +
           fmt(r.nyquist > 0 ? r.samples_mean / r.nyquist : 0) + "," + fmt(r.psnr) + "," + fmt(r.ssim) + "," + fmt(r.rmse) + "," +
           std::to_string(r.covered) + "\n";
  write_file(out / "bench.csv", csv);
}

void write_charts(const fs::path& out, const std::vector<Row>& rows, const std::string& main, const Sweep& w, const std::string& gl,
                  const BenchOptions& o) {
  auto is = [&](const std::string& scene, const std::string& view, const std::string& tf, const std::string& method) {
    return [=](const Row& r) { return r.scene == scene && r.view == view && r.tf == tf && r.method == method; };
  };
  auto frame = [](const Row& r) { return r.frame_ms; };
  auto samples = [](const Row& r) { return r.samples_mean; };
  auto psnr = [](const Row& r) { return r.psnr; };
  const std::string size = std::to_string(o.width) + "x" + std::to_string(o.height);
  for (const Tf& tf : w.tfs) {
    std::vector<Curve> c1, c1b;
    for (const char* m : {"uniform", "paper", "adaptive", "adaptive-norefine"}) {
      c1.push_back({m, series(rows, is(main, "oblique", tf.name, m), frame, psnr)});
      c1b.push_back({m, series(rows, is(main, "oblique", tf.name, m), samples, psnr)});
    }
    const std::string suffix = tf.name == "default" ? "" : "_" + tf.name;
    chart(out, "1_speed_accuracy" + suffix, main + ", oblique, " + tf.name + " transfer function, " + size + " on " + gl,
          "frame time (ms, GL timer)", "PSNR against ocast-reference (dB)", c1, "set logscale x\n");
    chart(out, "1b_samples_accuracy" + suffix, main + ", oblique, " + tf.name + " transfer function: samples against accuracy",
          "samples per ray (mean)", "PSNR (dB)", c1b, "set logscale x\n");
  }
  std::vector<Curve> c2;
  auto layer_series = [&](const std::string& method) {
    return series(rows, [&](const Row& r) { return r.view == "oblique" && r.tf == "default" && r.method == method &&
                                                   (r.method != "adaptive" || r.sf == 4) && r.scene.rfind("hycom", 0) == 0; },
                  [](const Row& r) { return double(r.layers); }, [](const Row& r) { return 1000.0 / r.frame_ms; });
  };
  c2.push_back({"adaptive sf 4", layer_series("adaptive")});
  c2.push_back({"uniform, step = half the smallest interval", layer_series("uniform-fine")});
  chart(out, "2_fps_layers", "Frame rate against layer count, synthetic HYCOM, oblique, " + size + ", " + gl, "layers", "frames per second",
        c2, "set logscale y\n");
  std::vector<Curve> c3;
  for (const Tf& tf : w.tfs)
    for (const char* m : {"uniform", "paper", "adaptive"})
      c3.push_back({std::string(m) + " sf 4, " + tf.name,
                    series(rows, [&, m](const Row& r) { return r.scene == main && r.tf == tf.name && r.method == m && r.sf == 4; },
                           [](const Row& r) { return r.pitch; }, psnr)});
  chart(out, "3_error_angle", main + ": accuracy against view angle (sf 4)", "camera pitch from the vertical (degrees)", "PSNR (dB)", c3);
  std::vector<Curve> c4;
  auto sfx = [](const Row& r) { return r.sf; };
  for (const Tf& tf : w.tfs) {
    c4.push_back({"opacity correction, " + tf.name, series(rows, is(main, "oblique", tf.name, "adaptive"), sfx, psnr)});
    c4.push_back({"no opacity correction, " + tf.name, series(rows, is(main, "oblique", tf.name, "adaptive-nocorrection"), sfx, psnr)});
  }
  chart(out, "4_psnr_sf_correction", main + ", oblique, adaptive: opacity correction against sf", "sf", "PSNR (dB)", c4, "set logscale x 2\n");
  // The paper's Fig 14: frame rate against sf (its 35.4 FPS: DataSet2's shape, sf 20, RTX 2060, 1920x1080).
  std::vector<Curve> c5;
  auto fps = [](const Row& r) { return 1000.0 / r.frame_ms; };
  for (const View& v : w.views)
    if (is_main_view(v))
      for (const char* m : {"paper", "adaptive"}) c5.push_back({std::string(m) + ", " + v.name, series(rows, is(main, v.name, "default", m), sfx, fps)});
  chart(out, "5_fps_sf", main + ": frame rate against sf (the paper's Fig 14), " + size + ", " + gl, "sf", "frames per second", c5,
        "set logscale x 2\nset logscale y\n");
}

// Samples per ray where a method's sweep crosses a PSNR target, interpolated in log samples
// between the last point below the target and the first from which every point reaches it (the
// grid's cheapest passing point overstates a method whose grid lands far above the target).
// upper_bound: the sweep's coarsest point already reaches it (samples is an upper bound);
// nullopt: never reached.
struct Crossing { double samples; bool upper_bound; };
std::optional<Crossing> crossing(const std::vector<Row>& rows, const std::function<bool(const Row&)>& keep, double target) {
  std::vector<std::pair<double, double>> p;  // samples, PSNR
  for (const Row& r : rows)
    if (keep(r)) p.emplace_back(r.samples_mean, r.psnr);
  std::sort(p.begin(), p.end());
  if (p.empty() || p.back().second < target) return std::nullopt;
  std::size_t i = p.size() - 1;
  while (i > 0 && p[i - 1].second >= target) --i;
  if (i == 0) return Crossing{p[0].first, true};
  const auto [s0, q0] = p[i - 1];
  const auto [s1, q1] = p[i];
  const double t = (target - q0) / (q1 - q0);
  return Crossing{std::exp(std::log(s0) + t * (std::log(s1) - std::log(s0))), false};
}

// The cheapest adaptive and uniform rows of a view reaching a PSNR target, in markdown and JSON.
void equal_psnr_rows(const std::vector<Row>& rows, const std::string& main, const Sweep& w, const Tf& tf, double target,
                     std::ostringstream& md, json& summary) {
  md << "\n## At equal accuracy (PSNR >= " << fmt(target) << " dB), " << main << ", " << tf.name << " transfer function\n\n"
     << "| view | adaptive: sf, ms, samples/ray, x Nyquist | uniform: step m, ms, samples/ray | samples ratio | time ratio |"
        " samples/ray at the target, adaptive / uniform (interpolated) | ratio |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const View& v : w.views) {
    const Row *a = nullptr, *u = nullptr;
    for (const Row& r : rows) {
      if (r.scene != main || r.view != v.name || r.tf != tf.name || r.psnr < target) continue;
      if (r.method == "adaptive" && (!a || r.samples_mean < a->samples_mean)) a = &r;
      if ((r.method == "uniform" || r.method == "uniform-fine") && (!u || r.samples_mean < u->samples_mean)) u = &r;
    }
    md << "| " << v.name << " | ";
    if (a) md << "sf " << fmt(a->sf) << ", " << fmt(a->frame_ms) << " ms, " << fmt(a->samples_mean) << ", x" << fmt(a->samples_mean / a->nyquist);
    else md << "not reached in the sweep";
    md << " | ";
    if (u) md << fmt(u->step) << " m, " << fmt(u->frame_ms) << " ms, " << fmt(u->samples_mean);
    else md << "not reached in the sweep";
    md << " | " << (a && u ? fmt(a->samples_mean / u->samples_mean) : "-") << " | " << (a && u ? fmt(a->frame_ms / u->frame_ms) : "-") << " | ";
    const auto ca = crossing(rows, [&](const Row& r) { return r.scene == main && r.view == v.name && r.tf == tf.name && r.method == "adaptive"; }, target);
    const auto cu = crossing(rows, [&](const Row& r) {
      return r.scene == main && r.view == v.name && r.tf == tf.name && (r.method == "uniform" || r.method == "uniform-fine");
    }, target);
    auto show = [](const std::optional<Crossing>& c) { return c ? (c->upper_bound ? "<= " : "") + fmt(c->samples) : std::string("-"); };
    md << show(ca) << " / " << show(cu) << " | ";
    // An adaptive upper bound over an interpolated uniform value is an upper bound on the ratio;
    // over a uniform upper bound, nothing.
    const bool ratio_known = ca && cu && !cu->upper_bound;
    md << (ratio_known ? (ca->upper_bound ? "<= " : "") + fmt(ca->samples / cu->samples) : std::string("-")) << " |\n";
    json e = {{"view", v.name}, {"tf", tf.name}, {"psnr_target", target}};
    if (ca) e["adaptive_samples_at_target"] = {{"samples", ca->samples}, {"upper_bound", ca->upper_bound}};
    if (cu) e["uniform_samples_at_target"] = {{"samples", cu->samples}, {"upper_bound", cu->upper_bound}};
    if (ratio_known) e["samples_ratio_at_target"] = {{"ratio", ca->samples / cu->samples}, {"upper_bound", ca->upper_bound}};
    if (a) e["adaptive"] = {{"sf", a->sf}, {"frame_ms", a->frame_ms}, {"samples", a->samples_mean}, {"psnr", a->psnr}, {"over_nyquist", a->samples_mean / a->nyquist}};
    if (u) e["uniform"] = {{"step_m", u->step}, {"frame_ms", u->frame_ms}, {"samples", u->samples_mean}, {"psnr", u->psnr}};
    if (a && u) e["samples_ratio"] = a->samples_mean / u->samples_mean, e["time_ratio"] = a->frame_ms / u->frame_ms;
    summary["equal_psnr"].push_back(e);
  }
}

// Summary: equal accuracy (40, 45, 50 dB), and the default settings everywhere.
void write_summary(const fs::path& out, const std::vector<Row>& rows, const std::string& main, const Sweep& w,
                   const std::string& gl_description, const BenchOptions& o, const std::optional<PeerResult>& peer) {
  std::ostringstream md;
  md << "# ocast-bench summary\n\n" << gl_description << ", " << o.width << "x" << o.height << ", median of " << o.frames
     << " frame(s) after one warm-up. References: ocast-reference at 16 sub-steps for the default transfer function, 64 for"
        " those with edges (the warm pool).\n";
  json summary = document_head("ocast-bench-summary", "ocast-bench");
  summary.update({{"gl", gl_description}, {"width", o.width}, {"height", o.height}, {"equal_psnr", json::array()}, {"defaults", json::array()}});
  for (const Tf& tf : w.tfs)
    for (double target : {40.0, 45.0, 50.0}) equal_psnr_rows(rows, main, w, tf, target, md, summary);
  md << "\n## Default settings (adaptive, sf 4, refinement and opacity correction on)\n\n| scene | view | tf | PSNR dB | SSIM | samples/ray | x Nyquist | ms |\n|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    if (r.method == "adaptive" && r.sf == 4 && (r.view == "top" || r.view == "oblique" || r.view == "grazing")) {
      md << "| " << r.scene << " | " << r.view << " | " << r.tf << " | " << fmt(r.psnr) << (r.psnr >= 40 ? "" : " (below 40)") << " | " << fmt(r.ssim)
         << " | " << fmt(r.samples_mean) << " | " << fmt(r.samples_mean / r.nyquist) << " | " << fmt(r.frame_ms) << " |\n";
      summary["defaults"].push_back({{"scene", r.scene}, {"view", r.view}, {"tf", r.tf}, {"psnr", r.psnr}, {"ssim", r.ssim}, {"samples", r.samples_mean},
                                     {"over_nyquist", r.samples_mean / r.nyquist}, {"frame_ms", r.frame_ms}});
    }
  if (peer) {
    md << peer_markdown(*peer);
    summary["peer"] = peer_json(*peer);
  }
  md << "\nCharts: 1_speed_accuracy.png and 1_speed_accuracy_warm-pool.png (1b_*: samples per ray), 2_fps_layers.png, "
        "3_error_angle.png, 4_psnr_sf_correction.png, 5_fps_sf.png, 6_peer_accuracy.png (against VTK); data: bench.csv.\n";
  validate_document(summary, (out / "summary.json").string(), "ocast-bench-summary");
  write_file(out / "summary.md", md.str());
  write_file(out / "summary.json", dump_json(summary));
  std::cout << md.str();
}

// Chart 6: cost per covered pixel against accuracy for ocast-render (its sf; the volume alone and
// with its defaults) and VTK (its sample distance), each against its own converged image (peer.hpp).
void peer_chart(const fs::path& out, const PeerResult& p, const std::string& gl) {
  if (p.vtk_sweep.empty()) return;
  auto curve = [](const std::vector<AccuracyPoint>& v, long covered) {
    std::string d;
    for (const AccuracyPoint& a : v) d += fmt(1e3 * a.frame_ms / covered) + " " + fmt(a.psnr) + "\n";
    return d;
  };
  // A sweep's steps as the label says them: 0.0625 as 1/16.
  auto step = [](double x) { return x < 1 ? "1/" + fmt(1 / x) : fmt(x); };
  auto span = [&](const std::vector<AccuracyPoint>& v) { return step(v.front().step) + " to " + step(v.back().step); };
  chart(out, "6_peer_accuracy",
        "At " + std::to_string(p.width) + "x" + std::to_string(p.height) + " on " + gl + ": cost against accuracy",
        "microseconds per covered pixel", "PSNR against its own converged image (dB)",
        {{"ocast-render, the volume alone, sf " + span(p.ours_sweep), curve(p.ours_sweep, p.ours.covered_pixels)},
         {"ocast-render with the terrain and globe (its defaults), sf " + span(p.defaults_sweep),
          curve(p.defaults_sweep, p.ours_defaults.covered_pixels)},
         {"VTK vtkGPUVolumeRayCastMapper, " + span(p.vtk_sweep) + " x its sample distance", curve(p.vtk_sweep, p.vtk->covered_pixels)}},
        "set logscale x\nset key inside top left\n");
}

}  // namespace

void run_bench(const BenchOptions& o) {
  if (!o.peer_scene.empty()) {
    fs::create_directories(o.out);
    auto ctx = GlContext::headless();
    const PeerResult peer = measure_peer(o.peer_scene, o.vtk_peer, (fs::path(o.out) / "peer").string(), std::max(o.peer_width, 16),
                                         std::max(o.peer_height, 16), std::max(3, o.frames));
    const std::string md = "# ocast-bench --peer-only " + o.peer_scene + "\n\n" + ctx->description() + "\n" + peer_markdown(peer);
    write_file(fs::path(o.out) / "peer.md", md);
    write_file(fs::path(o.out) / "peer.json", dump_json(peer_json(peer)));
    peer_chart(o.out, peer, ctx->renderer_name());
    std::cout << md;
    return;
  }
  const fs::path out(o.out), scenes_dir = out / "scenes", src = scenes_dir / "src", refs = out / "references";
  fs::create_directories(refs);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  Sweep w = sweep_of(o.quick);
  if (!o.view.empty()) apply_bench_view(o.view, w);
  std::cerr << "ocast-bench: preparing scenes in " << scenes_dir.string() << "\n";
  prepare_sources(src);
  auto ctx = GlContext::headless();
  std::cerr << "ocast-bench: " << ctx->description() << "\n";
  std::vector<Row> rows;
  for (const SceneSpec& spec : w.specs) measure_scene(w, spec, scenes_dir, src, refs, o, threads, rows);
  write_csv(out, rows);
  const std::string gl = ctx->renderer_name();
  const std::string main = w.specs.front().name;
  write_charts(out, rows, main, w, gl, o);
  std::optional<PeerResult> peer;
  if (o.peer_width > 0) {
    std::cerr << "ocast-bench: against VTK at " << o.peer_width << "x" << o.peer_height << "\n";
    peer = measure_peer((scenes_dir / main / "scene.json").string(), o.vtk_peer, (out / "peer").string(), o.peer_width, o.peer_height,
                        std::max(3, o.frames));
    peer_chart(out, *peer, gl);
  }
  write_summary(out, rows, main, w, ctx->description(), o, peer);
}

}  // namespace ocast::render
