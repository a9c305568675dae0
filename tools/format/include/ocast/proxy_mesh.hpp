// SPDX-License-Identifier: MIT
// The proxy artifact (ocast-proxy's output, kind "ocast-proxy"): a closed triangle mesh in
// lon/lat/depth as binary little-endian PLY: double lon, lat (degrees) and depth (m, positive
// down; negative = above the sea surface) per vertex, uchar-counted uint triangles with a uchar
// part (0 top, 1 bottom, 2 wall). Written by ocast-proxy, read by the scene loader. The
// renderers' double-shell baseline uses the same Mesh.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ocast {

struct Mesh {
  std::vector<double> lon, lat, depth;  // per vertex
  std::vector<std::uint32_t> indices;   // 3 per triangle
  std::vector<std::uint8_t> part;       // per triangle: 0 top, 1 bottom, 2 wall
  double lift_m = 0;                    // how far the top is pushed above the sea surface
  std::size_t vertices() const { return lon.size(); }
  std::size_t triangles() const { return part.size(); }
};

enum MeshPart : std::uint8_t { kTop = 0, kBottom = 1, kWall = 2 };

// The PLY bytes of a mesh (deterministic for equal meshes).
std::string encode_ply(const Mesh& mesh);
// The mesh as glTF 2.0 binary (.glb), for Cesium, Blender and three.js: float32 positions in
// metres in a local east-north-up frame at the mesh's centre on the sea surface, glTF's +Y up
// (x east, y up, z south), true depths (no exaggeration); one primitive per part (top, bottom,
// wall) with its own material. The frame (origin lon/lat, radius) and the 4x4 column-major
// matrix that takes it to Earth-centred, Earth-fixed metres are in the node's extras.ocast.
// Deterministic for equal meshes.
std::string encode_glb(const Mesh& mesh, double earth_radius_m);

// Where encode_glb_on puts a mesh: on the sphere (as encode_glb) or on the WGS84 ellipsoid that
// CesiumJS draws, at geodetic (lon, lat) and height -depth x exaggeration, for 3D Tiles content.
struct GlbPlacement {
  bool wgs84 = false;
  double earth_radius_m = 6371000.0;  // the sphere's radius (wgs84 false)
  double exaggeration = 1.0;          // depths and heights multiplied by this
  std::string generator = "OceanCast ocast-proxy";
  std::string name = "proxy volume";
  bool normals = false;                           // write smooth vertex normals (NORMAL)
  std::vector<std::array<float, 3>> colours;      // per vertex linear RGB (COLOR_0), or none
};
std::string encode_glb_on(const Mesh& mesh, const GlbPlacement& placement);
// The column-major 4x4 that takes the glb's positions, once turned z-up as 3D Tiles readers do
// (x east, y north, z up), to Earth-centred, Earth-fixed metres: a 3D Tiles tile's transform.
std::array<double, 16> glb_tile_transform(const Mesh& mesh, const GlbPlacement& placement);
// A glTF 2.0 binary container of a glTF document and its one buffer (chunks padded to 4 bytes).
std::string glb_container(const std::string& gltf_json, std::string bin);
// Earth-centred, Earth-fixed metres of geodetic lon, lat (degrees) and height (m) on WGS84.
std::array<double, 3> wgs84_ecef(double lon_deg, double lat_deg, double height_m);

// Reads a PLY in exactly the layout encode_ply writes; any other layout, a truncated file or a
// triangle indexing past the vertices is Error(input). `where` names it in messages.
Mesh read_ply(const std::filesystem::path& file, const std::string& where);

}  // namespace ocast
