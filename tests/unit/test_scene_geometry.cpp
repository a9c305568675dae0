// SPDX-License-Identifier: MIT
// The double-shell proxy must enclose the water: a ray starts where the proxy's top is drawn,
// so a flat triangle that dips below the sea surface loses the top layers under it.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "scene_geometry.hpp"

using namespace ocast;
using namespace ocast::render;

namespace {

// Calls f(point) at the points of a barycentric grid (16 steps a side) over each triangle of
// `part` in the shell of 64 x 64 facets over the rectangle; returns the Earth's radius.
template <class F>
double for_shell_points(double west, double south, double east, double north, MeshPart part, F f) {
  Scene s;
  s.region = s.data = {west, south, east, north};
  s.depths_m = {0, 10, 100, 1000};
  const Mesh m = shell_mesh(s, 64);
  auto at = [&](std::uint32_t v) { return ecef(m.lon[v], m.lat[v], s.earth_radius_m - m.depth[v]); };
  for (std::size_t t = 0; t < m.part.size(); ++t) {
    if (m.part[t] != part) continue;
    const dvec3 a = at(m.indices[3 * t]), b = at(m.indices[3 * t + 1]), c = at(m.indices[3 * t + 2]);
    const double n = 16;
    for (double i = 0; i <= n; ++i)
      for (double j = 0; i + j <= n; ++j) f(a * (1 - (i + j) / n) + b * (i / n) + c * (j / n));
  }
  return s.earth_radius_m;
}

// The smallest distance from the Earth's centre over the shell's top triangles, minus the
// radius of the sea surface (negative: it dips below).
double top_clearance_m(double west, double south, double east, double north) {
  double lowest = std::numeric_limits<double>::max();
  const double R = for_shell_points(west, south, east, north, kTop, [&](const dvec3& p) { lowest = std::min(lowest, length(p)); });
  return lowest - R;
}

// How far (degrees of latitude) the shell's walls reach into the data's rectangle: the most a
// point of a wall triangle lies inside the rectangle's lower or upper latitude (0 where none
// lies inside it).
double wall_intrusion_deg(double west, double south, double east, double north) {
  double most = 0;
  for_shell_points(west, south, east, north, kWall, [&](const dvec3& p) {
    const auto [lon, lat] = lon_lat(p, length(p), west);
    if (lon > west + 1e-6 && lon < east - 1e-6) most = std::max(most, std::min(lat - south, north - lat));
  });
  return most;
}

}  // namespace

// A wall along a parallel is a chain of chords, which bow towards the pole. On a region's edge
// nearer the equator they cut data off unless the wall moves out (measured before it did: the
// 50S edge of a band round Antarctica 0.034 degrees inside the data, 3.8 km; a band of pixels
// along it up to 4 levels darker than the reference at sf 64).
TEST(ShellMesh, WallsAlongParallelsCutNoDataOff) {
  EXPECT_LE(wall_intrusion_deg(-180, -90, 180, -50), 1e-9);  // round Antarctica
  EXPECT_LE(wall_intrusion_deg(-180, 30, 180, 90), 1e-9);    // round the North Pole from 30N
  EXPECT_LE(wall_intrusion_deg(175, -25, 185, -10), 1e-9);   // Fiji, across the antimeridian
  EXPECT_LE(wall_intrusion_deg(0, -40, 120, 40), 1e-9);      // both edges off the equator
}

// Measured before the lift took the equator's cells: the whole globe's top sat 7.6 km below the
// surface at the equator (75 m of water under the default exaggeration of 100).
TEST(ShellMesh, TopStaysAboveTheSeaSurface) {
  EXPECT_GE(top_clearance_m(-180, -90, 180, 90), 0.0);   // the whole globe (Levitus)
  EXPECT_GE(top_clearance_m(100, -40, 200, 40), 0.0);    // across the equator and the antimeridian
  EXPECT_GE(top_clearance_m(-180, 60, 180, 90), 0.0);    // round the pole
  EXPECT_GE(top_clearance_m(105, 0, 125, 25), 0.0);      // the South China Sea, from the equator
  EXPECT_GE(top_clearance_m(117, 32, 127, 41), 0.0);     // Yellow and Bohai Seas
}

// And the lift is no larger than the widest cell needs: the whole globe's 64 x 64 cells of
// 5.6 x 2.8 degrees have a sagitta of 9.6 km; the top stays within 1 km of that above the sea.
TEST(ShellMesh, LiftIsTheWidestCellsSagitta) {
  EXPECT_LT(top_clearance_m(-180, -90, 180, 90), 1000.0);
}
