// SPDX-License-Identifier: MIT
#include "bricks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace ocast::render {

namespace {
// The view's need per brick of single cells (its kBrick x kBrick scene cells, by index): the
// smallest log2 of scene cells per pixel over the points the rays pass there (level
// floor(need) spans at most a pixel).
using Needs = std::map<std::array<int, 2>, double>;

Needs needs(const Scene& scene, const CameraFrame& frame, int width, int height, double exaggeration, bool far_side) {
  const double R = scene.earth_radius_m, bottom = R - exaggeration * scene.depth_max(), west = scene.longitude_seam();
  const int nx = scene.lon.size(), ny = scene.lat.size();
  const double pixel = 2 * frame.tan_half_fov_y / height, len = length(frame.eye);
  const double dlon = radians(std::fabs(scene.lon.step)) * R, dlat = radians(std::fabs(scene.lat.step)) * R;
  constexpr int kEvery = 4;
  Needs out;
  // At least 16 points, and one every 4 cells (of the lat side) on a long path (a grazing ray),
  // up to 256: no brick the path crosses is passed over.
  auto along = [&](const dvec3& d, double t0, double t1) {
    const int points = static_cast<int>(std::clamp(std::ceil((t1 - t0) / (4 * dlat)), 16.0, 256.0));
    for (int s = 0; s < points; ++s) {
      const double t = t0 + (t1 - t0) * (s + 0.5) / points;
      const dvec3 p = frame.eye + d * t;
      const auto [lon, lat] = lon_lat(p, length(p), west);
      const double fi = scene.lon.index(lon), fj = scene.lat.index(lat);
      if (fi < -0.5 || fi > nx - 0.5 || fj < -0.5 || fj > ny - 0.5) continue;
      const double cell = std::max(dlon * std::cos(radians(lat)), dlat), need = std::log2(t * pixel / cell);  // log2 cells per pixel
      const std::array<int, 2> tile{std::clamp(static_cast<int>(std::lround(fi)), 0, nx - 1) / kBrick,
                                    std::clamp(static_cast<int>(std::lround(fj)), 0, ny - 1) / kBrick};
      auto [at, added] = out.try_emplace(tile, need);
      if (!added) at->second = std::min(at->second, need);
    }
  };
  // Every 4th pixel, and every pixel of the image's border (where a brick may show a sliver).
  std::vector<std::array<int, 2>> pixels;
  for (int y = 0; y < height; y += kEvery)
    for (int x = 0; x < width; x += kEvery) pixels.push_back({x, y});
  for (int x = 0; x < width; ++x) pixels.push_back({x, 0}), pixels.push_back({x, height - 1});
  for (int y = 0; y < height; ++y) pixels.push_back({0, y}), pixels.push_back({width - 1, y});
  // And every pixel of a 4 x 4 block whose corners' rays do not all meet the shell alike (miss
  // it, graze it above the deepest layer's sphere, or reach that sphere): near the limb
  // neighbouring rays cross far-apart cells, and every 4th missed bricks that the rays between
  // them cross (Levitus capped at 32 from 9,000 km over 80N: 11 pixels of the limb drawn from the
  // whole volume's 12 x 12 blocks, up to 216 levels off the uncapped image).
  // How pixel (x, y)'s ray d meets the shell: kind 0 misses it, 1 grazes it above the deepest
  // layer's sphere, 2 reaches that sphere; in and out where it enters and leaves the surface's
  // sphere, and (kind 2) bottom_in and bottom_out the deepest layer's.
  struct Crossing { int kind = 0; dvec3 d; double in = 0, out = 0, bottom_in = 0, bottom_out = 0; };
  auto cross = [&](int x, int y) {
    Crossing c;
    c.d = pixel_ray(frame, x + 0.5, y + 0.5, width, height);
    const double b = dot(frame.eye, c.d), disc = b * b - (len - R) * (len + R);
    if (disc < 0 || -b + std::sqrt(disc) <= 0) return c;
    c.in = std::max(-b - std::sqrt(disc), 0.0), c.out = -b + std::sqrt(disc);
    const double disc_bottom = b * b - (len - bottom) * (len + bottom);
    c.kind = disc_bottom < 0 || -b - std::sqrt(disc_bottom) <= 0 ? 1 : 2;
    if (c.kind == 2) c.bottom_in = -b - std::sqrt(disc_bottom), c.bottom_out = -b + std::sqrt(disc_bottom);
    return c;
  };
  std::vector<int> kinds;
  const int gx = (width - 1) / kEvery + 1, gy = (height - 1) / kEvery + 1;
  for (int y = 0; y < gy; ++y)
    for (int x = 0; x < gx; ++x) kinds.push_back(cross(std::min(x * kEvery, width - 1), std::min(y * kEvery, height - 1)).kind);
  for (int y = 0; y + 1 < gy; ++y)
    for (int x = 0; x + 1 < gx; ++x) {
      const int k = kinds[y * gx + x];
      if (k == kinds[y * gx + x + 1] && k == kinds[(y + 1) * gx + x] && k == kinds[(y + 1) * gx + x + 1]) continue;
      for (int py = y * kEvery; py < std::min(height, (y + 1) * kEvery); ++py)
        for (int px = x * kEvery; px < std::min(width, (x + 1) * kEvery); ++px)
          if (px % kEvery || py % kEvery) pixels.push_back({px, py});
    }
  for (const auto [x, y] : pixels) {
    const Crossing c = cross(x, y);
    if (c.kind == 1) along(c.d, c.in, c.out);  // through the shell above the deepest layer's sphere
    if (c.kind != 2) continue;
    along(c.d, c.in, c.bottom_in);
    if (far_side) along(c.d, c.bottom_out, c.out);  // out through the shell again beyond
  }
  return out;
}
}  // namespace

std::vector<BrickKey> wanted_bricks(const Scene& scene, const CameraFrame& frame, int width, int height, double exaggeration,
                                    int coarse_lod, std::size_t max_bricks, bool far_side) {
  const Needs tiles = needs(scene, frame, width, height, exaggeration, far_side);
  // At LOD bias `bias` each tile takes level floor(need + bias): the bricks for it (a coarse one
  // covers its neighbours too).
  auto keys_at = [&](double bias) {
    std::set<BrickKey> keys;
    for (const auto& [tile, need] : tiles) {
      const int level = static_cast<int>(std::clamp(std::floor(need + bias), 0.0, 30.0));
      if ((1 << level) < coarse_lod) keys.insert({level, tile[0] >> level, tile[1] >> level});
    }
    return keys;
  };
  std::set<BrickKey> keys = keys_at(0);
  if (keys.size() > max_bricks) {
    // The smallest bias that fits (fewer bricks as it grows): it coarsens first where a level's
    // cells were already nearly 2 to a pixel, last where they were widest (the nearest).
    double lo = 0, hi = 32;
    for (int step = 0; step < 40; ++step) {
      const double mid = 0.5 * (lo + hi);
      (keys_at(mid).size() <= max_bricks ? hi : lo) = mid;
    }
    keys = keys_at(hi);
  }
  return {keys.begin(), keys.end()};
}

std::array<std::uint16_t, 2> block_texel(const Variable& v, int nx, int ny, int k, int i0, int i1, int j0, int j1) {
  double sum = 0;
  int n = 0;
  for (int j = j0; j < std::min(ny, j1); ++j)
    for (int i = i0; i < std::min(nx, i1); ++i) {
      const std::size_t at = (static_cast<std::size_t>(k) * ny + j) * nx + i;
      if (v.valid[at]) sum += v.values[at], ++n;
    }
  const double span = v.tex_max > v.tex_min ? v.tex_max - v.tex_min : 1.0;
  const double value = n ? std::clamp((sum / n - v.tex_min) / span, 0.0, 1.0) : 0.0;
  return {static_cast<std::uint16_t>(std::lround(value * 65535.0)), static_cast<std::uint16_t>(n ? 65535 : 0)};
}

std::vector<std::uint16_t> brick_texels(const Variable& v, int nx, int ny, const BrickKey& b) {
  constexpr int side = kBrick + 2;
  const int f = 1 << b.level, cx = level_cells(nx, b.level), cy = level_cells(ny, b.level);
  const int nz = static_cast<int>(v.values.size() / (static_cast<std::size_t>(nx) * ny));
  std::vector<std::uint16_t> rg(static_cast<std::size_t>(side) * side * nz * 2);
  for (int k = 0; k < nz; ++k)
    for (int t = 0; t < side; ++t) {
      const int J = std::clamp(b.by * kBrick - 1 + t, 0, cy - 1);
      for (int s = 0; s < side; ++s) {
        const int I = std::clamp(b.bx * kBrick - 1 + s, 0, cx - 1);
        const auto texel = block_texel(v, nx, ny, k, I * f, I * f + f, J * f, J * f + f);
        std::copy(texel.begin(), texel.end(), rg.begin() + 2 * ((static_cast<std::ptrdiff_t>(k) * side + t) * side + s));
      }
    }
  return rg;
}

std::vector<std::array<float, 2>> brick_ranges(const std::vector<std::uint16_t>& texels, int nz, bool trilinear) {
  constexpr int side = kBrick + 2, n = kBrickMacros;
  const std::size_t layer = static_cast<std::size_t>(side) * side;
  std::vector<std::array<float, 2>> per_layer(static_cast<std::size_t>(nz) * n * n, {2.0f, -1.0f});
  // Macrocell m (along an axis) filters from its cells m kBrickMacro .. m kBrickMacro + 7 and
  // the one on each side: texels m kBrickMacro .. m kBrickMacro + kBrickMacro + 1 (texel t is
  // cell t - 1), so a texel on a boundary counts for both.
  auto macros_of = [](int t, int (&m)[2]) {
    m[0] = std::min(t / kBrickMacro, n - 1);
    m[1] = std::max(0, std::min((t - 2) / kBrickMacro, n - 1));
  };
  for (int k = 0; k < nz; ++k)
    for (int y = 0; y < side; ++y) {
      int my[2];
      macros_of(y, my);
      for (int x = 0; x < side; ++x) {
        const std::size_t at = 2 * (k * layer + static_cast<std::size_t>(y) * side + x);
        if (texels[at + 1] == 0 && !trilinear) continue;
        const float value = texels[at + 1] ? texels[at] / 65535.0f : 0.0f;
        int mx[2];
        macros_of(x, mx);
        for (int j = my[1]; j <= my[0]; ++j)
          for (int i = mx[1]; i <= mx[0]; ++i) {
            std::array<float, 2>& r = per_layer[(static_cast<std::size_t>(k) * n + j) * n + i];
            r = {std::min(r[0], value), std::max(r[1], value)};
          }
      }
    }
  std::vector<std::array<float, 2>> out(per_layer.size());
  for (int k = 0; k < nz; ++k)  // a sample between k and k + 1 reads both
    for (int m = 0; m < n * n; ++m) {
      const std::array<float, 2> here = per_layer[static_cast<std::size_t>(k) * n * n + m];
      const std::array<float, 2> below = per_layer[static_cast<std::size_t>(std::min(k + 1, nz - 1)) * n * n + m];
      out[static_cast<std::size_t>(k) * n * n + m] = {std::min(here[0], below[0]), std::max(here[1], below[1])};
    }
  return out;
}

std::vector<std::uint8_t> with_hidden_neighbours(const std::vector<std::uint8_t>& occ, int mx, int my, int nz, int group) {
  std::vector<std::uint8_t> texels(4 * occ.size());
  auto at = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * my + j) * mx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < my; ++j)
      for (int i = 0; i < mx; ++i) {
        int bits = 0, b = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const int x = i + dx, y = j + dy;
            const bool apart = group > 0 && (x / group != i / group || y / group != j / group);
            if (x >= 0 && x < mx && y >= 0 && y < my && !apart && occ[at(x, y, k)] == 0) bits |= 1 << b;
            ++b;
          }
        texels[4 * at(i, j, k)] = occ[at(i, j, k)];
        texels[4 * at(i, j, k) + 1] = static_cast<std::uint8_t>(bits);
        texels[4 * at(i, j, k) + 2] = texels[4 * at(i, j, k) + 3] = static_cast<std::uint8_t>(std::min(k, 255));
      }
  // The runs of hidden layers down each column: every texel of a run holds its first and last
  // layer and the neighbour bits all its layers share.
  for (int j = 0; j < my; ++j)
    for (int i = 0; i < mx; ++i)
      for (int k = 0; k < nz;) {
        if (occ[at(i, j, k)] != 0) { ++k; continue; }
        int end = k, bits = 0xff;
        for (; end < nz && occ[at(i, j, end)] == 0; ++end) bits &= texels[4 * at(i, j, end) + 1];
        for (int l = k; l < end; ++l) {
          texels[4 * at(i, j, l) + 1] = static_cast<std::uint8_t>(bits);
          texels[4 * at(i, j, l) + 2] = static_cast<std::uint8_t>(std::min(k, 255));
          texels[4 * at(i, j, l) + 3] = static_cast<std::uint8_t>(std::min(end - 1, 255));
        }
        k = end;
      }
  return texels;
}

std::vector<std::uint8_t> brick_occupancy_texels(const std::vector<std::uint8_t>& occupancy, int nz, int level) {
  return with_hidden_neighbours(occupancy, kBrickMacros, kBrickMacros, nz, std::max(kBrickMacros >> level, 1));
}

}  // namespace ocast::render
