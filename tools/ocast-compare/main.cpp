// SPDX-License-Identifier: MIT
// ocast-compare: image error metrics between two renders (RMSE, PSNR, max error, share over a
// threshold, SSIM).
#include <iostream>

#include "ocast/cli.hpp"
#include "ocast/compare.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Compare two images: RMSE, PSNR, maximum error, share of pixels above a threshold, SSIM", "ocast-compare"};
  ocast::CompareOptions o;
  bool as_json = false;
  app.add_option("A", o.a, "First image (e.g. ocast-render's)")->required();
  app.add_option("B", o.b, "Second image (e.g. ocast-reference's)")->required();
  app.add_option("--threshold", o.threshold, "Per-channel difference (0..1) counted as a differing pixel (default 1/255)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--json", as_json, "Print the result as JSON");
  app.add_option("--json-out", o.json_out, "Also write the JSON to this file");
  return ocast::cli_main(app, argc, argv, [&] {
    const ocast::json r = ocast::run_compare(o);
    if (as_json) {
      std::cout << ocast::dump_json(r);
    } else {
      std::cout << "RMSE " << r["rmse"].get<double>() << "  PSNR " << r["psnr"].get<double>() << " dB  max "
                << r["max_error"].get<double>() << "  over " << r["threshold"].get<double>() << ": "
                << 100 * r["share_over_threshold"].get<double>() << "%  SSIM " << r["ssim"].get<double>() << "\n";
    }
  });
}
