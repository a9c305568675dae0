// SPDX-License-Identifier: MIT
// Bricks: where the whole volume is drawn as blocks (it exceeds the largest 3D texture), the
// cells the view sees at the level each place needs, as bricks of kBrick x kBrick cells of one
// level (every layer) in a pool texture, found through a page table (renderer/gl/renderer.cpp,
// Renderer::update_bricks; shaders/volume.glsl, BRICKS). Level l draws blocks of 2^l x 2^l
// scene cells; the view asks for the coarsest level whose cells still cover at most a pixel.
// No GL here: what the view needs and what a brick holds are plain functions of the scene.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "geo.hpp"
#include "ocast/scene.hpp"

namespace ocast::render {

inline constexpr int kBrick = 32;  // cells a side; a brick's texels have one more on each side (the filter's border)
// Transfer-function skipping's macrocells in a brick: kBrickMacros x kBrickMacros of
// kBrickMacro x kBrickMacro of its cells, as fine as the whole volume's (kMacro in
// renderer/gl/renderer.hpp is the same side in volume texels).
inline constexpr int kBrickMacro = 8;
inline constexpr int kBrickMacros = kBrick / kBrickMacro;

struct BrickKey {
  int level = 0, bx = 0, by = 0;  // block side 2^level; covers that level's cells [bx kBrick, bx kBrick + kBrick) x ...
  auto operator<=>(const BrickKey&) const = default;
};

// The cells of level `level` along an axis of n scene cells, and the bricks over them.
inline int level_cells(int n, int level) { return (n + (1 << level) - 1) >> level; }
inline int level_bricks(int n, int level) { return (level_cells(n, level) + kBrick - 1) / kBrick; }

// How many of `bricks` there are of each block side (2^level), finest first: what stderr and
// the stats JSON report.
inline std::map<int, int> bricks_per_block(const std::vector<BrickKey>& bricks) {
  std::map<int, int> n;
  for (const BrickKey& b : bricks) ++n[1 << b.level];
  return n;
}

// The bricks the view needs, sorted: rays through every 4th pixel and every pixel of the image's
// border, sampled at 16 points (and one every 4 cells on a long path, up to 256) across the
// water's shell (sea surface to the deepest layer's sphere; with far_side also where a ray that
// passed the deepest layer comes out through the shell again, as it does when neither globe nor
// terrain is drawn). Each kBrick x kBrick block of scene cells a point falls in takes the coarsest
// level l whose cells span at most a pixel at its nearest point (2^l x the scene cell's larger
// side over the pixel's footprint at that distance), and no brick where that level is no finer
// than `coarse_lod` (the whole volume's block side: it already draws there). More than
// max_bricks: a LOD bias b, the smallest that fits, makes that floor(log2(cells per pixel) + b),
// which coarsens first where a level's cells were already nearly 2 to a pixel, never leaving a
// place without its brick.
std::vector<BrickKey> wanted_bricks(const Scene& scene, const CameraFrame& frame, int width, int height, double exaggeration,
                                    int coarse_lod, std::size_t max_bricks, bool far_side);

// The RG16 texel of scene cells [i0, i1) x [j0, j1) of layer k (a grid of nx x ny cells),
// premultiplied: the mean of the valid ones scaled over the packed range, valid where any is
// (the volume texture's blocks and the bricks' cells).
std::array<std::uint16_t, 2> block_texel(const Variable& v, int nx, int ny, int k, int i0, int i1, int j0, int j1);

// Brick b's texels, RG16 premultiplied as the volume texture's (value x valid over the packed
// range, valid): (kBrick + 2)^2 per layer, from level cell bx kBrick - 1 on; each the mean of
// its block's valid cells, valid where any is; past the grid's edge the edge block again.
std::vector<std::uint16_t> brick_texels(const Variable& v, int nx, int ny, const BrickKey& b);

// Per layer k of a brick's texels (brick_texels, nz layers) and per macrocell (mx, my) of its
// kBrickMacros x kBrickMacros, at (k kBrickMacros + my) kBrickMacros + mx, the range of the
// normalized values a sample in it between layers k and k + 1 can take: the min and max of the
// valid texels it filters from (its cells and the ring of one cell round them, which the brick's
// border holds at its edges) over both layers, and 0 too where `trilinear` reads a missing texel
// as the minimum; min > max with nothing valid. Transfer-function skipping reads them per pool
// slot (Renderer::update_occupancy).
std::vector<std::array<float, 2>> brick_ranges(const std::vector<std::uint16_t>& texels, int nz, bool trilinear);

// The occupancy texture's RGBA texels (Renderer::update_occupancy): per macrocell of an
// mx x my x nz grid (x fastest) its occupancy byte; a byte whose bit b is set where its
// neighbour b in the same layer is hidden (occupancy 0), b counting (dx, dy) in -1..1 row by
// row from (-1, -1), the macrocell itself left out; neighbours outside the grid count as not
// hidden. Where the ray caster leaves a hidden macrocell into a hidden one it need not sample
// just past the side (box_step in raycast.frag, which decodes the bits). group > 0: only
// neighbours in the same group x group block of macrocells count (a brick's that lie in one
// page-table texel, brick_occupancy_texels); the others count as not hidden. Then the first
// and the last layer of the run of hidden layers down its column that holds it (its own layer
// twice where it is not hidden; layers past 255 as 255): a hidden sample's box spans the run
// (hidden_stack), so a hidden macrocell's bits are those its whole run shares.
std::vector<std::uint8_t> with_hidden_neighbours(const std::vector<std::uint8_t>& occupancy, int mx, int my, int nz, int group = 0);

// A pool slot's occupancy texels: with_hidden_neighbours over its brick's kBrickMacros x
// kBrickMacros x nz macrocells, where a level-l brick's neighbours count only inside one
// page-table texel (kBrick scene cells a side: kBrickMacros >> l macrocells, none from level 2
// on, where the ray caster's box is the texel itself), as the page table may draw the texel
// beside it from another brick.
std::vector<std::uint8_t> brick_occupancy_texels(const std::vector<std::uint8_t>& occupancy, int nz, int level);

}  // namespace ocast::render
