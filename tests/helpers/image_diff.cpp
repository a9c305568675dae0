// SPDX-License-Identifier: MIT
// ocast-test-imgdiff A.png B.png [THRESHOLD]: prints as JSON the largest per-channel
// difference (0..255), the number of pixels whose largest channel difference exceeds
// THRESHOLD (default 1), the RMSE over all channels and the pixel count.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "ocast/error.hpp"
#include "ocast/metrics.hpp"
#include "ocast/png.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: ocast-test-imgdiff A.png B.png [THRESHOLD]\n";
    return 2;
  }
  try {
    const auto a = ocast::read_png_rgba(argv[1]);
    const auto b = ocast::read_png_rgba(argv[2]);
    if (a.width != b.width || a.height != b.height) {
      std::cerr << "ocast-test-imgdiff: sizes differ\n";
      return 3;
    }
    const int threshold = argc >= 4 ? std::atoi(argv[3]) : 1;
    // Half a level above the threshold: "differs by more than T levels" without float ties.
    const auto m = ocast::image_metrics(a.rgba.data(), b.rgba.data(), a.width, a.height, 4, (threshold + 0.5) / 255.0);
    const long n = static_cast<long>(a.width) * a.height;
    std::cout << "{\"max\": " << std::lround(m.max_error * 255) << ", \"pixels_over\": " << std::lround(m.share_over * n)
              << ", \"rmse\": " << m.rmse * 255 << ", \"pixels\": " << n << "}\n";
    return 0;
  } catch (const ocast::Error& e) {
    std::cerr << "ocast-test-imgdiff: error: " << e.what() << "\n";
    return static_cast<int>(e.code());
  }
}
