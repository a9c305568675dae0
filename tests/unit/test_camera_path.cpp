// SPDX-License-Identifier: MIT
// Camera paths (camera_path.hpp): keyframes reproduced, the short way round, continuity.
#include <gtest/gtest.h>

#include <cmath>

#include "camera_path.hpp"

namespace {
ocast::render::Camera cam(double lon, double lat, double km, double heading, double pitch) {
  ocast::render::Camera c;
  c.lon = lon;
  c.lat = lat;
  c.range_m = km * 1000;
  c.heading = heading;
  c.pitch = pitch;
  return c;
}
}  // namespace

TEST(CameraPath, PassesThroughKeyframesAndTakesTheShortWayAcrossTheAntimeridianAndNorth) {
  using ocast::render::CameraPath;
  const CameraPath p({0, 2, 4}, {cam(170, 10, 1000, 350, 20), cam(-170, 12, 4000, 10, 40), cam(-150, 10, 1000, 30, 20)});
  const auto k1 = p.at(2);
  EXPECT_NEAR(k1.lon, -170, 1e-9);
  EXPECT_NEAR(k1.range_m, 4e6, 1e-3);
  EXPECT_NEAR(k1.heading, 10, 1e-9);
  const auto mid = p.at(1);  // halfway from 170 to -170 (the short way is through 180), heading through 0
  EXPECT_NEAR(std::fabs(mid.lon), 180, 3);
  EXPECT_TRUE(mid.heading < 10 || mid.heading > 350) << mid.heading;
  // Continuous: no step between samples 1/100 s apart larger than a smooth path allows.
  auto prev = p.at(0);
  for (int i = 1; i <= 400; ++i) {
    const auto c = p.at(i / 100.0);
    EXPECT_LT(std::fabs(std::remainder(c.lon - prev.lon, 360.0)), 0.5) << i;
    EXPECT_LT(std::fabs(std::remainder(c.heading - prev.heading, 360.0)), 0.5) << i;
    EXPECT_LT(std::fabs(c.range_m / prev.range_m - 1), 0.02) << i;
    prev = c;
  }
  EXPECT_NEAR(p.at(-1).lon, 170, 1e-9);  // held before the first keyframe and after the last
  EXPECT_NEAR(p.at(9).lon, -150, 1e-9);
}
