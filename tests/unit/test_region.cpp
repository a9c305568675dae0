// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "nc_fixture.hpp"
#include "ocast/error.hpp"
#include "ocast/region.hpp"

using namespace ocast;

TEST(Region, ParsesAndRejects) {
  Region r = Region::parse("98.8,-9,130,28");
  EXPECT_DOUBLE_EQ(r.west, 98.8);
  EXPECT_DOUBLE_EQ(r.north, 28);
  EXPECT_THROW(Region::parse("1,2,3"), Error);
  EXPECT_THROW(Region::parse("1,2,x,4"), Error);
  EXPECT_THROW(Region::parse("0,10,5,-10"), Error);  // S > N
  try {
    Region::parse("0,a,1,2");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::usage);
    EXPECT_NE(std::string(e.what()).find("'a' is not a number"), std::string::npos);
  }
}

TEST(Region, AntimeridianWidthAndMembership) {
  Region r{170, -10, -170, 10};
  EXPECT_DOUBLE_EQ(r.width(), 20);
  EXPECT_TRUE(r.contains_lon(175));
  EXPECT_TRUE(r.contains_lon(-175));
  EXPECT_TRUE(r.contains_lon(185));   // 0..360 convention
  EXPECT_TRUE(r.contains_lon(-190));  // = 170
  EXPECT_FALSE(r.contains_lon(0));
  EXPECT_FALSE(r.contains_lon(160));
}

TEST(Region, EdgesAreInclusive) {
  Region r{10, -5, 20, 5};
  auto lons = test::range(0, 1, 31);  // 0..30
  AxisPick p = pick_longitudes(lons, r, "t");
  ASSERT_EQ(p.source.size(), 11u);  // 10..20 inclusive
  EXPECT_EQ(p.source.front(), 10u);
  EXPECT_EQ(p.source.back(), 20u);
  auto lats = test::range(-10, 1, 21);
  AxisPick q = pick_latitudes(lats, r, "t");
  ASSERT_EQ(q.source.size(), 11u);  // -5..5 inclusive, north first
  EXPECT_DOUBLE_EQ(q.axis.first, 5);
  EXPECT_DOUBLE_EQ(q.axis.step, -1);
}

TEST(Region, Minus180To180OverLevitusModuloAxis) {
  // Levitus longitudes: 20.5 .. 379.5. The region -30..30 spans the axis' seam.
  auto lons = test::range(20.5, 1, 360);
  AxisPick p = pick_longitudes(lons, Region{-30, -10, 30, 10}, "levitus");
  ASSERT_EQ(p.source.size(), 60u);
  EXPECT_DOUBLE_EQ(p.axis.first, -29.5);
  EXPECT_DOUBLE_EQ(p.axis.step, 1.0);
  EXPECT_EQ(p.source[0], 310u);   // 330.5 == -29.5
  EXPECT_EQ(p.source[49], 359u);  // 379.5 == 19.5
  EXPECT_EQ(p.source[50], 0u);    // 20.5
  EXPECT_EQ(p.source[59], 9u);    // 29.5
}

TEST(Region, AntimeridianOverMinus180To180Axis) {
  auto lons = test::range(-179.5, 1, 360);
  AxisPick p = pick_longitudes(lons, Region{170, -10, -170, 10}, "t");
  ASSERT_EQ(p.source.size(), 20u);
  EXPECT_DOUBLE_EQ(p.axis.first, 170.5);
  EXPECT_DOUBLE_EQ(p.axis.value(19), 189.5);  // continuous across 180
  EXPECT_EQ(p.source[9], 359u);               // 179.5
  EXPECT_EQ(p.source[10], 0u);                // -179.5
}

TEST(Region, Float32CyclicColumnIsTheSameMeridian) {
  // A global 0.08 degree grid stored as float32 with its first column repeated at the end
  // (20.04 .. 380.04): the two meridians differ by float rounding (7.6e-6 degrees), far
  // more than 1e-7 but far less than a step.
  std::vector<double> lons;
  for (int i = 0; i <= 4500; ++i) lons.push_back(static_cast<float>(20.04 + 0.08 * i));
  ASSERT_GT(std::fabs(lons.back() - lons.front() - 360.0), 1e-7);
  AxisPick p = pick_longitudes(lons, Region{-180, -90, 180, 90}, "t", float32_resolution(lons));
  EXPECT_EQ(p.source.size(), 4500u);
  EXPECT_NEAR(p.axis.step, 0.08, 1e-9);
}

TEST(Region, DuplicateMeridianDroppedAndDescendingLatitude) {
  auto lons = test::range(0, 10, 37);  // 0..360: 0 and 360 are the same meridian
  AxisPick p = pick_longitudes(lons, Region{-180, -90, 180, 90}, "t");
  EXPECT_EQ(p.source.size(), 36u);
  auto lats = test::range(80, -10, 17);  // 80 .. -80, descending
  AxisPick q = pick_latitudes(lats, Region{0, -20, 10, 20}, "t");
  EXPECT_EQ(q.source.front(), 6u);  // 20
  EXPECT_DOUBLE_EQ(q.axis.first, 20);
}

TEST(Region, EmptyAndUnevenSelectionsFail) {
  auto lons = test::range(100, 1, 10);
  try {
    pick_longitudes(lons, Region{0, 0, 10, 10}, "file.nc: axis 'lon'");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::selection);
    EXPECT_NE(std::string(e.what()).find("file.nc: axis 'lon'"), std::string::npos);
  }
  std::vector<double> uneven = {0, 1, 2, 4, 5};
  try {
    pick_longitudes(uneven, Region{-1, 0, 10, 1}, "t");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::variable);
  }
  EXPECT_THROW(require_monotonic({0, 1, 1, 2}, "dup"), Error);
  EXPECT_THROW(require_monotonic({0, 2, 1}, "nonmono"), Error);
  EXPECT_NO_THROW(require_monotonic({3, 2, 1}, "descending"));
}
