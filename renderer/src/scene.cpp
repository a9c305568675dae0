// SPDX-License-Identifier: MIT
#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "geo.hpp"
#include "ocast/error.hpp"
#include "ocast/format.hpp"
#include "png_io.hpp"

namespace ocast::render {
namespace fs = std::filesystem;

namespace {

Axis axis_of(const json& a) { return {a.at("first").get<double>(), a.at("step").get<double>(), a.at("count").get<int>()}; }

// Reads a texture referenced at JSON path `where` and checks its size against the descriptor.
Image texture_image(const Scene& s, const json& tex, const std::string& where) {
  const fs::path file = s.file.parent_path() / tex.at("path").get<std::string>();
  if (!fs::exists(file)) throw Error(Exit::input, s.file.string() + ": " + where + ".path: " + file.string() + " does not exist");
  Image img = read_png_rgba(file);
  const int w = tex.at("width").get<int>(), h = tex.at("height").get<int>();
  if (img.width != w || img.height != h)
    throw Error(Exit::descriptor, s.file.string() + ": " + where + ": " + file.string() + " is " + std::to_string(img.width) +
                                      "x" + std::to_string(img.height) + ", the descriptor says " + std::to_string(w) + "x" +
                                      std::to_string(h));
  return img;
}

double decode(const std::uint8_t* p, double lo, double hi) { return decode_rgb24({p[0], p[1], p[2]}, lo, hi); }

Variable load_variable(const Scene& s, const json& entry, std::size_t index) {
  const std::string where = "variables[" + std::to_string(index) + "].pack";
  const json& pack = entry.at("pack");
  const json& tex = pack.at("texture");
  Variable v;
  v.name = pack.at("variable").at("name").get<std::string>();
  v.units = pack.at("variable").at("units").get<std::string>();
  v.long_name = pack.at("variable").at("long_name").get<std::string>();
  v.tex_min = tex.at("min").get<double>();
  v.tex_max = tex.at("max").get<double>();
  v.range_min = v.tex_min;
  v.range_max = v.tex_max;
  if (entry.contains("stats")) {
    const json& st = entry.at("stats");
    v.range_min = st.at("min").get<double>();
    v.range_max = st.at("max").get<double>();
    v.stats_L = st.at("nonlinear").at("L").get<double>();
  }
  // A constant field has no range to map: give it one so that V = 0 everywhere.
  if (!(v.range_max > v.range_min)) v.range_max = v.range_min + 1.0;
  const int tw = tex.at("tile_width").get<int>(), th = tex.at("tile_height").get<int>();
  const int cols = tex.at("columns").get<int>(), layers = tex.at("layers").get<int>();
  if (tw != s.lon.count || th != s.lat.count || layers != static_cast<int>(s.depths_m.size()))
    throw Error(Exit::descriptor, s.file.string() + ": " + where + ".texture: tiles of " + std::to_string(tw) + "x" +
                                      std::to_string(th) + "x" + std::to_string(layers) + " do not match the grid");
  const Image img = texture_image(s, tex, where + ".texture");
  const std::size_t plane = static_cast<std::size_t>(tw) * th;
  v.values.assign(plane * layers, static_cast<float>(v.tex_min));
  v.valid.assign(plane * layers, 0);
  const bool north_first = s.lat.step < 0;
  for (int k = 0; k < layers; ++k) {
    const int x0 = (k % cols) * tw, y0 = (k / cols) * th;
    for (int row = 0; row < th; ++row) {
      const int j = north_first ? row : th - 1 - row;
      for (int i = 0; i < tw; ++i) {
        const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y0 + row) * img.width + x0 + i) * 4];
        const std::size_t at = k * plane + static_cast<std::size_t>(j) * tw + i;
        if (p[3] == 0) continue;
        v.values[at] = static_cast<float>(decode(p, v.tex_min, v.tex_max));
        v.valid[at] = 1;
      }
    }
  }
  return v;
}

Dem load_dem(const Scene& s, const json& dem) {
  Dem d;
  d.lon = axis_of(dem.at("grid").at("lon"));
  d.lat = axis_of(dem.at("grid").at("lat"));
  const json& tex = dem.at("texture");
  const Image img = texture_image(s, tex, "dem.texture");
  const double lo = tex.at("min").get<double>(), hi = tex.at("max").get<double>();
  d.elevation_m.assign(static_cast<std::size_t>(img.width) * img.height, -11000.0f);
  const bool north_first = d.lat.step < 0;
  for (int row = 0; row < img.height; ++row) {
    const int j = north_first ? row : img.height - 1 - row;
    for (int i = 0; i < img.width; ++i) {
      const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(row) * img.width + i) * 4];
      if (p[3] != 0) d.elevation_m[static_cast<std::size_t>(j) * img.width + i] = static_cast<float>(decode(p, lo, hi));
    }
  }
  return d;
}

// Reads the PLY that ocast-proxy writes (binary little endian, double lon/lat/depth, uchar-counted
// uint faces with a uchar part). Any other layout is refused.
Mesh load_ply(const Scene& s, const json& proxy) {
  const fs::path file = s.file.parent_path() / proxy.at("mesh").at("path").get<std::string>();
  const std::string where = s.file.string() + ": proxy.mesh.path: " + file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(Exit::input, where + " cannot be opened");
  std::string line, header;
  std::size_t nv = 0, nf = 0;
  while (std::getline(in, line)) {
    if (line.rfind("element vertex ", 0) == 0) nv = std::stoul(line.substr(15));
    if (line.rfind("element face ", 0) == 0) nf = std::stoul(line.substr(13));
    if (line.rfind("comment", 0) != 0) header += line + "\n";
    if (line == "end_header") break;
    if (header.size() > 4096) break;
  }
  const std::string expected = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) +
                               "\nproperty double lon\nproperty double lat\nproperty double depth\nelement face " +
                               std::to_string(nf) + "\nproperty list uchar uint vertex_indices\nproperty uchar part\nend_header\n";
  if (header != expected) throw Error(Exit::input, where + ": not the PLY layout ocast-proxy writes");
  const json& mesh = proxy.at("mesh");
  if (nv != mesh.at("vertices").get<std::size_t>() || nf != mesh.at("triangles").get<std::size_t>())
    throw Error(Exit::descriptor, where + ": " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                      " faces, the descriptor says otherwise");
  Mesh m;
  m.lift_m = proxy.at("lift_m").get<double>();
  std::vector<double> xyz(nv * 3);
  in.read(reinterpret_cast<char*>(xyz.data()), static_cast<std::streamsize>(xyz.size() * sizeof(double)));
  for (std::size_t v = 0; v < nv; ++v) {
    m.lon.push_back(xyz[3 * v]);
    m.lat.push_back(xyz[3 * v + 1]);
    m.depth.push_back(xyz[3 * v + 2]);
  }
  std::vector<char> faces(nf * 14);
  in.read(faces.data(), static_cast<std::streamsize>(faces.size()));
  if (!in) throw Error(Exit::input, where + ": truncated");
  for (std::size_t f = 0; f < nf; ++f) {
    const char* p = &faces[f * 14];
    if (static_cast<unsigned char>(p[0]) != 3) throw Error(Exit::input, where + ": face " + std::to_string(f) + " is not a triangle");
    std::uint32_t idx[3];
    std::memcpy(idx, p + 1, sizeof idx);
    for (std::uint32_t i : idx) {
      if (i >= nv) throw Error(Exit::input, where + ": face " + std::to_string(f) + " indexes past the vertices");
      m.indices.push_back(i);
    }
    m.part.push_back(static_cast<std::uint8_t>(p[13]));
  }
  return m;
}

}  // namespace

double Scene::min_interval() const {
  double m = depths_m.size() > 1 ? depths_m[1] - depths_m[0] : std::max(depths_m[0], 1.0);
  for (std::size_t k = 1; k + 1 < depths_m.size(); ++k) m = std::min(m, depths_m[k + 1] - depths_m[k]);
  return m;
}

double Scene::cell_extent_m(double lat_deg) const {
  const double dx = std::fabs(lon.step) * kPi / 180 * earth_radius_m * std::cos(radians(lat_deg));
  const double dy = std::fabs(lat.step) * kPi / 180 * earth_radius_m;
  return std::min(dx, dy);
}

Scene load_scene(const fs::path& manifest) {
  Scene s;
  s.file = manifest;
  const json doc = read_json_file(manifest);
  validate_document(doc, manifest.string(), "ocast-scene");
  const json& r = doc.at("region");
  s.west = r.at("west").get<double>();
  s.south = r.at("south").get<double>();
  s.east = r.at("east").get<double>();
  s.north = r.at("north").get<double>();
  if (s.east <= s.west) s.east += 360;
  s.lon = axis_of(doc.at("grid").at("lon"));
  s.lat = axis_of(doc.at("grid").at("lat"));
  if (s.lon.count < 2 || s.lat.count < 2)
    throw Error(Exit::descriptor, manifest.string() + ": grid: the renderer needs at least 2x2 cells");
  s.depths_m = doc.at("grid").at("depths_m").get<std::vector<double>>();
  {
    const double a = s.lon.first, b = s.lon.at(s.lon.count - 1), c = s.lat.first, d = s.lat.at(s.lat.count - 1);
    const double hx = std::fabs(s.lon.step) / 2, hy = std::fabs(s.lat.step) / 2;
    s.data_west = std::min(a, b) - hx;
    s.data_east = std::max(a, b) + hx;
    s.data_south = std::max(-90.0, std::min(c, d) - hy);
    s.data_north = std::min(90.0, std::max(c, d) + hy);
  }
  const auto& vars = doc.at("variables");
  for (std::size_t i = 0; i < vars.size(); ++i) s.variables.push_back(load_variable(s, vars[i], i));

  const json& did = doc.at("depthid").at("texture");
  const Image dimg = texture_image(s, did, "depthid.texture");
  s.depthid_resolution_m = did.at("resolution_m").get<double>();
  const double unit = did.at("interval_unit_m").get<double>();
  for (int t = 0; t < dimg.width; ++t) {
    const std::uint8_t* p = &dimg.rgba[static_cast<std::size_t>(t) * 4];
    if (p[0] >= s.depths_m.size())
      throw Error(Exit::descriptor, manifest.string() + ": depthid.texture: texel " + std::to_string(t) + " names layer " +
                                        std::to_string(p[0]) + " of " + std::to_string(s.depths_m.size()));
    s.depthid_layer.push_back(p[0]);
    s.depthid_interval_m.push_back(static_cast<float>((p[1] * 256 + p[2]) * unit));
  }
  if (doc.contains("dem")) s.dem = load_dem(s, doc.at("dem"));
  if (doc.contains("proxy")) {
    s.proxy = load_ply(s, doc.at("proxy"));
    s.earth_radius_m = doc.at("proxy").at("earth_radius_m").get<double>();
  }
  return s;
}

std::size_t find_variable(const Scene& scene, const std::string& name) {
  if (name.empty()) return 0;
  std::string names;
  for (std::size_t i = 0; i < scene.variables.size(); ++i) {
    if (scene.variables[i].name == name) return i;
    names += (i ? ", " : "") + scene.variables[i].name;
  }
  throw Error(Exit::usage, "--var " + name + ": " + scene.file.string() + " has " + names);
}

Camera default_camera(const Scene& scene_) {
  Camera c;
  c.lon = (scene_.west + scene_.east) / 2;
  c.lat = (scene_.south + scene_.north) / 2;
  const double ew = (scene_.east - scene_.west) * std::cos(radians(c.lat)), ns = scene_.north - scene_.south;
  const double extent = radians(std::max(ew * 9.0 / 16.0, ns)) * scene_.earth_radius_m;
  c.range_m = extent / (2 * std::tan(radians(c.fov_y_deg) / 2)) * 1.15;
  c.pitch = 30;
  return c;
}

Mesh shell_mesh(const Scene& s, int n) {
  Mesh m;
  const double w = s.data_west, e = s.data_east, so = s.data_south, no = s.data_north;
  // Lift the top so that the flat triangles stay above the sphere: the sagitta of a cell diagonal.
  const double diag = std::hypot((e - w) / n * std::cos(radians(std::min(std::fabs(so), std::fabs(no)))), (no - so) / n);
  m.lift_m = s.earth_radius_m * (1 - std::cos(radians(diag) / 2)) * 1.05;
  auto vertex = [&](double lon, double lat, double depth) {
    m.lon.push_back(lon);
    m.lat.push_back(lat);
    m.depth.push_back(depth);
    return static_cast<std::uint32_t>(m.lon.size() - 1);
  };
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, std::uint8_t part) {
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    m.part.insert(m.part.end(), {part, part});
  };
  const double depth[2] = {-m.lift_m, s.depth_max()};
  std::vector<std::uint32_t> grid[2];
  for (int layer = 0; layer < 2; ++layer)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) grid[layer].push_back(vertex(w + (e - w) * i / n, so + (no - so) * j / n, depth[layer]));
  auto at = [&](int layer, int i, int j) { return grid[layer][j * (n + 1) + i]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      quad(at(0, i, j), at(0, i + 1, j), at(0, i + 1, j + 1), at(0, i, j + 1), 0);  // top, seen from above
      quad(at(1, i, j), at(1, i, j + 1), at(1, i + 1, j + 1), at(1, i + 1, j), 1);  // bottom, seen from below
    }
  for (int i = 0; i < n; ++i) {
    quad(at(0, i + 1, 0), at(0, i, 0), at(1, i, 0), at(1, i + 1, 0), 2);          // south wall
    quad(at(0, i, n), at(0, i + 1, n), at(1, i + 1, n), at(1, i, n), 2);          // north wall
    quad(at(0, 0, i), at(0, 0, i + 1), at(1, 0, i + 1), at(1, 0, i), 2);          // west wall
    quad(at(0, n, i + 1), at(0, n, i), at(1, n, i), at(1, n, i + 1), 2);          // east wall
  }
  return m;
}

}  // namespace ocast::render
