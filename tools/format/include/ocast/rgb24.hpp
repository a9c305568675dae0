// SPDX-License-Identifier: MIT
// rgb24, the value encoding of every OceanCast data texture (the pack atlas and the DEM):
// value = min + (R*65536 + G*256 + B) / (2^24 - 1) * (max - min), alpha 255 = valid, 0 = missing.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ocast/document.hpp"

namespace ocast {

inline constexpr double kRgb24Levels = 16777215.0;  // 2^24 - 1
struct Rgb { std::uint8_t r, g, b; };
// Quantizes v (clamped to [min, max]) to the nearest of the 2^24 levels.
Rgb encode_rgb24(double v, double min, double max);
double decode_rgb24(Rgb c, double min, double max);

// rgb24-encodes values into RGBA8 pixels (A = 255) and accumulates the quantization error.
class Quantizer {
 public:
  Quantizer(double min, double max) : min_(min), max_(max) {}
  void put(double v, std::uint8_t* rgba);
  json report(std::size_t missing) const;  // {max_abs_error, rms_error, valid_cells, missing_cells}
  double max_error() const { return max_err_; }

 private:
  double min_, max_, max_err_ = 0, sum_sq_ = 0;
  std::size_t n_ = 0;
};

// Decodes the width x height rectangle at (x0, y0) of an RGBA8 image (image_width pixels a row)
// into values/valid (width * height each). Output row j is image row y0 + j when north_first,
// else y0 + height-1-j, so that j always runs along the grid's latitude axis from lat.first.
// Missing texels (alpha 0) get `fill` and valid 0.
// T is float (the scene's volumes) or double (the DEM, kept at full precision).
template <class T>
void decode_rgb24_tile(const std::uint8_t* rgba, int image_width, int x0, int y0, int width, int height, double min,
                       double max, bool north_first, T fill, T* values, std::uint8_t* valid);

}  // namespace ocast
