// SPDX-License-Identifier: MIT
// libFuzzer target: CF unpacking (fill, missing, valid range, scale and offset). The result is
// NaN or finite; a raw value equal to the fill or a missing value is always missing; a valid
// result matches raw * scale + offset.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "ocast/cf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  double f[7];
  if (size < sizeof f + 1) return 0;
  std::memcpy(f, data, sizeof f);
  const std::uint8_t flags = data[sizeof f];
  ocast::Unpacker u;
  if (flags & 1) u.fill = f[0];
  if (flags & 2) u.missing.push_back(f[1]);
  if (flags & 4) u.valid_min = f[2];
  if (flags & 8) u.valid_max = f[3];
  u.valid_unpacked = flags & 16;
  if (flags & 32) {
    if (!std::isfinite(f[4]) || f[4] == 0 || !std::isfinite(f[5])) return 0;  // read_unpacker refuses these
    u.scale = f[4];
    u.offset = f[5];
  }
  const double raw = f[6];
  const double v = u.unpack(raw);
  if (!std::isnan(v) && !std::isfinite(v)) __builtin_trap();
  if ((u.fill && raw == *u.fill) || (!u.missing.empty() && raw == u.missing[0])) {
    if (!std::isnan(v)) __builtin_trap();
  }
  if (!std::isnan(v) && v != raw * u.scale + u.offset) __builtin_trap();
  return 0;
}
