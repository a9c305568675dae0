// SPDX-License-Identifier: MIT
#include "ocast/proxy_mesh.hpp"

#include <bit>
#include <cstring>
#include <fstream>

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

Mesh read_ply(const std::filesystem::path& file, const std::string& where) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(Exit::input, where + " cannot be opened");
  std::string line, head;
  std::size_t nv = 0, nf = 0;
  while (std::getline(in, line)) {
    if (line.rfind("element vertex ", 0) == 0) nv = std::stoul(line.substr(15));
    if (line.rfind("element face ", 0) == 0) nf = std::stoul(line.substr(13));
    if (line.rfind("comment", 0) != 0) head += line + "\n";
    if (line == "end_header") break;
    if (head.size() > 4096) break;
  }
  if (head != header(nv, nf)) throw Error(Exit::input, where + ": not the PLY layout ocast-proxy writes");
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
