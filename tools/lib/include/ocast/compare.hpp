// SPDX-License-Identifier: MIT
// ocast-compare's work: image error metrics between two renders.
#pragma once
#include <string>

#include "ocast/document.hpp"

namespace ocast {

struct CompareOptions {
  std::string a, b, json_out;
  double threshold = 1.0 / 255.0;  // share of pixels whose largest RGB difference exceeds this
};
// RMSE, PSNR, maximum error and share over threshold from OpenImageIO's ImageBufAlgo::compare
// (RGB channels), SSIM from ocast_metrics. Returns the ocast-compare document it prints or writes.
json run_compare(const CompareOptions& o);

}  // namespace ocast
