// SPDX-License-Identifier: MIT
// ocast-test-imgdiff A.png B.png [THRESHOLD]: prints as JSON the largest per-channel
// difference (0..255), the number of pixels whose largest channel difference exceeds
// THRESHOLD (default 1), the RMSE over all channels and the pixel count.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "ocast/error.hpp"
#include "png_io.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: ocast-test-imgdiff A.png B.png [THRESHOLD]\n";
    return 2;
  }
  try {
    const auto a = ocast::render::read_png_rgba(argv[1]);
    const auto b = ocast::render::read_png_rgba(argv[2]);
    if (a.width != b.width || a.height != b.height) {
      std::cerr << "ocast-test-imgdiff: sizes differ\n";
      return 3;
    }
    const int threshold = argc >= 4 ? std::atoi(argv[3]) : 1;
    int maxd = 0;
    long over1 = 0, n = 0;
    double sq = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        int pd = 0;
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4 + c;
          const int d = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
          pd = std::max(pd, d);
          sq += double(d) * d;
        }
        maxd = std::max(maxd, pd);
        if (pd > threshold) ++over1;
        ++n;
      }
    std::cout << "{\"max\": " << maxd << ", \"pixels_over\": " << over1 << ", \"rmse\": " << std::sqrt(sq / (3.0 * n))
              << ", \"pixels\": " << n << "}\n";
    return 0;
  } catch (const ocast::Error& e) {
    std::cerr << "ocast-test-imgdiff: error: " << e.what() << "\n";
    return static_cast<int>(e.code());
  }
}
