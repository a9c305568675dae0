// SPDX-License-Identifier: MIT
#include "scene_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace ocast::render {

Camera default_camera(const Scene& scene) {
  Camera c;
  const double east = scene.region.east_unwrapped();
  c.lon = (scene.region.west + east) / 2;
  c.lat = (scene.region.south + scene.region.north) / 2;
  const double ew = (east - scene.region.west) * std::cos(radians(c.lat)), ns = scene.region.north - scene.region.south;
  const double extent = radians(std::max(ew * 9.0 / 16.0, ns)) * scene.earth_radius_m;
  c.range_m = extent / (2 * std::tan(radians(c.fov_y_deg) / 2)) * 1.15;
  c.pitch = 30;
  return c;
}

Mesh shell_mesh(const Scene& s, int n) {
  Mesh m;
  const double w = s.data.west, e = s.data.east;
  // A wall along a parallel is made of chords of its small circle, which bow towards the pole:
  // at a chord's middle tan(lat') = tan(lat) / cos(dlon / 2). Where the region lies on the
  // pole's side of a wall (an edge off the equator, on the equator's side of the data), the wall
  // moves towards the equator until its chords' middles lie on the parallel, so that it cuts
  // none of the data off (the 50S edge of a band round Antarctica in 64 chords bowed 3.8 km into
  // it: a band of pixels along that edge up to 4 levels darker than the reference at sf 64).
  const double half = radians((e - w) / n) / 2;
  auto equatorwards = [&](double lat) { return degrees(std::atan(std::tan(radians(lat)) * std::cos(half))); };
  const double so = s.data.south > 0 ? equatorwards(s.data.south) : s.data.south;
  const double no = s.data.north < 0 ? equatorwards(s.data.north) : s.data.north;
  // Lift the top so that the flat triangles stay above the sphere: the sagitta of the widest cell's
  // diagonal, at the latitude nearest the equator (the equator itself where the region spans it).
  const double nearest = so <= 0 && no >= 0 ? 0.0 : std::min(std::fabs(so), std::fabs(no));
  const double diag = std::hypot((e - w) / n * std::cos(radians(nearest)), (no - so) / n);
  m.lift_m = s.earth_radius_m * (1 - std::cos(radians(diag) / 2)) * 1.05;
  auto vertex = [&](double lon, double lat, double depth) {
    m.lon.push_back(lon);
    m.lat.push_back(lat);
    m.depth.push_back(depth);
    return static_cast<std::uint32_t>(m.lon.size() - 1);
  };
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, MeshPart part) {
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
      quad(at(0, i, j), at(0, i + 1, j), at(0, i + 1, j + 1), at(0, i, j + 1), kTop);     // top, seen from above
      quad(at(1, i, j), at(1, i, j + 1), at(1, i + 1, j + 1), at(1, i + 1, j), kBottom);  // bottom, seen from below
    }
  for (int i = 0; i < n; ++i) {
    quad(at(0, i + 1, 0), at(0, i, 0), at(1, i, 0), at(1, i + 1, 0), kWall);  // south wall
    quad(at(0, i, n), at(0, i + 1, n), at(1, i + 1, n), at(1, i, n), kWall);  // north wall
    quad(at(0, 0, i), at(0, 0, i + 1), at(1, 0, i + 1), at(1, 0, i), kWall);  // west wall
    quad(at(0, n, i + 1), at(0, n, i), at(1, n, i), at(1, n, i + 1), kWall);  // east wall
  }
  return m;
}

}  // namespace ocast::render
