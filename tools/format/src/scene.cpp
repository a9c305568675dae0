// SPDX-License-Identifier: MIT
// The scene manifest's reader: load_scene.
#include "ocast/scene.hpp"

#include <algorithm>
#include <cmath>

#include "ocast/atlas.hpp"
#include "ocast/error.hpp"
#include "ocast/stats_document.hpp"

namespace ocast {
namespace fs = std::filesystem;

namespace {

Variable load_variable(const Scene& s, const json& entry, std::size_t index, std::size_t step) {
  const std::string where = s.file.string() + ": variables[" + std::to_string(index) + "].pack";
  const json& pack = entry.at("pack");
  const json& tex = pack.at("texture");
  const AtlasLayout layout = atlas_layout_from_json(tex);
  if (layout.tile_width != s.lon.count || layout.tile_height != s.lat.count || layout.layers != s.depths_m.size())
    throw Error(Exit::descriptor, where + ".texture: tiles of " + std::to_string(layout.tile_width) + "x" +
                                      std::to_string(layout.tile_height) + "x" + std::to_string(layout.layers) +
                                      " do not match the grid");
  PackVolume vol = read_pack_volume(pack, s.file.parent_path(), where, static_cast<float>(tex.at("min").get<double>()), step);
  Variable v;
  v.name = vol.name;
  v.units = vol.units;
  v.long_name = vol.long_name;
  v.tex_min = v.range_min = vol.min;
  v.tex_max = v.range_max = vol.max;
  if (entry.contains("stats")) {
    const ColourStats st = read_colour_stats(entry.at("stats"));
    v.range_min = st.min;
    v.range_max = st.max;
    v.stats_L = st.L;
  }
  // A constant field has no range to map: give it one so that V = 0 everywhere.
  if (!(v.range_max > v.range_min)) v.range_max = v.range_min + 1.0;
  v.values = std::move(vol.values);
  v.valid = std::move(vol.valid);
  return v;
}

// The outer edges of the grid's cells, east continuous from west, latitudes within the poles.
Region data_extent(const RegularAxis& lon, const RegularAxis& lat) {
  const double a = lon.first, b = lon.last(), c = lat.first, d = lat.last();
  const double hx = std::fabs(lon.step) / 2, hy = std::fabs(lat.step) / 2;
  return {std::min(a, b) - hx, std::max(-90.0, std::min(c, d) - hy), std::max(a, b) + hx, std::min(90.0, std::max(c, d) + hy)};
}

}  // namespace

double Scene::min_interval() const {
  double m = depths_m.size() > 1 ? depths_m[1] - depths_m[0] : std::max(depths_m[0], 1.0);
  for (std::size_t k = 1; k + 1 < depths_m.size(); ++k) m = std::min(m, depths_m[k + 1] - depths_m[k]);
  return m;
}

double Scene::longitude_seam() const {
  return round_the_globe() ? data.west : data.west - std::clamp((360.0 - (data.east - data.west)) / 2, 0.0, 1.0);
}

double Scene::cell_extent_m(double lat_deg) const {
  const double dx = radians(std::fabs(lon.step)) * earth_radius_m * std::cos(radians(lat_deg));
  const double dy = radians(std::fabs(lat.step)) * earth_radius_m;
  return std::min(dx, dy);
}

Scene load_scene(const fs::path& manifest, std::size_t step) {
  Scene s;
  s.file = manifest;
  const json doc = read_json_file(manifest);
  validate_document(doc, manifest.string(), "ocast-scene");
  s.region = region_from_json(doc.at("region"));
  s.lon = axis_from_json(doc.at("grid").at("lon"));
  s.lat = axis_from_json(doc.at("grid").at("lat"));
  if (s.lon.count < 2 || s.lat.count < 2)
    throw Error(Exit::descriptor, manifest.string() + ": grid: the renderer needs at least 2x2 cells");
  s.depths_m = doc.at("grid").at("depths_m").get<std::vector<double>>();
  s.data = data_extent(s.lon, s.lat);
  s.variables_doc = doc.at("variables");
  s.time = pack_time_axis(s.variables_doc.at(0).at("pack"), manifest.string() + ": variables[0].pack");
  if (step >= (s.time ? s.time->steps.size() : 1))
    throw Error(Exit::selection, manifest.string() + ": time step " + std::to_string(step) + " asked of " +
                                     std::to_string(s.time ? s.time->steps.size() : 1));
  s.step = step;
  for (std::size_t i = 0; i < s.variables_doc.size(); ++i) s.variables.push_back(load_variable(s, s.variables_doc[i], i, step));
  const fs::path dir = manifest.parent_path();
  s.depthid = read_depthid(doc.at("depthid"), dir, s.depths_m.size(), manifest.string() + ": depthid");
  if (doc.contains("dem")) s.dem = read_dem(doc.at("dem"), dir, manifest.string() + ": dem");
  if (doc.contains("proxy")) {
    const json& proxy = doc.at("proxy");
    const fs::path file = dir / proxy.at("mesh").at("path").get<std::string>();
    const std::string where = manifest.string() + ": proxy.mesh.path: " + file.string();
    s.proxy = read_ply(file, where);
    const json& mesh = proxy.at("mesh");
    if (s.proxy->vertices() != mesh.at("vertices").get<std::size_t>() ||
        s.proxy->triangles() != mesh.at("triangles").get<std::size_t>())
      throw Error(Exit::descriptor, where + ": " + std::to_string(s.proxy->vertices()) + " vertices and " +
                                        std::to_string(s.proxy->triangles()) + " faces, the descriptor says otherwise");
    s.proxy->lift_m = proxy.at("lift_m").get<double>();
    s.earth_radius_m = proxy.at("earth_radius_m").get<double>();
  }
  return s;
}

Variable load_step_variable(const Scene& s, std::size_t variable, std::size_t step) {
  if (step >= (s.time ? s.time->steps.size() : 1))
    throw Error(Exit::selection, s.file.string() + ": time step " + std::to_string(step) + " asked of " +
                                     std::to_string(s.time ? s.time->steps.size() : 1));
  return load_variable(s, s.variables_doc.at(variable), variable, step);
}

void load_time_step(Scene& s, std::size_t step) {
  if (step == s.step) return;
  if (step >= (s.time ? s.time->steps.size() : 1))
    throw Error(Exit::selection, s.file.string() + ": time step " + std::to_string(step) + " asked of " +
                                     std::to_string(s.time ? s.time->steps.size() : 1));
  for (std::size_t i = 0; i < s.variables.size(); ++i) s.variables[i] = load_variable(s, s.variables_doc[i], i, step);
  s.step = step;
}

std::vector<std::size_t> select_scene_steps(const Scene& s, const std::string& selection) {
  if (selection.empty()) return {0};
  const TimeSelection sel = parse_time_selection(selection);
  if (s.time) return select_steps(sel, *s.time, s.file.string());
  if (sel.kind == TimeSelection::Kind::all || (sel.kind == TimeSelection::Kind::index && sel.first == 0)) return {0};
  throw Error(Exit::selection, s.file.string() + ": --time " + selection + ": the scene has no time axis (pack with --time to give it one)");
}

std::string scene_date(const Scene& s) { return s.time ? display_date(s.time->steps[s.step], *s.time) : ""; }

std::size_t find_variable(const Scene& scene, const std::string& name) {
  if (name.empty()) return 0;
  std::string names;
  for (std::size_t i = 0; i < scene.variables.size(); ++i) {
    if (scene.variables[i].name == name) return i;
    names += (i ? ", " : "") + scene.variables[i].name;
  }
  throw Error(Exit::usage, "--var " + name + ": " + scene.file.string() + " has " + names);
}

}  // namespace ocast
