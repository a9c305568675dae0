// SPDX-License-Identifier: MIT
#include "preintegration.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ocast::render {

std::vector<float> integral_table(const std::vector<float>& transfer) {
  const std::size_t size = transfer.size() / 4;
  std::vector<float> out(transfer.size());
  if (size < 2) return out;
  const double dv = 1.0 / static_cast<double>(size - 1);
  auto tau = [&](std::size_t t) { return -std::log(1 - std::min(static_cast<double>(transfer[4 * t + 3]), 0.9999)); };
  double k[3] = {0, 0, 0}, T = 0;
  for (std::size_t t = 1; t < size; ++t) {
    const double a = tau(t - 1), b = tau(t);
    for (int c = 0; c < 3; ++c) k[c] += 0.5 * (a * transfer[4 * (t - 1) + c] + b * transfer[4 * t + c]) * dv;
    T += 0.5 * (a + b) * dv;
    for (int c = 0; c < 3; ++c) out[4 * t + c] = static_cast<float>(k[c]);
    out[4 * t + 3] = static_cast<float>(T);
  }
  return out;
}

}  // namespace ocast::render
