// SPDX-License-Identifier: MIT
// Figure pieces: round tick values, the legend title, the scale note, views written and read back.
#include <gtest/gtest.h>

#include "legend.hpp"
#include "ocast/error.hpp"
#include "view.hpp"

using namespace ocast;
using namespace ocast::render;

TEST(RoundTicks, LevitusTemperatureRange) {
  // The South China Sea's temperature range, whose five equal divisions were 9.29 16.64 22 26.23 29.72.
  const Ticks t = round_ticks(9.2868, 29.7219);
  EXPECT_EQ(t.values, (std::vector<double>{10, 15, 20, 25}));
  EXPECT_EQ(t.decimals, 0);
}

TEST(RoundTicks, StepsOfOneTwoTwoAndAHalfFive) {
  const Ticks s = round_ticks(33.5, 34.8);  // span 1.3: step 0.2
  ASSERT_EQ(s.values.size(), 7u);
  EXPECT_NEAR(s.values.front(), 33.6, 1e-12);
  EXPECT_NEAR(s.values.back(), 34.8, 1e-12);
  EXPECT_EQ(s.decimals, 1);
  const Ticks q = round_ticks(0, 1.6);  // step 0.25
  EXPECT_EQ(q.values, (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5}));
  EXPECT_EQ(q.decimals, 2);
  const Ticks n = round_ticks(-2, 2);  // span 4: step 1; 0 exactly, never -0
  EXPECT_EQ(n.values, (std::vector<double>{-2, -1, 0, 1, 2}));
  EXPECT_FALSE(std::signbit(n.values[2]));
  const Ticks big = round_ticks(0, 5000);  // 1000 m steps, no decimals
  EXPECT_EQ(big.values, (std::vector<double>{0, 1000, 2000, 3000, 4000, 5000}));
  EXPECT_EQ(big.decimals, 0);
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{{9.29, 29.72}, {33.5, 34.8}, {-1.7, 31.4}, {0.001, 0.0013}, {1e5, 1.7e5}}) {
    const Ticks t = round_ticks(lo, hi);
    EXPECT_GE(t.values.size(), 3u) << lo << " " << hi;
    EXPECT_LE(t.values.size(), 8u) << lo << " " << hi;
    for (double v : t.values) EXPECT_TRUE(v >= lo - 1e-9 * (hi - lo) && v <= hi + 1e-9 * (hi - lo)) << v;
  }
  EXPECT_TRUE(round_ticks(3, 3).values.empty());
}

TEST(LegendTitle, LongNameUnitsAndNoEmptyParentheses) {
  Variable v;
  v.name = "water_temp";
  EXPECT_EQ(legend_title(v), "water_temp");
  v.units = "degC";
  EXPECT_EQ(legend_title(v), "water_temp (degC)");
  v.long_name = "Water Temperature";
  EXPECT_EQ(legend_title(v), "Water Temperature (degC)");
}

TEST(ScaleNote, RegionAcrossTheAntimeridianAndDepths) {
  Scene s;
  s.region = {170.5, -12.25, -175, 5};
  s.depths_m = {0, 10, 5000};
  RenderOptions o;
  o.exaggeration = 50;
  EXPECT_EQ(scale_note(s, o), "170.5E-175W, 12.25S-5N | 0-5000 m | depth x50");
}

TEST(Ranges, CheckedAndParsed) {
  EXPECT_EQ(parse_range("33.5,34.8").min, 33.5);
  EXPECT_THROW(parse_range("5,5"), Error);
  EXPECT_THROW(parse_range("6,5"), Error);
  EXPECT_THROW(parse_range("1,nan"), Error);
  EXPECT_THROW(parse_range("1,2,3"), Error);
  Variable v;
  v.range_min = 2;
  v.range_max = 9;
  RenderOptions o;
  EXPECT_EQ(colour_range(v, o).max, 9);
  o.range = ColourRange{3, 4};
  EXPECT_EQ(colour_range(v, o).min, 3);
}

TEST(View, WrittenThenAppliedGivesTheSameOptions) {
  RenderOptions o;
  o.sampling = Sampling::paper;
  o.sf = 8;
  o.proxy = ProxyKind::shell;
  o.opacity = {{0.2, 0.3, 0.5}, {0.6, 0.9, 0.25}};
  o.legend = LegendPlace::outside_right;
  o.title = "t";
  o.exaggeration = 30;
  Camera cam;
  cam.lon = 181.5;
  cam.lat = -60;
  cam.range_m = 2.5e6;
  cam.heading = 10;
  cam.pitch = 45;
  const json doc = view_document(o, cam, "salt", {33, 35}, 2.5);
  RenderOptions back;
  apply_view(doc, "v.json", back, [](const char*) { return false; });
  EXPECT_EQ(back.sampling, Sampling::paper);
  EXPECT_EQ(back.sf, 8);
  EXPECT_EQ(back.proxy, ProxyKind::shell);
  ASSERT_EQ(back.opacity.size(), 2u);
  EXPECT_EQ(back.opacity[1].alpha, 0.25);
  EXPECT_EQ(back.legend, LegendPlace::outside_right);
  EXPECT_EQ(back.title, "t");
  EXPECT_EQ(back.var, "salt");
  EXPECT_EQ(back.range->min, 33);
  EXPECT_EQ(*back.nonlinear_L, 2.5);
  EXPECT_EQ(back.camera->lon, 181.5);
  EXPECT_EQ(back.camera->range_m, 2.5e6);
  // Given on the command line: the view leaves it alone.
  RenderOptions cli;
  cli.sf = 2;
  apply_view(doc, "v.json", cli, [](const char* name) { return std::string(name) == "--sf"; });
  EXPECT_EQ(cli.sf, 2);
  EXPECT_EQ(cli.sampling, Sampling::paper);
}
