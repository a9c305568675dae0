// SPDX-License-Identifier: MIT
// The pre-integration integral functions against closed forms: a constant opacity gives a
// linear optical depth, a step gives none below it and the full extinction above.
#include <gtest/gtest.h>

#include <cmath>

#include "preintegration.hpp"

using ocast::render::integral_table;

namespace {

std::vector<float> table(int size, float alpha_below, float alpha_above, float edge) {
  std::vector<float> t(4 * static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) {
    const double v = static_cast<double>(i) / (size - 1);
    t[4 * i + 0] = 0.25f;
    t[4 * i + 1] = v < edge ? 1.0f : 0.5f;
    t[4 * i + 2] = 0.0f;
    t[4 * i + 3] = v < edge ? alpha_below : alpha_above;
  }
  return t;
}

}  // namespace

TEST(Preintegration, ConstantOpacityGivesLinearOpticalDepth) {
  const std::vector<float> k = integral_table(table(1001, 0.2f, 0.2f, 2.0f));
  const double tau = -std::log(1 - 0.2);
  for (int i : {0, 100, 500, 1000}) {
    const double v = i / 1000.0;
    EXPECT_NEAR(k[4 * i + 3], tau * v, 1e-6) << i;
    EXPECT_NEAR(k[4 * i + 0], 0.25 * tau * v, 1e-6) << i;  // K = tau c V for a constant colour
    EXPECT_NEAR(k[4 * i + 1], 1.0 * tau * v, 1e-6) << i;
  }
  // The segment from V = 0.1 to 0.5, one reference length long: the point opacity, as a
  // segment of constant value has.
  const double depth = (k[4 * 500 + 3] - k[4 * 100 + 3]) / 0.4;
  EXPECT_NEAR(1 - std::exp(-depth), 0.2, 1e-6);
}

TEST(Preintegration, StepHoldsOpticalDepthAboveTheEdgeOnly) {
  // Transparent below V = 0.9, opaque (0.9999) above: a segment from 0.5 to 1 gets the extinction
  // of its last fifth, and the colour of the opaque range.
  const std::vector<float> k = integral_table(table(16384, 0.0f, 1.0f, 0.9f));
  const int at_half = 8192, at_one = 16383;
  EXPECT_NEAR(k[4 * 9000 + 3], 0.0, 1e-9);  // V = 0.549: nothing yet
  const double tau = -std::log(1 - 0.9999), dT = k[4 * at_one + 3] - k[4 * at_half + 3];
  EXPECT_NEAR(dT, tau * 0.1, 2e-3);  // the trapezoid spreads the edge over one texel
  EXPECT_NEAR((k[4 * at_one + 1] - k[4 * at_half + 1]) / dT, 0.5, 1e-3);  // the opaque range's green
  EXPECT_NEAR((k[4 * at_one + 0] - k[4 * at_half + 0]) / dT, 0.25, 1e-6);
}
