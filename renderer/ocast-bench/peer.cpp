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
#include "renderer.hpp"
#include "scene_geometry.hpp"

namespace ocast::render {
namespace {
namespace fs = std::filesystem;

constexpr double kKmPerDegree = 6371.0088 * M_PI / 180.0;

bool found(const std::string& test) { return std::system((test + " > /dev/null 2>&1").c_str()) == 0; }

// The job vtk_peer.py reads: the variable's cells as a box (x east, y north, z up: layer 0 on
// top), its spacing in km (the depth exaggerated as the renderer draws it), the colormap as
// mapped by L, the transfer function and the camera's range, pitch, heading and field of view.
void write_job(const Scene& scene, const RenderOptions& o, const Camera& cam, const fs::path& dir, int width, int height,
               int frames) {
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
                    {"png", (dir / "vtk.png").string()}};
  write_text_atomic(dir / "vtk-job.json", job.dump(1));
}

}  // namespace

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
  auto measure = [&](const RenderOptions& ro) {
    Renderer gpu(scene, ro);
    gpu.draw(cam, width, height);
    std::vector<double> t;
    for (int f = 0; f < frames; ++f) t.push_back(gpu.draw(cam, width, height));
    std::sort(t.begin(), t.end());
    FrameStats st;
    gpu.read_image(st);
    return PeerSide{"", t[t.size() / 2], st.samples_mean, st.covered_pixels};
  };
  p.ours_defaults = measure(o);
  o.terrain = false;
  o.globe = false;
  p.ours = measure(o);
  const std::string python = "/usr/bin/python3";
  if (!found(python + " -c 'import vtk, numpy'")) {
    p.vtk_note = "not measured: " + python + " cannot import vtk and numpy (Debian python3-vtk9; tools/install-deps.sh installs it)";
    return p;
  }
  if (!found("command -v xvfb-run")) {
    p.vtk_note = "not measured: no xvfb-run (Debian xvfb) for VTK's X window";
    return p;
  }
  write_job(scene, o, cam, dir, width, height, frames);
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
  }
  return j;
}

}  // namespace ocast::render
