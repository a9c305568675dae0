// SPDX-License-Identifier: MIT
// ocast-compare's work: OpenImageIO for reading and the classic metrics, ocast_metrics for SSIM.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <iostream>

#include "ocast/compare.hpp"

#include "ocast/document.hpp"
#include "ocast/error.hpp"
#include "ocast/metrics.hpp"

namespace ocast {
namespace {

OIIO::ImageBuf read_image(const std::string& file) {
  OIIO::ImageBuf img(file);
  if (!img.read(0, 0, true, OIIO::TypeDesc::UINT8))
    throw Error(Exit::input, file + ": cannot read image: " + img.geterror());
  if (img.nchannels() < 3) throw Error(Exit::input, file + ": needs RGB channels, has " + std::to_string(img.nchannels()));
  return img;
}

std::vector<std::uint8_t> rgb_pixels(const OIIO::ImageBuf& img) {
  const auto& s = img.spec();
  std::vector<std::uint8_t> px(static_cast<std::size_t>(s.width) * s.height * 3);
  OIIO::ROI roi = img.roi();
  roi.chbegin = 0;
  roi.chend = 3;
  img.get_pixels(roi, OIIO::TypeDesc::UINT8, px.data());
  return px;
}

}  // namespace

json run_compare(const CompareOptions& o) {
  const OIIO::ImageBuf a = read_image(o.a), b = read_image(o.b);
  const auto &sa = a.spec(), &sb = b.spec();
  if (sa.width != sb.width || sa.height != sb.height)
    throw Error(Exit::input, o.b + ": " + std::to_string(sb.width) + "x" + std::to_string(sb.height) + " does not match " + o.a +
                                 " (" + std::to_string(sa.width) + "x" + std::to_string(sa.height) + ")");
  OIIO::ROI roi = a.roi();
  roi.chbegin = 0;
  roi.chend = 3;
  const auto r = OIIO::ImageBufAlgo::compare(a, b, static_cast<float>(o.threshold), static_cast<float>(o.threshold), roi);
  // (r.error only says that some pixel exceeded the threshold.)
  const auto pa = rgb_pixels(a), pb = rgb_pixels(b);
  const double pixels = static_cast<double>(sa.width) * sa.height;
  json out = document_head("ocast-compare", "ocast-compare");
  out.update({{"a", o.a},
              {"b", o.b},
              {"width", sa.width},
              {"height", sa.height},
              {"rmse", r.rms_error},
              {"psnr", r.rms_error > 0 ? r.PSNR : 999.0},
              {"max_error", r.maxerror},
              {"threshold", o.threshold},
              {"share_over_threshold", static_cast<double>(r.nfail) / pixels},
              {"ssim", ssim(pa.data(), pb.data(), sa.width, sa.height, 3)}});
  validate_document(out, o.json_out.empty() ? "ocast-compare" : o.json_out, "ocast-compare");
  if (!o.json_out.empty()) write_text_atomic(o.json_out, dump_json(out));
  return out;
}

}  // namespace ocast
