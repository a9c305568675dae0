// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "ocast/colour_mapping.hpp"
#include "ocast/depthid_texture.hpp"
#include "ocast/stats.hpp"

using namespace ocast;

namespace {
// 10^6 salinity-like values: mean 34.5, std 0.3, negatively skewed (a reflected gamma).
std::vector<double> salinity_like() {
  std::mt19937_64 rng(42);
  std::gamma_distribution<double> g(2.0, 1.0);  // skewness 2/sqrt(2) = 1.414
  std::vector<double> v(1000000);
  for (double& x : v) x = 34.5 - 0.3 * (g(rng) - 2.0) / std::sqrt(2.0);
  return v;
}

struct Reference {
  long double mean, std, skew;
};
// Independent check: plain two-pass central moments in long double.
Reference two_pass(const std::vector<double>& v) {
  long double s = 0;
  for (double x : v) s += x;
  const long double n = static_cast<long double>(v.size()), mean = s / n;
  long double m2 = 0, m3 = 0;
  for (double x : v) {
    long double d = x - mean;
    m2 += d * d;
    m3 += d * d * d;
  }
  m2 /= n;
  m3 /= n;
  return {mean, std::sqrt(m2), m3 / std::pow(m2, 1.5L)};
}
}  // namespace

TEST(Stats, MatchesIndependentTwoPassTo1e9) {
  auto v = salinity_like();
  Summary s = summarize(v);
  Reference r = two_pass(v);
  EXPECT_NEAR(s.mean, static_cast<double>(r.mean), 1e-9 * std::fabs(static_cast<double>(r.mean)));
  EXPECT_NEAR(s.std, static_cast<double>(r.std), 1e-9 * static_cast<double>(r.std));
  EXPECT_NEAR(s.skewness, static_cast<double>(r.skew), 1e-9 * std::fabs(static_cast<double>(r.skew)));
  EXPECT_NEAR(s.mean, 34.5, 0.01);
  EXPECT_NEAR(s.std, 0.3, 0.01);
  EXPECT_LT(s.skewness, -1.3);
  std::printf("ocast summarize: mean %.12f std %.12f skewness %.12f (two-pass long double: %.12Lf %.12Lf %.12Lf)\n",
              s.mean, s.std, s.skewness, r.mean, r.std, r.skew);
}

// Where the paper's raw-moment formula (4) loses everything (a mean 10^6 times the spread, so
// E[X^3] and 3 mu E[X^2] cancel in all their digits), the streaming central moments still agree
// with the two-pass result.
TEST(Stats, StreamingMomentsSurviveALargeOffset) {
  auto v = salinity_like();
  for (double& x : v) x += 1e6;
  Summary s = summarize(v);
  Reference r = two_pass(v);
  EXPECT_NEAR(s.std, static_cast<double>(r.std), 1e-6 * static_cast<double>(r.std));
  EXPECT_NEAR(s.skewness, static_cast<double>(r.skew), 1e-6 * std::fabs(static_cast<double>(r.skew)));
  EXPECT_LT(s.skewness, -1.3);
}

TEST(Stats, PercentilesInterpolate) {
  std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(percentile_sorted(v, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile_sorted(v, 0), 1);
  EXPECT_DOUBLE_EQ(percentile_sorted(v, 100), 4);
  EXPECT_DOUBLE_EQ(percentile_sorted(v, 25), 1.75);
}

TEST(Nonlinear, FactorFollowsThePapersSignRule) {
  EXPECT_EQ(choose_nonlinear_factor(0.0), 1.0);
  EXPECT_GT(choose_nonlinear_factor(-0.5), 1.0);
  EXPECT_LT(choose_nonlinear_factor(0.5), 1.0);
  EXPECT_GT(choose_nonlinear_factor(0.5), 0.0);
  EXPECT_NEAR(choose_nonlinear_factor(-1.64), 4.0, 0.25);  // the paper's temperature
  EXPECT_NEAR(choose_nonlinear_factor(-3.0), 6.0, 0.2);    // the paper's salinity
  EXPECT_LE(choose_nonlinear_factor(-100), 32.0);
  EXPECT_NEAR(choose_nonlinear_factor(-1e-6), 1.0, 1e-5);  // continuous at 0
}

TEST(Nonlinear, MapIsExactAtOneAndStableNearIt) {
  for (double v : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_EQ(nonlinear_map(v, 1.0), v);
    EXPECT_NEAR(nonlinear_map(v, 1.0 + 1e-10), v, 1e-9);  // no 0/0 blow-up
  }
  EXPECT_NEAR(nonlinear_map(0.5, 4.0), (2.0 - 1) / 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(nonlinear_map(1.0, 6.0), 1.0);
  EXPECT_DOUBLE_EQ(nonlinear_map(0.0, 0.2), 0.0);
  EXPECT_GT(nonlinear_map(0.5, 0.2), 0.5);  // L < 1 is concave
}

TEST(DepthId, TexelsOfHycomLevels) {
  std::vector<double> levels = {0, 2, 4, 6, 8, 10, 12, 15, 20, 25, 30, 35, 40, 45, 50, 60, 70, 80, 90, 100,
                                125, 150, 200, 250, 300, 350, 400, 500, 600, 700, 800, 900, 1000, 1250, 1500,
                                2000, 2500, 3000, 4000, 5000};
  std::size_t w = 0;
  auto px = depthid_texels(levels, 5000, 1.0, 0.1, &w);
  ASSERT_EQ(w, 5001u);
  auto R = [&](std::size_t t) { return px[t * 3]; };
  auto I = [&](std::size_t t) { return (px[t * 3 + 1] << 8 | px[t * 3 + 2]) * 0.1; };
  EXPECT_EQ(R(0), 0);
  EXPECT_DOUBLE_EQ(I(0), 2.0);
  EXPECT_EQ(R(1), 0);
  EXPECT_EQ(R(2), 1);  // at 2 m the layer at or above is layer 1
  EXPECT_EQ(R(14), 6);
  EXPECT_DOUBLE_EQ(I(14), 3.0);  // 12 -> 15
  EXPECT_EQ(R(15), 7);
  EXPECT_DOUBLE_EQ(I(15), 5.0);  // 15 -> 20
  EXPECT_EQ(R(4999), 38);
  EXPECT_DOUBLE_EQ(I(4999), 1000.0);
  EXPECT_EQ(R(5000), 39);
  EXPECT_DOUBLE_EQ(I(5000), 1000.0);  // below the deepest layer the last interval repeats
  auto coarse = depthid_texels(levels, 300, 10.0, 0.1, &w);
  EXPECT_EQ(w, 31u);
  EXPECT_EQ(coarse[30 * 3], 24);  // 300 m is layer 24
}

TEST(Stats, WeightedMomentsAndPercentilesByHand) {
  // values 1, 2, 3 with weights 1, 1, 2: mean 9/4, variance (1.5625 + 0.0625 + 2 * 0.5625) / 4.
  const std::vector<double> v{1, 2, 3}, w{1, 1, 2};
  const Summary s = summarize_weighted(v, w);
  EXPECT_DOUBLE_EQ(s.mean, 2.25);
  EXPECT_DOUBLE_EQ(s.variance, 0.6875);
  EXPECT_NEAR(s.skewness, ((-1.25 * 1.5625) + (-0.25 * 0.0625) + 2 * (0.75 * 0.5625)) / 4 / std::pow(0.6875, 1.5), 1e-12);
  // Positions 1/8, 3/8, 3/4: the median lies a third of the way from 2 to 3.
  const WeightedPercentiles p(v, w);
  EXPECT_NEAR(p(50), 2 + 1.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(p(5), 1);
  EXPECT_DOUBLE_EQ(p(99), 3);
  // Equal weights give the unweighted moments.
  const Summary e = summarize_weighted(v, {1, 1, 1}), u = summarize(v);
  EXPECT_NEAR(e.mean, u.mean, 1e-15);
  EXPECT_NEAR(e.variance, u.variance, 1e-15);
}
