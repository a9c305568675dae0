// SPDX-License-Identifier: MIT
// Image error metrics on 8-bit RGB(A) pixels: RMSE, PSNR, maximum error and the share of pixels
// above a threshold (all on the [0, 1] scale, as OpenImageIO's ImageBufAlgo::compare reports
// them), and SSIM (Wang et al. 2004: 11x11 Gaussian window, sigma 1.5, K1 0.01, K2 0.03, per
// RGB channel, averaged). No dependencies, so the benchmark and ocast-compare share it.
#pragma once
#include <cstdint>
#include <vector>

namespace ocast {

struct ImageMetrics {
  double rmse = 0, psnr = 0, max_error = 0, share_over = 0, ssim = 1;
};

// a and b hold width*height pixels of `channels` bytes (3 or 4; only RGB is compared).
// PSNR = 20 log10(1 / rmse), capped at 999 dB for identical images.
ImageMetrics image_metrics(const std::uint8_t* a, const std::uint8_t* b, int width, int height, int channels,
                           double threshold);
// Mean SSIM over the windows that fit inside the image, averaged over R, G and B.
double ssim(const std::uint8_t* a, const std::uint8_t* b, int width, int height, int channels);

}  // namespace ocast
