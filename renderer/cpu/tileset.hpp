// SPDX-License-Identifier: MIT
// ocast-tiles: a scene as a 3D Tiles 1.1 voxel tileset for CesiumJS (3DTILES_content_voxels,
// glTF EXT_primitive_voxels content, implicit octree tiling with binary subtrees, a region
// bounding volume on WGS84) and the proxy mesh and seabed as glTF binary tiles in the same frame.
//
// The voxels are the scene's values as ocast-reference samples them (trilinear over the valid
// cells, the weights renormalized, the seabed rule) at each cell centre (or K x K points per
// cell with --subdivide K, so that the seabed rule draws the DEM's coast) and at uniform heights,
// because Cesium's ellipsoid voxels are uniform in longitude, latitude and height: the layers'
// uneven depths are resampled at the thinnest layer's interval.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "ocast/scene.hpp"
#include "options.hpp"

namespace ocast::render {

// The value the voxels hold where no water is within one cell (the schema's noData).
inline constexpr float kTilesNoData = -9999.0f;

struct TilesOptions {
  std::filesystem::path out;  // the tileset folder
  int levels = 1;             // octree levels (1: one tile)
  int max_heights = 256;      // the most uniform height samples
  int subdivide = 1;          // voxels per data cell side horizontally (K x K per cell)
  double exaggeration = 1.0;  // heights (and depths) multiplied by this
};

// One level of the voxel grid, x east (longitude), y north (latitude), z up (height): value at
// [(z * ny + y) * nx + x], valid in [0, 1] the fraction of water there (1 or 0 at the finest level).
struct VoxelLevel {
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> value, valid;
  std::size_t at(int x, int y, int z) const { return (static_cast<std::size_t>(z) * ny + y) * nx + x; }
};

struct VoxelGrid {
  // The grid's outer edges: degrees (east continuous from west) and height in true metres
  // (bottom < 0 = top); the finest level may extend beyond the data (east, north and down)
  // to a whole number of tiles, with noData there.
  double west = 0, south = 0, east = 0, north = 0, bottom_m = 0, top_m = 0;
  int data_nx = 0, data_ny = 0, data_nz = 0;  // the cells that hold data
  std::array<int, 3> tile{};                  // voxels per tile side, every level
  std::vector<VoxelLevel> levels;             // levels[0] the root (one tile) .. the finest
};

// The grid of variable `variable` of a loaded scene. Error(usage) when the levels do not fit
// (a padded grid past a pole, more tiles than cells).
VoxelGrid build_voxel_grid(const Scene& scene, std::size_t variable, const TilesOptions& o);

// Writes the tileset folder: tileset.json, tiles/L/X/Y/Z.glb, subtrees/0/0/0/0.subtree,
// surface/proxy.json and surface/seabed.json with their .glb (where the scene has them), and the
// descriptor ocast-tiles.json (kind "ocast-tiles") that the web viewer reads: variable, units,
// colour range, L, colormap, transfer function, exaggeration. Built in a temporary folder
// beside `o.out` and renamed over it. Error(output) when it cannot be written.
void write_tileset(const Scene& scene, std::size_t variable, const RenderOptions& render, const TilesOptions& o);

}  // namespace ocast::render
