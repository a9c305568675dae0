// SPDX-License-Identifier: MIT
#include "ocast/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ocast {

ImageMetrics image_metrics(const std::uint8_t* a, const std::uint8_t* b, int w, int h, int ch, double threshold) {
  ImageMetrics m;
  double sq = 0;
  long over = 0;
  const long n = static_cast<long>(w) * h;
  for (long p = 0; p < n; ++p) {
    double pixel_max = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = std::fabs(a[p * ch + c] - b[p * ch + c]) / 255.0;
      sq += d * d;
      pixel_max = std::max(pixel_max, d);
    }
    m.max_error = std::max(m.max_error, pixel_max);
    if (pixel_max > threshold) ++over;
  }
  m.rmse = std::sqrt(sq / (3.0 * n));
  m.psnr = m.rmse > 0 ? std::min(999.0, 20.0 * std::log10(1.0 / m.rmse)) : 999.0;
  m.share_over = static_cast<double>(over) / n;
  m.ssim = ssim(a, b, w, h, ch);
  return m;
}

double ssim(const std::uint8_t* a, const std::uint8_t* b, int w, int h, int ch) {
  constexpr int r = 5;  // 11 x 11 window
  const double C1 = (0.01 * 255) * (0.01 * 255), C2 = (0.03 * 255) * (0.03 * 255);
  double g[2 * r + 1], gs = 0;
  for (int i = -r; i <= r; ++i) gs += g[i + r] = std::exp(-(i * i) / (2 * 1.5 * 1.5));
  for (double& v : g) v /= gs;
  if (w < 2 * r + 1 || h < 2 * r + 1) return std::nan("");
  const int ow = w - 2 * r, oh = h - 2 * r;
  // Separable Gaussian moments: mean of x, y, x^2, y^2, xy over each window.
  std::vector<double> rows(static_cast<std::size_t>(ow) * h * 5);
  double total = 0;
  for (int c = 0; c < 3; ++c) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < ow; ++x) {
        double s[5] = {0, 0, 0, 0, 0};
        for (int k = 0; k < 2 * r + 1; ++k) {
          const long p = static_cast<long>(y) * w + x + k;
          const double u = a[p * ch + c], v = b[p * ch + c];
          s[0] += g[k] * u;
          s[1] += g[k] * v;
          s[2] += g[k] * u * u;
          s[3] += g[k] * v * v;
          s[4] += g[k] * u * v;
        }
        std::copy(s, s + 5, &rows[(static_cast<std::size_t>(y) * ow + x) * 5]);
      }
    double sum = 0;
    for (int y = 0; y < oh; ++y)
      for (int x = 0; x < ow; ++x) {
        double s[5] = {0, 0, 0, 0, 0};
        for (int k = 0; k < 2 * r + 1; ++k)
          for (int q = 0; q < 5; ++q) s[q] += g[k] * rows[(static_cast<std::size_t>(y + k) * ow + x) * 5 + q];
        const double mx = s[0], my = s[1];
        const double vx = std::max(s[2] - mx * mx, 0.0), vy = std::max(s[3] - my * my, 0.0), cxy = s[4] - mx * my;
        sum += ((2 * mx * my + C1) * (2 * cxy + C2)) / ((mx * mx + my * my + C1) * (vx + vy + C2));
      }
    total += sum / (static_cast<double>(ow) * oh);
  }
  return total / 3.0;
}

}  // namespace ocast
