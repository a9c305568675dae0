// SPDX-License-Identifier: MIT
#include "ocast/proxy_mesh.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "ocast/document.hpp"
#include "ocast/earth.hpp"
#include "ocast/error.hpp"

namespace ocast {
namespace {

static_assert(std::endian::native == std::endian::little, "the PLY codec assumes a little-endian host");

constexpr const char* kComment = "comment OceanCast proxy volume: lon and lat in degrees, depth in metres positive down\n";

// The header for nv vertices and nf faces, without its comment line.
std::string header(std::size_t nv, std::size_t nf) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) +
         "\nproperty double lon\nproperty double lat\nproperty double depth\nelement face " + std::to_string(nf) +
         "\nproperty list uchar uint vertex_indices\nproperty uchar part\nend_header\n";
}

void put(std::string& s, const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); }

}  // namespace

std::string encode_ply(const Mesh& m) {
  std::string h = header(m.vertices(), m.triangles());
  std::string ply = h.substr(0, h.find("element vertex")) + kComment + h.substr(h.find("element vertex"));
  for (std::size_t v = 0; v < m.vertices(); ++v) {
    const double xyz[3] = {m.lon[v], m.lat[v], m.depth[v]};
    put(ply, xyz, sizeof xyz);
  }
  for (std::size_t f = 0; f < m.triangles(); ++f) {
    const std::uint8_t three = 3;
    put(ply, &three, 1);
    put(ply, &m.indices[3 * f], 3 * sizeof(std::uint32_t));
    put(ply, &m.part[f], 1);
  }
  return ply;
}

namespace {

// The local frame of encode_glb: origin on the surface at (lon0, lat0), east, north, up
// (on the sphere, or WGS84's geodetic ones).
struct EnuFrame {
  double lon0 = 0, lat0 = 0, radius = kEarthRadius;
  std::array<double, 3> origin{}, east{}, north{}, up{};
};

EnuFrame enu_frame(const Mesh& m, const GlbPlacement& g) {
  EnuFrame f;
  f.radius = g.earth_radius_m;
  const auto [lo, hi] = std::minmax_element(m.lon.begin(), m.lon.end());
  const auto [so, no] = std::minmax_element(m.lat.begin(), m.lat.end());
  f.lon0 = (*lo + *hi) / 2;  // mesh longitudes are continuous (the proxy's frame), so this is the middle
  f.lat0 = (*so + *no) / 2;
  const double l = radians(f.lon0), p = radians(f.lat0);
  f.east = {-std::sin(l), std::cos(l), 0};
  f.north = {-std::sin(p) * std::cos(l), -std::sin(p) * std::sin(l), std::cos(p)};
  f.up = {std::cos(p) * std::cos(l), std::cos(p) * std::sin(l), std::sin(p)};  // the geodetic normal on WGS84 too
  if (g.wgs84) f.origin = wgs84_ecef(f.lon0, f.lat0, 0);
  else
    for (int k = 0; k < 3; ++k) f.origin[k] = f.radius * f.up[k];
  return f;
}

// glTF (x, y, z) = (east, up, -north) of vertex v, in metres from the frame's origin.
std::array<float, 3> gltf_position(const Mesh& m, std::size_t v, const EnuFrame& f, const GlbPlacement& g) {
  std::array<double, 3> P;
  if (g.wgs84) {
    P = wgs84_ecef(m.lon[v], m.lat[v], -m.depth[v] * g.exaggeration);
  } else {
    const double r = f.radius - m.depth[v] * g.exaggeration, l = radians(m.lon[v]), p = radians(m.lat[v]);
    P = {r * std::cos(p) * std::cos(l), r * std::cos(p) * std::sin(l), r * std::sin(p)};
  }
  for (int k = 0; k < 3; ++k) P[k] -= f.origin[k];
  auto dotp = [&](const std::array<double, 3>& a) { return P[0] * a[0] + P[1] * a[1] + P[2] * a[2]; };
  return {static_cast<float>(dotp(f.east)), static_cast<float>(dotp(f.up)), static_cast<float>(-dotp(f.north))};
}

// Column-major 4x4 taking local coordinates along axes a, b, c to ECEF metres.
std::array<double, 16> frame_matrix(const EnuFrame& f, const std::array<double, 3>& a, const std::array<double, 3>& b,
                                    const std::array<double, 3>& c) {
  std::array<double, 16> m{};
  const std::array<double, 3>* axes[3] = {&a, &b, &c};
  for (int col = 0; col < 3; ++col)
    for (int k = 0; k < 3; ++k) m[4 * col + k] = (*axes[col])[k];
  for (int k = 0; k < 3; ++k) m[12 + k] = f.origin[k];
  m[15] = 1;
  return m;
}

// Column-major 4x4 taking glTF local coordinates (east, up, -north) to ECEF metres.
json enu_to_ecef(const EnuFrame& f) {
  const std::array<double, 3> south{-f.north[0], -f.north[1], -f.north[2]};
  const auto m = frame_matrix(f, f.east, f.up, south);
  return json(std::vector<double>(m.begin(), m.end()));
}

void pad(std::string& s, char c) {
  while (s.size() % 4) s.push_back(c);
}

}  // namespace

std::array<double, 3> wgs84_ecef(double lon_deg, double lat_deg, double height_m) {
  constexpr double a = 6378137.0, fl = 1 / 298.257223563, e2 = fl * (2 - fl);
  const double l = radians(lon_deg), p = radians(lat_deg);
  const double N = a / std::sqrt(1 - e2 * std::sin(p) * std::sin(p));
  return {(N + height_m) * std::cos(p) * std::cos(l), (N + height_m) * std::cos(p) * std::sin(l), (N * (1 - e2) + height_m) * std::sin(p)};
}

std::array<double, 16> glb_tile_transform(const Mesh& m, const GlbPlacement& g) {
  const EnuFrame f = enu_frame(m, g);
  return frame_matrix(f, f.east, f.north, f.up);
}

std::string encode_glb(const Mesh& m, double earth_radius_m) {
  GlbPlacement g;
  g.earth_radius_m = earth_radius_m;
  return encode_glb_on(m, g);
}

std::string encode_glb_on(const Mesh& m, const GlbPlacement& g) {
  if (m.vertices() == 0 || m.triangles() == 0) throw Error(Exit::geometry, "glTF: the mesh is empty");
  const EnuFrame f = enu_frame(m, g);
  std::string bin;
  std::array<float, 3> lo{}, hi{};
  lo.fill(std::numeric_limits<float>::max());
  hi.fill(std::numeric_limits<float>::lowest());
  for (std::size_t v = 0; v < m.vertices(); ++v) {
    const auto p = gltf_position(m, v, f, g);
    put(bin, p.data(), sizeof p);
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  json views = json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bin.size()}, {"target", 34962}}});
  json accessors = json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", m.vertices()}, {"type", "VEC3"},
                                 {"min", {lo[0], lo[1], lo[2]}}, {"max", {hi[0], hi[1], hi[2]}}}});
  json attributes = {{"POSITION", 0}};
  // A float VEC3 vertex attribute after the positions.
  auto vertex_vec3 = [&](const char* semantic, const std::vector<std::array<float, 3>>& v) {
    const std::size_t start = bin.size();
    for (const auto& x : v) put(bin, x.data(), sizeof x);
    views.push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", bin.size() - start}, {"target", 34962}});
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", 5126}, {"count", v.size()}, {"type", "VEC3"}});
    attributes[semantic] = accessors.size() - 1;
  };
  if (g.normals) {
    // Area-weighted vertex normals of the triangles, in the glTF frame.
    std::vector<std::array<float, 3>> p(m.vertices());
    for (std::size_t v = 0; v < m.vertices(); ++v) p[v] = gltf_position(m, v, f, g);
    std::vector<std::array<double, 3>> n(m.vertices(), {0, 0, 0});
    for (std::size_t t = 0; t < m.triangles(); ++t) {
      const auto& a = p[m.indices[3 * t]], &b = p[m.indices[3 * t + 1]], &c = p[m.indices[3 * t + 2]];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const double x[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) n[m.indices[3 * t + k]][j] += x[j];
    }
    std::vector<std::array<float, 3>> unit(m.vertices(), {0, 1, 0});
    for (std::size_t v = 0; v < m.vertices(); ++v) {
      const double len = std::sqrt(n[v][0] * n[v][0] + n[v][1] * n[v][1] + n[v][2] * n[v][2]);
      if (len > 0) unit[v] = {static_cast<float>(n[v][0] / len), static_cast<float>(n[v][1] / len), static_cast<float>(n[v][2] / len)};
    }
    vertex_vec3("NORMAL", unit);
  }
  const bool coloured = g.colours.size() == m.vertices();
  if (coloured) vertex_vec3("COLOR_0", g.colours);
  json primitives = json::array();
  const char* names[3] = {"top", "bottom", "wall"};
  for (std::uint8_t part : {kTop, kBottom, kWall}) {
    const std::size_t start = bin.size();
    std::size_t count = 0;
    for (std::size_t t = 0; t < m.triangles(); ++t)
      if (m.part[t] == part) put(bin, &m.indices[3 * t], 3 * sizeof(std::uint32_t)), count += 3;
    if (count == 0) continue;
    views.push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", bin.size() - start}, {"target", 34963}});
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", 5125}, {"count", count}, {"type", "SCALAR"}});
    primitives.push_back({{"attributes", attributes}, {"indices", accessors.size() - 1}, {"material", part}, {"mode", 4},
                          {"extras", {{"part", names[part]}}}});
  }
  auto material = [](const char* name, double r, double g, double b, double a) {
    json mat = {{"name", name}, {"doubleSided", true}, {"pbrMetallicRoughness", {{"baseColorFactor", {r, g, b, a}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}};
    if (a < 1) mat["alphaMode"] = "BLEND";
    return mat;
  };
  json frame_note = {{"origin_lon", f.lon0}, {"origin_lat", f.lat0}, {"enu_to_ecef", enu_to_ecef(f)}};
  if (g.wgs84) {
    frame_note["frame"] = "local east-north-up on WGS84 at (origin_lon, origin_lat); glTF x east, y up, z south; metres";
    frame_note["exaggeration"] = g.exaggeration;
  } else {
    frame_note["frame"] = "local east-north-up on the sphere at (origin_lon, origin_lat); glTF x east, y up, z south; metres";
    frame_note["earth_radius_m"] = f.radius;
  }
  json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", g.generator}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"name", "ocast-proxy"}, {"mesh", 0},
                  {"extras", {{"ocast", frame_note}}}}}},
      {"meshes", {{{"name", g.name}, {"primitives", primitives}}}},
      {"materials", {material("sea surface (top)", 0.55, 0.75, 0.95, 0.5),
                     coloured ? material("bottom (vertex colours)", 1.0, 1.0, 1.0, 1.0) : material("bottom", 0.45, 0.38, 0.30, 1.0),
                     material("wall", 0.6, 0.6, 0.65, 1.0)}},
      {"buffers", {{{"byteLength", bin.size()}}}},
      {"bufferViews", views},
      {"accessors", accessors},
  };
  return glb_container(gltf.dump(), std::move(bin));
}

std::string glb_container(const std::string& gltf_json, std::string bin) {
  std::string js = gltf_json;
  pad(js, ' ');
  pad(bin, '\0');
  std::string glb;
  auto u32 = [&](std::uint32_t x) { put(glb, &x, 4); };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + bin.size()));
  u32(static_cast<std::uint32_t>(js.size()));
  u32(0x4E4F534A);  // "JSON"
  glb += js;
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942);  // "BIN\0"
  glb += bin;
  return glb;
}

Mesh read_ply(const std::filesystem::path& file, const std::string& where) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(Exit::input, where + " cannot be opened");
  std::string line, head;
  std::size_t nv = 0, nf = 0;
  // A count as the header writes it: decimal digits only (a malformed one fails the layout check).
  auto count = [](const std::string& text) {
    if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos) return std::size_t{0};
    return static_cast<std::size_t>(std::stoull(text));
  };
  while (std::getline(in, line)) {
    if (line.rfind("element vertex ", 0) == 0) nv = count(line.substr(15));
    if (line.rfind("element face ", 0) == 0) nf = count(line.substr(13));
    if (line.rfind("comment", 0) != 0) head += line + "\n";
    if (line == "end_header") break;
    if (head.size() > 4096) break;
  }
  if (head != header(nv, nf)) throw Error(Exit::input, where + ": not the PLY layout ocast-proxy writes");
  // The counts must match the file's size before anything is allocated from them (a header may lie).
  const auto body_start = static_cast<std::uintmax_t>(in.tellg());
  std::error_code size_error;
  const std::uintmax_t file_size = std::filesystem::file_size(file, size_error);
  if (size_error || file_size < body_start || file_size - body_start != nv * 24 + nf * 14)
    throw Error(Exit::input, where + ": truncated or padded: the header gives " + std::to_string(nv) + " vertices and " +
                                 std::to_string(nf) + " faces, " + std::to_string(nv * 24 + nf * 14) + " bytes after it");
  Mesh m;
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

}  // namespace ocast
