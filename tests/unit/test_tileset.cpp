// SPDX-License-Identifier: MIT
// ocast-tiles' voxel grid against the reference's sampling it is built from: a field linear in
// depth and in longitude with one land column, resampled at uniform heights; the fill next to
// water, noData beyond it, the coarser levels' averages and the grid padded to whole tiles.
#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"
#include "ocast/error.hpp"
#include "tileset.hpp"

using namespace ocast;
using namespace ocast::render;

namespace {

// 6 x 4 cells of 0.5 degrees at 10-12N, 110-113E, levels 0, 10, 30, 60 m; value = depth + lon;
// cell (2, 1) is land (every layer missing); below 30 m cell (4, 2) is missing (a seabed).
Scene small_scene() {
  Scene s;
  s.lon = {110.25, 0.5, 6};
  s.lat = {10.25, 0.5, 4};
  s.region = s.data = {110, 10, 113, 12};
  s.depths_m = {0, 10, 30, 60};
  Variable v;
  v.name = "t";
  v.units = "degC";
  v.range_min = 0, v.range_max = 200;
  for (std::size_t k = 0; k < s.depths_m.size(); ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 6; ++i) {
        const bool land = (i == 2 && j == 1) || (i == 4 && j == 2 && s.depths_m[k] > 30);
        v.values.push_back(static_cast<float>(s.depths_m[k] + s.lon.value(i)));
        v.valid.push_back(land ? 0 : 1);
      }
  s.variables.push_back(v);
  return s;
}

}  // namespace

TEST(Tileset, VoxelsAreTheReferenceSamplesAtUniformHeights) {
  const Scene s = small_scene();
  TilesOptions o;
  const VoxelGrid g = build_voxel_grid(s, 0, o);
  // Thinnest layer 10 m over 60 m: 6 heights of 10 m, voxel z = 0 the deepest (55 m).
  ASSERT_EQ(g.levels.size(), 1u);
  const VoxelLevel& l = g.levels[0];
  EXPECT_EQ(l.nx, 6);
  EXPECT_EQ(l.ny, 4);
  EXPECT_EQ(l.nz, 6);
  EXPECT_DOUBLE_EQ(g.bottom_m, -60.0);
  RenderOptions ro;
  const Reference ref(s, ro);
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 6; ++x) {
        const double depth = 60 - (z + 0.5) * 10;
        double v = 0;
        const bool water = ref.sample_at(s.lon.value(x), s.lat.value(y), depth, v);
        const std::size_t at = l.at(x, y, z);
        EXPECT_EQ(l.valid[at] > 0, water) << x << " " << y << " " << z;
        if (water) {
          EXPECT_NEAR(l.value[at], v, 1e-4);
          // Linear in depth between the layers; under the missing layer of (4, 2) the layer above's value.
          const double expect = (x == 4 && y == 2 && depth > 30) ? 30 + s.lon.value(x) : depth + s.lon.value(x);
          EXPECT_NEAR(l.value[at], expect, 1e-4);
        }
      }
  // The land column takes the mean of its water neighbours (26-neighbourhood): at the top, the
  // 16 voxels of z 4-5 around it (the column itself is land in both), all water.
  EXPECT_FALSE(l.valid[l.at(2, 1, 5)] > 0);
  double sum = 0;
  int n = 0;
  for (int z = 4; z <= 5; ++z)
    for (int y = 0; y <= 2; ++y)
      for (int x = 1; x <= 3; ++x)
        if (!(x == 2 && y == 1)) sum += (60 - (z + 0.5) * 10) + s.lon.value(x), ++n;
  EXPECT_EQ(n, 16);
  EXPECT_NEAR(l.value[l.at(2, 1, 5)], sum / n, 1e-4);
}

TEST(Tileset, NoDataBeyondOneVoxelFromWaterAndCoarserLevelsAverage) {
  Scene s = small_scene();
  // Make the two western columns land everywhere: x = 0 is then two voxels from water.
  Variable& v = s.variables[0];
  for (std::size_t k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 2; ++i) v.valid[(k * 4 + j) * 6 + i] = 0;
  TilesOptions o;
  o.levels = 2;
  const VoxelGrid g = build_voxel_grid(s, 0, o);
  ASSERT_EQ(g.levels.size(), 2u);
  // Tiles of 3 x 2 x 3 voxels: the finest level 6 x 4 x 6 fills two per axis exactly.
  EXPECT_EQ(g.tile, (std::array<int, 3>{3, 2, 3}));
  const VoxelLevel& f = g.levels[1];
  EXPECT_EQ(f.value[f.at(0, 0, 3)], kTilesNoData);
  EXPECT_EQ(f.valid[f.at(0, 0, 3)], 0.0f);
  EXPECT_NE(f.value[f.at(1, 0, 3)], kTilesNoData);  // next to water at x = 2
  const VoxelLevel& c = g.levels[0];
  EXPECT_EQ(c.nx, 3);
  EXPECT_EQ(c.ny, 2);
  EXPECT_EQ(c.nz, 3);
  // Coarse voxel (1, 0, 2) is fine x 2-3, y 0-1, z 4-5, which holds the land cell (2, 1) twice:
  // water fraction 6/8, value the mean of the six water voxels.
  double sum = 0, w = 0;
  for (int k = 0; k < 8; ++k) {
    const std::size_t at = f.at(2 + (k & 1), k >> 1 & 1, 4 + (k >> 2));
    if (f.valid[at] > 0) sum += f.value[at], w += 1;
  }
  EXPECT_EQ(w, 6);
  EXPECT_FLOAT_EQ(c.valid[c.at(1, 0, 2)], 0.75f);
  EXPECT_NEAR(c.value[c.at(1, 0, 2)], sum / w, 1e-4);
  // Coarse (0, 0, 2) is fine x 0-1: all land, two voxels from water at x = 2? x = 1 is next to
  // water, but the coarse level fills from its own neighbours: coarse x = 1 has water.
  EXPECT_FLOAT_EQ(c.valid[c.at(0, 0, 2)], 0.0f);
  EXPECT_NE(c.value[c.at(0, 0, 2)], kTilesNoData);
}

TEST(Tileset, LevelsPadTheGridToWholeTilesAndRefusePastThePole) {
  Scene s = small_scene();
  TilesOptions o;
  o.levels = 3;  // 4 tiles per axis: 6 -> 2 x 4 = 8 voxels, 4 -> 1 per tile: refused (fewer than 2)
  EXPECT_THROW(build_voxel_grid(s, 0, o), Error);
  o.subdivide = 2;  // 12 x 8 x 6 voxels of data: tiles 3 x 2 x 2, the grid 12 x 8 x 8, 20 m deeper
  const VoxelGrid g = build_voxel_grid(s, 0, o);
  EXPECT_EQ(g.tile, (std::array<int, 3>{3, 2, 2}));
  EXPECT_EQ(g.levels.back().nz, 8);
  EXPECT_DOUBLE_EQ(g.bottom_m, -80.0);
  EXPECT_DOUBLE_EQ(g.east, 113.0);
  const VoxelLevel& f = g.levels.back();
  EXPECT_EQ(f.valid[f.at(5, 3, 0)], 0.0f);  // the padding below the data
  EXPECT_EQ(f.value[f.at(5, 3, 0)], kTilesNoData);
  EXPECT_EQ(f.valid[f.at(5, 3, 2)], 1.0f);  // the deepest data voxel (55 m)
  // Three rows up to the pole (88.5-90N): two tiles of two rows would reach 90.5N.
  s.lat = {88.75, 0.5, 3};
  s.data = {110, 88.5, 113, 90};
  o.levels = 2, o.subdivide = 1;
  EXPECT_THROW(build_voxel_grid(s, 0, o), Error);
  o.levels = 1;
  EXPECT_DOUBLE_EQ(build_voxel_grid(s, 0, o).north, 90.0);
}
