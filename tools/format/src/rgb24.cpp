// SPDX-License-Identifier: MIT
#include "ocast/rgb24.hpp"

#include <algorithm>
#include <cmath>

namespace ocast {

Rgb encode_rgb24(double v, double min, double max) {
  double t = max > min ? (v - min) / (max - min) : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  auto q = static_cast<std::uint32_t>(std::lround(t * kRgb24Levels));
  return Rgb{static_cast<std::uint8_t>(q >> 16), static_cast<std::uint8_t>((q >> 8) & 0xff),
             static_cast<std::uint8_t>(q & 0xff)};
}

double decode_rgb24(Rgb c, double min, double max) {
  double q = static_cast<double>((std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b);
  return min + q / kRgb24Levels * (max - min);
}

void Quantizer::put(double v, std::uint8_t* p) {
  Rgb c = encode_rgb24(v, min_, max_);
  const double err = std::fabs(decode_rgb24(c, min_, max_) - v);
  max_err_ = std::max(max_err_, err);
  sum_sq_ += err * err;
  ++n_;
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = 255;
}

json Quantizer::report(std::size_t missing) const {
  return {{"max_abs_error", max_err_},
          {"rms_error", n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0},
          {"valid_cells", n_},
          {"missing_cells", missing}};
}

template <class T>
void decode_rgb24_tile(const std::uint8_t* rgba, int image_width, int x0, int y0, int width, int height, double min,
                       double max, bool north_first, T fill, T* values, std::uint8_t* valid) {
  for (int row = 0; row < height; ++row) {
    const int j = north_first ? row : height - 1 - row;
    for (int i = 0; i < width; ++i) {
      const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y0 + row) * image_width + x0 + i) * 4];
      const std::size_t at = static_cast<std::size_t>(j) * width + i;
      const bool ok = p[3] != 0;
      values[at] = ok ? static_cast<T>(decode_rgb24({p[0], p[1], p[2]}, min, max)) : fill;
      valid[at] = ok ? 1 : 0;
    }
  }
}

template void decode_rgb24_tile<float>(const std::uint8_t*, int, int, int, int, int, double, double, bool, float, float*,
                                       std::uint8_t*);
template void decode_rgb24_tile<double>(const std::uint8_t*, int, int, int, int, int, double, double, bool, double,
                                        double*, std::uint8_t*);

}  // namespace ocast
