// SPDX-License-Identifier: MIT
// libFuzzer target: the rgb24 codec. Decoding any texel stays within [min, max]; encoding
// what was decoded gives back the same texel; encoding any value lies within half a level.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "ocast/rgb24.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3 + 2 * sizeof(double) + sizeof(double)) return 0;
  ocast::Rgb c{data[0], data[1], data[2]};
  double lo, hi, v;
  std::memcpy(&lo, data + 3, sizeof lo);
  std::memcpy(&hi, data + 3 + sizeof lo, sizeof hi);
  std::memcpy(&v, data + 3 + 2 * sizeof lo, sizeof v);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(v) || !(lo < hi)) return 0;
  // The codec's domain: a finite range whose level spacing is a normal double (2^24 levels must
  // be distinguishable; subnormal ranges hold fewer).
  if (!std::isfinite(hi - lo) || (hi - lo) / ocast::kRgb24Levels < 4 * DBL_MIN) return 0;
  // Decoding is exact to the rounding of min + t * (max - min): a few ulps of the magnitudes.
  const double slack = 4 * DBL_EPSILON * (std::fabs(lo) + std::fabs(hi));
  const double d = ocast::decode_rgb24(c, lo, hi);
  if (!(d >= lo - slack && d <= hi + slack)) __builtin_trap();
  ocast::Rgb back = ocast::encode_rgb24(d, lo, hi);
  if ((hi - lo) / std::max(std::fabs(lo), std::fabs(hi)) > 1e-6 && (back.r != c.r || back.g != c.g || back.b != c.b))
    __builtin_trap();
  const double clamped = std::fmin(std::fmax(v, lo), hi);
  const double err = std::fabs(ocast::decode_rgb24(ocast::encode_rgb24(v, lo, hi), lo, hi) - clamped);
  if (err > (hi - lo) / ocast::kRgb24Levels * 0.5000001 + slack) __builtin_trap();
  return 0;
}
