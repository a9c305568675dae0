// SPDX-License-Identifier: MIT
// The reference renderer against closed forms: a constant field gives the analytic
// transmittance, a field linear in depth the analytic emission integral.
#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"

using namespace ocast;
using namespace ocast::render;

namespace {

// An 8 x 8 all-sea grid (0.1 degree cells around 113E 13N) with HYCOM's levels down to 300 m.
Scene column_scene(bool linear) {
  Scene s;
  s.lon = {112.65, 0.1, 8};
  s.lat = {12.65, 0.1, 8};
  s.region = s.data = {112.6, 12.6, 113.4, 13.4};
  s.depths_m = {0, 2, 4, 6, 8, 10, 12, 15, 20, 25, 30, 35, 40, 45, 50, 60, 70, 80, 90, 100, 125, 150, 200, 250, 300};
  Variable v;
  v.name = "t";
  v.units = "1";
  v.range_min = linear ? 0 : 10;
  v.range_max = linear ? 300 : 11;
  const std::size_t plane = 64;
  for (double z : s.depths_m)
    for (std::size_t i = 0; i < plane; ++i) {
      v.values.push_back(static_cast<float>(linear ? z : 10.0));
      v.valid.push_back(1);
    }
  s.variables.push_back(v);
  return s;
}

// A constant field on a grid round the globe, -180..180 in 1 degree cells, 60-70N, to 300 m.
Scene global_scene() {
  Scene s = column_scene(false);
  s.lon = {-179.5, 1.0, 360};
  s.lat = {69.5, -1.0, 10};
  s.region = s.data = {-180, 60, 180, 70};
  Variable& v = s.variables[0];
  v.values.assign(s.depths_m.size() * 3600, 10.0f);
  v.valid.assign(v.values.size(), 1);
  return s;
}

// The ray straight down through (113.02, 13.02), inside one cell, from 100 km above the surface,
// with opacity 0.05 per reference length everywhere, viridis and linear colour mapping.
RayResult vertical_ray(const Scene& s, double* ds_ref = nullptr) {
  RenderOptions o;
  o.opacity = {{0.0, 1.0, 0.05}};
  o.colormap = "viridis";
  o.nonlinear_L = 1.0;
  const Reference ref(s, o);
  if (ds_ref) *ds_ref = ref.ds_ref();
  const dvec3 eye = ecef(113.02, 13.02, s.earth_radius_m + 1e5);
  return ref.trace(eye, normalize(eye) * -1.0);
}

}  // namespace

TEST(Reference, ConstantFieldGivesTheAnalyticTransmittance) {
  const RayResult r = vertical_ray(column_scene(false));
  // Path through the water: exaggeration x 300 m = 100 reference lengths (ds_ref = 1/100 of it).
  const double alpha = 1 - std::pow(0.95, 100.0);
  EXPECT_NEAR(r.alpha, alpha, 1e-10);
  const auto c = colormap("viridis")[0];  // V = 0 everywhere
  EXPECT_NEAR(r.r, alpha * c[0] / 255.0, 1e-10);
  EXPECT_NEAR(r.g, alpha * c[1] / 255.0, 1e-10);
  EXPECT_NEAR(r.b, alpha * c[2] / 255.0, 1e-10);
  EXPECT_EQ(r.voxels, 24);  // one cell, 24 layer intervals (the last layer's voxel shares 250-300 m)
}

TEST(Reference, LinearFieldGivesTheAnalyticIntegral) {
  double ds_ref = 0;
  const RayResult r = vertical_ray(column_scene(true), &ds_ref);
  // v = depth, so V = s / Lr along the ray (s from the surface, Lr = 100 x 300 m); the colour
  // is the colormap's piecewise-linear table in V and the extinction sigma is constant:
  // C = sum over table segments of the integral of sigma e^(-sigma s) (p + q s) ds.
  const double Lr = 100.0 * 300.0, sigma = -std::log(0.95) / ds_ref;
  const auto table = colormap("viridis");
  double expected[3] = {0, 0, 0};
  for (int j = 0; j < 255; ++j) {
    const double s0 = Lr * j / 255.0, s1 = Lr * (j + 1) / 255.0;
    for (int ch = 0; ch < 3; ++ch) {
      const double c0 = table[j][ch] / 255.0, c1 = table[j + 1][ch] / 255.0;
      const double q = (c1 - c0) / (s1 - s0), p = c0 - q * s0;
      auto F = [&](double x) { return -std::exp(-sigma * x) * (p + q * x) - q / sigma * std::exp(-sigma * x); };
      expected[ch] += F(s1) - F(s0);
    }
  }
  EXPECT_NEAR(r.alpha, 1 - std::exp(-sigma * Lr), 1e-10);
  // The sub-steps (1/16 of the layer interval) are coarser than the colour table's 8-bit kinks in
  // the deep layers: the sum is within 2e-5 of the integral, a tenth of half an 8-bit level.
  EXPECT_NEAR(r.r, expected[0], 2e-5);
  EXPECT_NEAR(r.g, expected[1], 2e-5);
  EXPECT_NEAR(r.b, expected[2], 2e-5);
  EXPECT_GT(r.g, 0.1);
}

// A flat seabed between two sub-step bounds: the sub-step that crosses it counts its water part
// only, so the transmittance is the analytic one for the water column. At 7.3 m (16 sub-steps of
// the 2 m layers: bounds at 7.25 and 7.375) the midpoint alone dropped the last 5 cm, and the
// opacity came out 7.5e-4 low.
TEST(Reference, SeabedCutsTheSubStepItCrosses) {
  Scene s = column_scene(false);
  Dem d;
  d.lon = {112.6, 0.8, 2};
  d.lat = {12.6, 0.8, 2};
  d.min = d.max = -7.3;
  d.elevation_m.assign(4, -7.3);
  d.valid.assign(4, 1);
  s.dem = d;
  double ds_ref = 0;
  const RayResult r = vertical_ray(s, &ds_ref);
  EXPECT_NEAR(ds_ref, 300.0, 1e-9);  // 1/100 of the exaggerated 300 m
  EXPECT_NEAR(r.alpha, 1 - std::pow(0.95, 100.0 * 7.3 / ds_ref), 1e-9);
}

// Round the globe every longitude is the data's: the last column's cells (179-180E) were lost
// when the longitude seam sat one degree west of the data (at -181, so 179.7E read as -180.3).
TEST(Reference, GlobalGridHasNoGapAtItsSeam) {
  const Scene s = global_scene();
  EXPECT_DOUBLE_EQ(s.longitude_seam(), -180.0);
  RenderOptions o;
  o.opacity = {{0.0, 1.0, 0.05}};
  o.colormap = "viridis";
  o.nonlinear_L = 1.0;
  const Reference ref(s, o);
  const double alpha = 1 - std::pow(0.95, 100.0);
  for (double lon : {-179.7, -0.3, 179.3, 179.7, 179.99}) {
    const dvec3 eye = ecef(lon, 65.2, s.earth_radius_m + 1e5);
    EXPECT_NEAR(ref.trace(eye, normalize(eye) * -1.0).alpha, alpha, 1e-10) << lon;
  }
  // A regional grid keeps its seam a degree west of the data, or in the middle of a smaller gap.
  Scene r = column_scene(false);
  EXPECT_DOUBLE_EQ(r.longitude_seam(), 111.6);
  r.data = {-179.75, 12.6, 179.75, 13.4};
  EXPECT_DOUBLE_EQ(r.longitude_seam(), -180.0);
}

// Near the seabed the sample is trilinear over the valid ones of its eight cells, the weights
// renormalized: what ocast-render's one fetch of the premultiplied texture gives as r / g. Here
// the upper layer (10 m) is valid in all four cells around the point (value 10), the lower one
// (12 m) in the nearest of them (value 30), a quarter of the way down and a quarter of a cell
// from that one in each axis: weights 0.75 x 1 for the upper cells, 0.25 x 0.5625 for the lower.
TEST(Reference, ReconstructionIsTrilinearOverTheValidCells) {
  Scene s = column_scene(false);
  Variable& v = s.variables[0];
  const std::size_t plane = 64, k = 6;  // 12 m
  for (std::size_t i = 0; i < plane; ++i) {
    v.valid[k * plane + i] = 0;
    v.values[k * plane + i] = 0;
  }
  // The point is at cell coordinates x = y = 3.25 (lon 112.65 + 3.25 x 0.1 = 112.975, lat
  // 12.975), between cells 3 and 4; the valid lower cell is (3, 3).
  v.valid[k * plane + 3 * 8 + 3] = 1;
  v.values[k * plane + 3 * 8 + 3] = 30;
  v.range_max = 30;
  RenderOptions o;
  const Reference ref(s, o);
  double value = 0;
  ASSERT_TRUE(ref.sample_at(112.975, 12.975, 10.5, value));
  const double wu = 0.75 * 1.0, wl = 0.25 * (0.75 * 0.75);
  EXPECT_NEAR(value, (wu * 10 + wl * 30) / (wu + wl), 1e-9);  // 13.158; each layer renormalized on its own: 15
  // Where the lower layer has no valid cell at all the upper one stands alone.
  ASSERT_TRUE(ref.sample_at(113.275, 13.275, 10.5, value));
  EXPECT_NEAR(value, 10.0, 1e-9);
  // Below the last valid cells of both layers nothing is drawn: layer 12 m is invalid there and
  // 15 m (layer 7) is valid, so make it invalid too and sample between them.
  for (std::size_t i = 0; i < plane; ++i) v.valid[7 * plane + i] = 0;
  const Reference dry(s, o);
  EXPECT_FALSE(dry.sample_at(113.275, 13.275, 13.0, value));
}
