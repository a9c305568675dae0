// SPDX-License-Identifier: MIT
#include "peer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "legend.hpp"
#include "ocast/colour_mapping.hpp"
#include "ocast/error.hpp"
#include "ocast/png.hpp"
#include "renderer.hpp"
#include "scene_geometry.hpp"

namespace ocast::render {
namespace {
namespace fs = std::filesystem;

constexpr double kKmPerDegree = 6371.0088 * M_PI / 180.0;

// PSNR (dB, capped at 999) of a against the converged image over the pixels that `covering`
// covers (any channel off the background; by default the converged image itself): the box and
// the proxy leave different shares of the frame empty, and empty pixels would raise the PSNR of
// whichever leaves more; with the terrain and globe drawn, the volume alone's converged image
// says which pixels the volume covers (the globe and dry land are drawn exactly at any step).
double covered_psnr(const Image& a, const Image& converged, const Image* covering = nullptr) {
  const Image& mask = covering ? *covering : converged;
  if (a.width != converged.width || a.height != converged.height || mask.width != a.width || mask.height != a.height)
    throw Error(Exit::internal, "peer: images of different sizes compared");
  const int bg[3] = {static_cast<int>(std::lround(kBackground.x * 255)), static_cast<int>(std::lround(kBackground.y * 255)),
                     static_cast<int>(std::lround(kBackground.z * 255))};
  double sum = 0;
  long n = 0;
  for (std::size_t p = 0; p + 3 < converged.rgba.size(); p += 4) {
    const std::uint8_t *c = &converged.rgba[p], *m = &mask.rgba[p];
    if (m[0] == bg[0] && m[1] == bg[1] && m[2] == bg[2]) continue;
    for (int k = 0; k < 3; ++k) {
      const double d = (a.rgba[p + k] - c[k]) / 255.0;
      sum += d * d;
    }
    ++n;
  }
  if (n == 0) return 0;
  const double mse = sum / (3.0 * n);
  return mse > 0 ? std::min(999.0, 10 * std::log10(1 / mse)) : 999.0;
}

// ocast-render's frame at the PSNR `target` from its sweep (sf ascending).
std::optional<EqualAccuracy> equal_accuracy(const std::vector<AccuracyPoint>& sweep, double target) {
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    if (sweep[i].psnr < target) continue;
    if (i == 0) return EqualAccuracy{target, sweep[0].frame_ms, sweep[0].step, true};
    const AccuracyPoint &a = sweep[i - 1], &b = sweep[i];
    const double t = (target - a.psnr) / (b.psnr - a.psnr);
    return EqualAccuracy{target, a.frame_ms + t * (b.frame_ms - a.frame_ms), std::exp(std::log(a.step) + t * std::log(b.step / a.step)), false};
  }
  return std::nullopt;
}

bool found(const std::string& test) { return std::system((test + " > /dev/null 2>&1").c_str()) == 0; }

// The job vtk_peer.py reads: the variable's cells as a box (x east, y north, z up: layer 0 on
// top), its spacing in km (the depth exaggerated as the renderer draws it), the colormap as
// mapped by L, the transfer function and the camera's range, pitch, heading and field of view.
void write_job(const Scene& scene, const RenderOptions& o, const Camera& cam, const fs::path& dir, int width, int height,
               int frames, const std::vector<double>& factors, double converged) {
  const Variable& v = scene.variables.front();
  const int nx = scene.lon.size(), ny = scene.lat.size(), nz = static_cast<int>(scene.depths_m.size());
  std::vector<float> box(v.values.size());
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const int jj = scene.lat.step > 0 ? j : ny - 1 - j;
      for (int i = 0; i < nx; ++i)
        box[(static_cast<std::size_t>(nz - 1 - k) * ny + jj) * nx + i] = v.values[(static_cast<std::size_t>(k) * ny + j) * nx + i];
    }
  const fs::path raw = dir / "vtk-volume.f32";
  {
    std::ofstream f(raw, std::ios::binary);
    f.write(reinterpret_cast<const char*>(box.data()), static_cast<std::streamsize>(box.size() * sizeof(float)));
    if (!f) throw Error(Exit::output, raw.string() + ": cannot write the VTK peer's volume");
  }
  const double mid_lat = (scene.region.south + scene.region.north) / 2;
  const double sx = std::fabs(scene.lon.step) * kKmPerDegree * std::cos(mid_lat * M_PI / 180), sy = std::fabs(scene.lat.step) * kKmPerDegree;
  const double sz = o.exaggeration * scene.depth_max() / std::max(1, nz - 1) / 1e3;
  const ColourRange range = colour_range(v, o);
  const double L = nonlinear_factor(v, o);
  const Colormap cm = variable_colormap(v, o);
  json colors = json::array();
  for (int i = 0; i < 256; ++i) {
    const int c = std::clamp(static_cast<int>(std::lround(nonlinear_map(i / 255.0, L) * 255)), 0, 255);
    colors.push_back({cm[c][0], cm[c][1], cm[c][2]});
  }
  json intervals = json::array();
  for (const Interval& i : effective_opacity(o)) intervals.push_back({i.from, i.to, i.alpha});
  const json job = {{"raw", raw.string()},
                    {"dims", {nx, ny, nz}},
                    {"spacing_km", {sx, sy, sz}},
                    {"range", {range.min, range.max}},
                    {"colors", colors},
                    {"intervals", intervals},
                    {"opacity_unit_km", opacity_reference_length(o.exaggeration, scene.depth_max()) / 1e3},
                    {"sample_distance_km", 0.5 * std::min({sx, sy, sz})},
                    {"camera", {{"distance_km", cam.range_m / 1e3}, {"pitch_deg", cam.pitch}, {"heading_deg", cam.heading}, {"view_angle_deg", cam.fov_y_deg}}},
                    {"width", width},
                    {"height", height},
                    {"frames", frames},
                    {"background", {kBackground.x, kBackground.y, kBackground.z}},
                    {"png", (dir / "vtk.png").string()},
                    {"accuracy", {{"factors", factors}, {"converged", converged}, {"frames", frames}}}};
  write_text_atomic(dir / "vtk-job.json", job.dump(1));
}

// The steps of the sweeps at equal accuracy: ocast-render's sf (4 is its default, measured as
// `ours`) and multiples of VTK's sample distance (1 is the comparison's), each ascending in
// samples, and the converged images' steps.
const std::vector<double> kOursSfs = {0.0625, 0.125, 0.25, 0.5, 1, 2};
constexpr double kOursConvergedSf = 64;
const std::vector<double> kVtkFactors = {4, 2, 0.5, 0.25};
constexpr double kVtkConverged = 0.0625;

}  // namespace

double PeerResult::pixel_ratio_at(const std::optional<EqualAccuracy>& e, const PeerSide& side) const {
  if (!e || !vtk || side.covered_pixels == 0 || vtk->frame_ms <= 0) return 0;
  return (e->frame_ms / side.covered_pixels) / (vtk->frame_ms / vtk->covered_pixels);
}

PeerResult measure_peer(const std::string& manifest, const std::string& script, const std::string& dir_name, int width, int height,
                        int frames) {
  const fs::path dir(dir_name);
  fs::create_directories(dir);
  const Scene scene = load_scene(manifest);
  RenderOptions o;
  o.scene = manifest;
  o.width = width;
  o.height = height;
  PeerResult p{width, height, frames};
  const Camera cam = default_camera(scene);
  auto measure = [&](const RenderOptions& ro, Image* image = nullptr, int timed = -1) {
    Renderer gpu(scene, ro);
    gpu.draw(cam, width, height);
    std::vector<double> t;
    for (int f = 0; f < (timed < 0 ? frames : timed); ++f) t.push_back(gpu.draw(cam, width, height));
    std::sort(t.begin(), t.end());
    FrameStats st;
    Image im = gpu.read_image(st);
    if (image) *image = std::move(im);
    return PeerSide{"", t.empty() ? 0 : t[t.size() / 2], st.samples_mean, st.covered_pixels};
  };
  const RenderOptions defaults = o;
  Image defaults_image;
  p.ours_defaults = measure(o, &defaults_image);
  o.terrain = false;
  o.globe = false;
  Image ours_image;
  p.ours = measure(o, &ours_image);
  const std::string python = "/usr/bin/python3";
  if (!found(python + " -c 'import vtk, numpy'")) {
    p.vtk_note = "not measured: " + python + " cannot import vtk and numpy (Debian python3-vtk9; tools/install-deps.sh installs it)";
    return p;
  }
  if (!found("command -v xvfb-run")) {
    p.vtk_note = "not measured: no xvfb-run (Debian xvfb) for VTK's X window";
    return p;
  }
  write_job(scene, o, cam, dir, width, height, frames, kVtkFactors, kVtkConverged);
  const fs::path answer = dir / "vtk-answer.json";
  const std::string cmd = "xvfb-run -a -s '-screen 0 " + std::to_string(width) + "x" + std::to_string(height) + "x24' " + python + " '" +
                          script + "' '" + (dir / "vtk-job.json").string() + "' > '" + answer.string() + "'";
  if (std::system(cmd.c_str()) != 0) throw Error(Exit::internal, script + ": the VTK peer failed (" + cmd + ")");
  const json a = read_json_file(answer);
  p.vtk = PeerSide{a.at("gl").get<std::string>() + ", VTK " + a.at("vtk").get<std::string>(), a.at("frame_ms").get<double>(),
                   a.at("samples_per_ray").get<double>(), a.at("covered_pixels").get<long>()};
  p.vtk_note = "vtkGPUVolumeRayCastMapper on the scene's " + std::to_string(scene.lon.size()) + " x " + std::to_string(scene.lat.size()) + " x " +
               std::to_string(scene.depths_m.size()) +
               " cells as a uniform box (layers evenly spaced, the depth exaggerated as drawn), sample distance half the smallest "
               "spacing, no early termination counted in its samples per ray (the ray-box chord over the sample distance: an upper bound)";
  // Each at its own steps against its own converged image.
  const Image vtk_converged = read_png_rgba(a.at("converged_png").get<std::string>());
  p.vtk_psnr = covered_psnr(read_png_rgba(dir / "vtk.png"), vtk_converged);
  p.vtk_sweep.push_back({1, p.vtk->frame_ms, p.vtk->samples_per_ray, p.vtk_psnr});
  for (const json& s : a.at("accuracy"))
    p.vtk_sweep.push_back({s.at("factor").get<double>(), s.at("frame_ms").get<double>(), s.at("samples_per_ray").get<double>(),
                           covered_psnr(read_png_rgba(s.at("png").get<std::string>()), vtk_converged)});
  std::sort(p.vtk_sweep.begin(), p.vtk_sweep.end(), [](const AccuracyPoint& x, const AccuracyPoint& y) { return x.step > y.step; });
  // ocast-render's sweep from `base` (its sf last: `at_base`, measured already, and its image),
  // against its converged image over the pixels `covering` covers (by default that image's).
  auto sweep = [&](const RenderOptions& base, const PeerSide& at_base, const Image& base_image, const Image* covering, Image* converged) {
    RenderOptions fine = base;
    fine.sf = kOursConvergedSf;
    measure(fine, converged, 0);
    std::vector<AccuracyPoint> points;
    for (double sf : kOursSfs) {
      RenderOptions r = base;
      r.sf = sf;
      Image im;
      const PeerSide side = measure(r, &im);
      points.push_back({sf, side.frame_ms, side.samples_per_ray, covered_psnr(im, *converged, covering)});
    }
    points.push_back({base.sf, at_base.frame_ms, at_base.samples_per_ray, covered_psnr(base_image, *converged, covering)});
    return points;
  };
  Image ours_converged, defaults_converged;
  p.ours_sweep = sweep(o, p.ours, ours_image, nullptr, &ours_converged);
  p.equal = equal_accuracy(p.ours_sweep, p.vtk_psnr);
  // The same with the terrain and globe drawn, where the rays end at the seabed: what a user
  // sees, and where the water pockets a ray crosses under the land and in the rock (drawn by
  // the volume alone, resolved only as the step shrinks) are hidden.
  p.defaults_sweep = sweep(defaults, p.ours_defaults, defaults_image, &ours_converged, &defaults_converged);
  p.equal_defaults = equal_accuracy(p.defaults_sweep, p.vtk_psnr);
  return p;
}

std::string peer_markdown(const PeerResult& p) {
  std::ostringstream md;
  char line[512];
  md << "\n## Against VTK's GPU ray caster (" << p.width << "x" << p.height << ", median of " << p.frames << " frames, one run)\n\n"
     << "| renderer | ms per frame | covered pixels | us per pixel | samples per ray | ns per sample |\n|---|---|---|---|---|---|\n";
  auto row = [&](const char* name, const PeerSide& s) {
    std::snprintf(line, sizeof line, "| %s | %.1f | %ld | %.2f | %.1f | %.1f |\n", name, s.frame_ms, s.covered_pixels, s.us_per_pixel(),
                  s.samples_per_ray, s.ns_per_sample());
    md << line;
  };
  row("ocast-render, the volume alone", p.ours);
  row("ocast-render, defaults (terrain, globe)", p.ours_defaults);
  if (p.vtk) {
    row("VTK", *p.vtk);
    std::snprintf(line, sizeof line, "\nThe volume alone, per covered pixel: ocast-render / VTK = %.2f; per sample %.2f. ", p.ours.us_per_pixel() / p.vtk->us_per_pixel(),
                  p.ours.ns_per_sample() / p.vtk->ns_per_sample());
    md << line << "VTK: " << p.vtk->gl << ". ";
  }
  md << p.vtk_note << ".\n";
  if (!p.vtk_sweep.empty()) {
    md << "\n### At equal accuracy (the volume alone, each against its own converged image)\n\n"
       << "PSNR over the pixels the converged image covers; ocast-render converged at sf " << kOursConvergedSf << ", VTK at "
       << kVtkConverged << " of its sample distance.\n\n"
       << "| renderer | step | samples per ray | ms per frame | us per pixel | PSNR dB |\n|---|---|---|---|---|---|\n";
    // A sweep's rows: `lead` (the renderer's column, if any), the step as "sf" or a multiple of VTK's distance.
    auto rows = [&](const char* lead, bool sf, const std::vector<AccuracyPoint>& sweep, long covered) {
      for (const AccuracyPoint& a : sweep) {
        std::snprintf(line, sizeof line, "| %s%s%g%s | %.1f | %.1f | %.2f | %.2f |\n", lead, sf ? "sf " : "", a.step, sf ? "" : " x its distance",
                      a.samples_per_ray, a.frame_ms, 1e3 * a.frame_ms / covered, a.psnr);
        md << line;
      }
    };
    rows("ocast-render | ", true, p.ours_sweep, p.ours.covered_pixels);
    rows("VTK | ", false, p.vtk_sweep, p.vtk->covered_pixels);
    auto reached = [&](const char* who, const std::optional<EqualAccuracy>& e, double ratio) {
      if (e)
        std::snprintf(line, sizeof line,
                      "\nVTK at its sample distance: %.2f dB. %s reaches it %s sf %.3g in %s%.1f ms: per covered pixel at equal "
                      "accuracy, ocast-render / VTK = %s%.2f.\n",
                      p.vtk_psnr, who, e->at_most ? "already at its coarsest" : "at about", e->sf, e->at_most ? "at most " : "", e->frame_ms,
                      e->at_most ? "at most " : "", ratio);
      else
        std::snprintf(line, sizeof line, "\nVTK at its sample distance: %.2f dB; no sf of %s's sweep reaches it.\n", p.vtk_psnr, who);
      md << line;
    };
    reached("ocast-render", p.equal, p.equal_pixel_ratio());
    if (!p.defaults_sweep.empty()) {
      md << "\n#### ocast-render's defaults (terrain and globe drawn) at equal accuracy\n\n"
         << "The same sweep with the seabed drawn, where each ray ends at the terrain, against its own converged image (sf "
         << kOursConvergedSf << ") over the pixels the volume alone's converged image covers.\n\n"
         << "| step | samples per ray | ms per frame | us per pixel | PSNR dB |\n|---|---|---|---|---|\n";
      rows("", true, p.defaults_sweep, p.ours_defaults.covered_pixels);
      reached("ocast-render with its defaults", p.equal_defaults, p.equal_defaults_pixel_ratio());
    }
  }
  return md.str();
}

json peer_json(const PeerResult& p) {
  auto side = [](const PeerSide& s) {
    return json{{"frame_ms", s.frame_ms}, {"covered_pixels", s.covered_pixels}, {"us_per_pixel", s.us_per_pixel()},
                {"samples_per_ray", s.samples_per_ray}, {"ns_per_sample", s.ns_per_sample()}};
  };
  json j = {{"width", p.width}, {"height", p.height}, {"frames", p.frames}, {"ours", side(p.ours)}, {"ours_defaults", side(p.ours_defaults)},
            {"note", p.vtk_note}};
  if (p.vtk) {
    j["vtk"] = side(*p.vtk);
    j["vtk"]["gl"] = p.vtk->gl;
    j["pixel_ratio"] = p.ours.us_per_pixel() / p.vtk->us_per_pixel();
    auto points = [](const std::vector<AccuracyPoint>& v, const char* step) {
      json a = json::array();
      for (const AccuracyPoint& x : v) a.push_back({{step, x.step}, {"frame_ms", x.frame_ms}, {"samples_per_ray", x.samples_per_ray}, {"psnr", x.psnr}});
      return a;
    };
    json acc = {{"ours", points(p.ours_sweep, "sf")}, {"vtk", points(p.vtk_sweep, "distance_factor")}, {"vtk_psnr", p.vtk_psnr},
                {"ours_converged_sf", kOursConvergedSf}, {"vtk_converged_factor", kVtkConverged}};
    auto equal = [](const EqualAccuracy& e, double ratio) {
      return json{{"psnr", e.psnr}, {"frame_ms", e.frame_ms}, {"sf", e.sf}, {"at_most", e.at_most}, {"pixel_ratio", ratio}};
    };
    if (p.equal) acc["equal"] = equal(*p.equal, p.equal_pixel_ratio());
    acc["defaults"] = points(p.defaults_sweep, "sf");
    if (p.equal_defaults) acc["equal_defaults"] = equal(*p.equal_defaults, p.equal_defaults_pixel_ratio());
    j["accuracy"] = acc;
  }
  return j;
}

}  // namespace ocast::render
