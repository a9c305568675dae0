// SPDX-License-Identifier: MIT
// Bricks (renderer/cpu/bricks.hpp): what a brick holds against the cells it is made of, and
// which bricks a view asks for against the camera's distance and the pool's size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "bricks.hpp"

using namespace ocast;
using namespace ocast::render;

namespace {

// nx x ny cells of 0.1 degree from 100E 0N, two layers; value = i + 1000 j + 1e6 k, land where
// (i + j) % 7 == 0 (a checkerboard of gaps, so that block means and masks can be told apart).
Scene grid_scene(int nx, int ny) {
  Scene s;
  s.lon = {100.05, 0.1, static_cast<std::size_t>(nx)};
  s.lat = {0.05, 0.1, static_cast<std::size_t>(ny)};
  s.region = s.data = {100, 0, 100 + 0.1 * nx, 0.1 * ny};
  s.depths_m = {0, 100};
  Variable v;
  v.name = "t";
  v.tex_min = 0;
  v.tex_max = 3e6;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        v.values.push_back(static_cast<float>(i + 1000.0 * j + 1e6 * k));
        v.valid.push_back((i + j) % 7 != 0);
      }
  s.variables.push_back(v);
  return s;
}

constexpr int kSide = kBrick + 2;

// Texel (s, t) of layer k as (value in the variable's units, valid).
std::pair<double, bool> texel(const std::vector<std::uint16_t>& rg, const Variable& v, int s, int t, int k) {
  const std::size_t at = 2 * ((static_cast<std::size_t>(k) * kSide + t) * kSide + s);
  return {v.tex_min + rg[at] / 65535.0 * (v.tex_max - v.tex_min), rg[at + 1] == 65535};
}

}  // namespace

TEST(Bricks, LevelZeroHoldsItsCellsAndABorderClampedAtTheGridEdge) {
  const Scene s = grid_scene(70, 40);
  const Variable& v = s.variables[0];
  const std::vector<std::uint16_t> rg = brick_texels(v, 70, 40, {0, 1, 0});
  ASSERT_EQ(rg.size(), 2u * kSide * kSide * 2);
  const double q = (v.tex_max - v.tex_min) / 65535.0;  // one 16-bit step
  // Texel (1 + c, 1 + r) is cell (32 + c, r); texel 0 in x is cell 31 (the border), in y the
  // grid's first row again (clamped); the last texels past column 63 and row 39 clamp too.
  for (auto [sx, ty, i, j] : {std::array<int, 4>{1, 1, 32, 0}, {5, 9, 36, 8}, {0, 3, 31, 2}, {4, 0, 35, 0}, {33, 33, 64, 32}, {20, 33, 51, 32},
                              {33, 20, 64, 19}}) {
    for (int k = 0; k < 2; ++k) {
      const auto [value, valid] = texel(rg, v, sx, ty, k);
      const bool expect_valid = (i + j) % 7 != 0;
      EXPECT_EQ(valid, expect_valid) << sx << "," << ty;
      if (expect_valid) {
        EXPECT_NEAR(value, i + 1000.0 * j + 1e6 * k, q) << sx << "," << ty << " layer " << k;
      }
    }
  }
  // Past the grid's last column (69) and row (39), the edge cells again: brick (2, 1) starts at
  // column 64 and row 32, so its texel 1 + 5 is column 69 and 1 + 6 would be 70; 1 + 7 is row 39.
  const std::vector<std::uint16_t> edge = brick_texels(v, 70, 40, {0, 2, 1});
  EXPECT_EQ(texel(edge, v, 7, 3, 0), texel(edge, v, 6, 3, 0));
  EXPECT_EQ(texel(edge, v, 3, 9, 1), texel(edge, v, 3, 8, 1));
  EXPECT_TRUE(texel(edge, v, 6, 8, 1).second);
  EXPECT_NEAR(texel(edge, v, 6, 8, 1).first, 69 + 1000.0 * 39 + 1e6, q);
}

TEST(Bricks, CoarserLevelsAreMeansOfTheirValidCells) {
  const Scene s = grid_scene(70, 40);
  const Variable& v = s.variables[0];
  const std::vector<std::uint16_t> rg = brick_texels(v, 70, 40, {2, 0, 0});  // blocks of 4 x 4
  const double q = (v.tex_max - v.tex_min) / 65535.0;
  for (auto [I, J] : {std::array<int, 2>{0, 0}, {3, 5}, {9, 2}}) {
    double sum = 0;
    int n = 0;
    for (int j = 4 * J; j < 4 * J + 4; ++j)
      for (int i = 4 * I; i < 4 * I + 4; ++i)
        if ((i + j) % 7 != 0) sum += i + 1000.0 * j, ++n;
    ASSERT_GT(n, 0);
    const auto [value, valid] = texel(rg, v, 1 + I, 1 + J, 0);
    EXPECT_TRUE(valid);
    EXPECT_NEAR(value, sum / n, q) << I << "," << J;
  }
  // The last block column holds columns 68 and 69 only (70 = 17 x 4 + 2): their mean.
  double sum = 0;
  int n = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 68; i < 70; ++i)
      if ((i + j) % 7 != 0) sum += i + 1000.0 * j, ++n;
  EXPECT_NEAR(texel(rg, v, 1 + 17, 1, 0).first, sum / n, q);
}

TEST(Bricks, AViewAsksForFinerBricksNearerTheCamera) {
  const Scene s = grid_scene(600, 600);  // 60 x 60 degrees of 0.1 degree cells
  // Straight down from 300 km over the middle: a cell (11 km) spans more than a pixel at
  // 320 x 180, so every brick the view asks for is of single cells, and only those around it.
  const CameraFrame close = camera_frame({130, 30, 3e5, 0, 0}, s.earth_radius_m, 320, 180);
  const std::vector<BrickKey> near = wanted_bricks(s, close, 320, 180, 1.0, 16, 10000, false);
  ASSERT_FALSE(near.empty());
  EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
  for (const BrickKey& b : near) {
    EXPECT_EQ(b.level, 0);
    EXPECT_NEAR(b.bx, 300 / kBrick, 2);
    EXPECT_NEAR(b.by, 300 / kBrick, 2);
  }
  // From 20,000 km a pixel spans about 7 cells (81 km): blocks of 4 x 4 (level 2) still span at
  // most a pixel, and where the whole volume is already drawn as blocks of 4 x 4 none is needed.
  const CameraFrame far = camera_frame({130, 30, 2e7, 0, 0}, s.earth_radius_m, 320, 180);
  const std::vector<BrickKey> whole = wanted_bricks(s, far, 320, 180, 1.0, 1 << 20, 10000, false);
  ASSERT_FALSE(whole.empty());
  for (const BrickKey& b : whole) EXPECT_GE(b.level, 2) << b.level;
  EXPECT_TRUE(wanted_bricks(s, far, 320, 180, 1.0, 4, 10000, false).empty());
}

TEST(Bricks, APoolTooSmallGetsCoarserBricksNotFewerPlaces) {
  const Scene s = grid_scene(600, 600);
  // A grazing view over the region at 64 x 36 (a pixel spans 2 cells 1,100 km away): near cells
  // need level 0, far ones coarser.
  const CameraFrame grazing = camera_frame({130, 15, 1e6, 0, 70}, s.earth_radius_m, 64, 36);
  const std::vector<BrickKey> all = wanted_bricks(s, grazing, 64, 36, 1.0, 1 << 20, 100000, false);
  ASSERT_GT(all.size(), 8u);
  EXPECT_EQ(all.front().level, 0);
  EXPECT_GT(all.back().level, all.front().level);  // sorted by level: several levels
  const std::size_t cap = all.size() / 3;
  const std::vector<BrickKey> few = wanted_bricks(s, grazing, 64, 36, 1.0, 1 << 20, cap, false);
  ASSERT_FALSE(few.empty());
  EXPECT_LE(few.size(), cap);
  EXPECT_GT(few.front().level, 0);
  // A pool a little short coarsens the far bricks first: the nearest stay single cells.
  const std::vector<BrickKey> most = wanted_bricks(s, grazing, 64, 36, 1.0, 1 << 20, all.size() - 2, false);
  EXPECT_LE(most.size(), all.size() - 2);
  EXPECT_EQ(most.front().level, 0);
  // The same places: every level-0 cell a brick covered before is covered by one now.
  auto covers = [](const std::vector<BrickKey>& keys, int i, int j) {
    return std::any_of(keys.begin(), keys.end(), [&](const BrickKey& b) { return (i >> b.level) / kBrick == b.bx && (j >> b.level) / kBrick == b.by; });
  };
  for (const BrickKey& b : all) {
    const int i = b.bx * (kBrick << b.level), j = b.by * (kBrick << b.level);
    EXPECT_TRUE(covers(few, i, j)) << b.level << " " << b.bx << " " << b.by;
  }
}

// Skipping's ranges: brick (0, 1, 0) holds cells 31..64 x 0..32 (row -1 clamped), layer 0 values
// i + 1000 j and layer 1 those + 1e6, with gaps. Per macrocell of 8 x 8 of its cells, the cells
// it filters from, its own and the ring round them: macrocell (0, 0) cells 31..40 x 0..8, (1, 0)
// 39..48 x 0..8, (3, 3) 55..64 x 23..32. A sample between layers 0 and 1 reads both, so layer 0's
// range spans both layers; the last layer's is its own. Trilinear reads a gap as the minimum, 0.
TEST(Bricks, RangesPerMacrocellSpanTheirFilterRingBothLayersAndTheGapsOnlyWhereTrilinearReadsThem) {
  const Scene s = grid_scene(70, 40);
  const Variable& v = s.variables[0];
  const std::vector<std::uint16_t> rg = brick_texels(v, 70, 40, {0, 1, 0});
  auto norm = [&](double value) { return (value - v.tex_min) / (v.tex_max - v.tex_min); };
  const double q = 1.0 / 65535;  // one 16-bit step
  constexpr int n = kBrickMacros;
  // (0, 0): the least valid cell (31, 0) ((31 + 0) % 7 = 3), the most (40, 8) in layer 1.
  const auto seabed = brick_ranges(rg, 2, false);
  ASSERT_EQ(seabed.size(), 2u * n * n);
  EXPECT_NEAR(seabed[0][0], norm(31), q);
  EXPECT_NEAR(seabed[0][1], norm(1e6 + 8040), q);
  EXPECT_NEAR(seabed[n * n][0], norm(1e6 + 31), q);
  EXPECT_NEAR(seabed[n * n][1], norm(1e6 + 8040), q);
  // (1, 0) starts at cell 39, the ring's, which (0, 0) ends with beside 40; (48, 8) is a gap.
  EXPECT_NEAR(seabed[1][0], norm(39), q);
  EXPECT_NEAR(seabed[1][1], norm(1e6 + 8047), q);
  // (3, 3): (55, 23) (78 % 7 = 1) to (64, 32) (96 % 7 = 5).
  EXPECT_NEAR(seabed[3 * n + 3][0], norm(23055), q);
  EXPECT_NEAR(seabed[3 * n + 3][1], norm(1e6 + 32064), q);
  const auto trilinear = brick_ranges(rg, 2, true);
  EXPECT_EQ(trilinear[0][0], 0.0f);
  EXPECT_EQ(trilinear[n * n][0], 0.0f);
  EXPECT_NEAR(trilinear[n * n][1], seabed[n * n][1], q);
  // No water at all: an empty range (min > max), which the occupancy reads as hidden.
  std::vector<std::uint16_t> dry(rg.size(), 0);
  const auto none = brick_ranges(dry, 2, false);
  EXPECT_GT(none[0][0], none[0][1]);
}

// A brick's neighbour bits count only the macrocells in the same page-table texel: all 16 of a
// level-0 brick, 2 x 2 of a level-1 brick's, none from level 2 on (its box is the texel). Every
// macrocell hidden, one layer: (1, 1) sees its 8 at level 0, at level 1 (0, 0), (1, 0) and
// (0, 1) (bits 0, 1, 3), and (2, 2) at level 1 (3, 2), (2, 3) and (3, 3) (bits 4, 6, 7).
TEST(Bricks, BrickNeighbourBitsStayInsideThePageTexel) {
  const std::vector<std::uint8_t> hidden(kBrickMacros * kBrickMacros, 0);
  auto bits = [&](int level, int i, int j) { return brick_occupancy_texels(hidden, 1, level)[4 * (j * kBrickMacros + i) + 1]; };
  EXPECT_EQ(bits(0, 1, 1), 0xff);
  EXPECT_EQ(bits(1, 1, 1), 0b00001011);
  EXPECT_EQ(bits(1, 2, 2), 0b11010000);
  EXPECT_EQ(bits(2, 1, 1), 0);
  EXPECT_EQ(bits(3, 2, 2), 0);
}

// The occupancy texture's neighbour bits: on a 3 x 3 x 2 grid of macrocells, bit b of (1, 1)
// is neighbour (dx, dy) = b's of -1..1 row by row, the centre left out: hidden (0) are (0, 0),
// (2, 0), (0, 2) and (1, 2) in layer 0 (bits 0, 2, 5, 6) and only (2, 1) in layer 1 (bit 4).
// A corner sees outside the grid as not hidden; each texel keeps its occupancy byte first.
TEST(Bricks, HiddenNeighbourBitsCountRowByRowWithinTheLayer) {
  std::vector<std::uint8_t> occ(18, 255);
  for (int m : {0, 2, 6, 7}) occ[m] = 0;  // layer 0: (i, j) at j * 3 + i
  occ[9 + 5] = 0;                          // layer 1: (2, 1)
  occ[4] = 77;
  const std::vector<std::uint8_t> t = with_hidden_neighbours(occ, 3, 3, 2);
  ASSERT_EQ(t.size(), 72u);
  EXPECT_EQ(t[4 * 4], 77);
  EXPECT_EQ(t[4 * 4 + 1], 0b01100101);
  EXPECT_EQ(t[4 * (9 + 4) + 1], 0b00010000);
  // (0, 0): of its three neighbours inside, (1, 0) (bit 4) and (0, 1) (bit 6) are visible, (1, 1) too.
  EXPECT_EQ(t[1], 0);
  // (1, 0), itself visible: (0, 0) (bit 3) and (2, 0) (bit 4) hidden; (0..2, 1) visible.
  EXPECT_EQ(t[4 * 1 + 1], 0b00011000);
  EXPECT_EQ(t[4 * 0], 0);
}

// The runs of hidden layers down a column: in a 2 x 1 x 6 grid, column 0 hidden in layers
// 1-3 and 5, column 1 in 2-3. Each texel of a run holds its first and last layer, a texel not
// hidden its own layer twice; a hidden texel's neighbour bits are those of its whole run
// (column 0's neighbour (1, 0), bit 4, is hidden only in layers 2 and 3, so not for the run 1-3).
TEST(Bricks, HiddenRunsDownAColumnShareTheirNeighbourBits) {
  std::vector<std::uint8_t> occ(12, 255);
  auto at = [](int i, int k) { return k * 2 + i; };
  for (int k : {1, 2, 3, 5}) occ[at(0, k)] = 0;
  for (int k : {2, 3}) occ[at(1, k)] = 0;
  const std::vector<std::uint8_t> t = with_hidden_neighbours(occ, 2, 1, 6);
  auto run = [&](int i, int k) { return std::pair<int, int>(t[4 * at(i, k) + 2], t[4 * at(i, k) + 3]); };
  for (int k : {1, 2, 3}) EXPECT_EQ(run(0, k), std::make_pair(1, 3)) << k;
  EXPECT_EQ(run(0, 0), std::make_pair(0, 0));
  EXPECT_EQ(run(0, 4), std::make_pair(4, 4));
  EXPECT_EQ(run(0, 5), std::make_pair(5, 5));
  EXPECT_EQ(run(1, 2), std::make_pair(2, 3));
  EXPECT_EQ(run(1, 1), std::make_pair(1, 1));
  EXPECT_EQ(t[4 * at(0, 2) + 1], 0);            // the run 1-3: (1, 0) visible in layer 1
  EXPECT_EQ(t[4 * at(1, 2) + 1], 0b00001000);   // the run 2-3: (0, 0), bit 3, hidden in both
  EXPECT_EQ(t[4 * at(0, 5) + 1], 0);            // alone in layer 5, (1, 0) visible there
}
