// SPDX-License-Identifier: MIT
// ocast_metrics against OpenImageIO's ImageBufAlgo::compare and SSIM's closed forms.
#include <gtest/gtest.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <random>

#include "ocast/metrics.hpp"

namespace {

std::vector<std::uint8_t> noise(int w, int h, unsigned seed, int spread) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 255), e(-spread, spread);
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : std::clamp(128 + e(rng) + (d(rng) - 128) / 4, 0, 255));
  return px;
}

OIIO::ImageBuf buffer(const std::vector<std::uint8_t>& px, int w, int h) {
  OIIO::ImageBuf b(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::UINT8));
  b.set_pixels(b.roi(), OIIO::TypeDesc::UINT8, px.data());
  return b;
}

}  // namespace

TEST(Metrics, MatchOpenImageIOCompare) {
  const int w = 64, h = 48;
  const auto a = noise(w, h, 1, 60), b = noise(w, h, 2, 60);
  OIIO::ROI roi = buffer(a, w, h).roi();
  roi.chbegin = 0;
  roi.chend = 3;
  const float t = 20.5f / 255;  // between two 8-bit steps: no ties between float and double
  const auto r = OIIO::ImageBufAlgo::compare(buffer(a, w, h), buffer(b, w, h), t, t, roi);
  const auto m = ocast::image_metrics(a.data(), b.data(), w, h, 4, t);
  EXPECT_NEAR(m.rmse, r.rms_error, 1e-7);  // OpenImageIO accumulates in float
  EXPECT_NEAR(m.psnr, r.PSNR, 1e-5);
  EXPECT_NEAR(m.max_error, r.maxerror, 1e-6);
  // OIIO counts a pixel once when any channel fails.
  EXPECT_NEAR(m.share_over, static_cast<double>(r.nfail) / (w * h), 1e-12);
  EXPECT_GT(m.rmse, 0.05);
}

TEST(Metrics, SsimClosedForms) {
  const int w = 40, h = 30;
  const auto a = noise(w, h, 3, 50), b = noise(w, h, 4, 50);
  EXPECT_DOUBLE_EQ(ocast::ssim(a.data(), a.data(), w, h, 4), 1.0);
  EXPECT_NEAR(ocast::ssim(a.data(), b.data(), w, h, 4), ocast::ssim(b.data(), a.data(), w, h, 4), 1e-12);
  EXPECT_LT(ocast::ssim(a.data(), b.data(), w, h, 4), 0.5);
  // Constant images x and y: variances vanish and SSIM = (2xy + C1) / (x^2 + y^2 + C1).
  std::vector<std::uint8_t> x(w * h * 3, 100), y(w * h * 3, 120);
  const double C1 = (0.01 * 255) * (0.01 * 255);
  EXPECT_NEAR(ocast::ssim(x.data(), y.data(), w, h, 3), (2.0 * 100 * 120 + C1) / (100.0 * 100 + 120.0 * 120 + C1), 1e-12);
  // A shift by c of an image with variance: SSIM's structure term stays 1, the luminance term drops.
  std::vector<std::uint8_t> s(a);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (i % 4 != 3) s[i] = static_cast<std::uint8_t>(std::min(255, s[i] + 10));
  const double v = ocast::ssim(a.data(), s.data(), w, h, 4);
  EXPECT_LT(v, 1.0);
  EXPECT_GT(v, 0.98);
}
