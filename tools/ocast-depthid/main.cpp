// SPDX-License-Identifier: MIT
// ocast-depthid: the depth-identification texture of a NetCDF file's vertical axis.
#include "ocast/cli.hpp"
#include "ocast/depthid.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Write the depth-identification texture (layer index and interval per depth) plus a JSON descriptor",
               "ocast-depthid"};
  ocast::DepthIdOptions o;
  app.add_option("INPUT", o.input, "NetCDF file with a vertical axis")->required();
  app.add_option("--out", o.out, "Output PNG (W x 1 RGB8); the descriptor is written to OUT.json")->required();
  app.add_option("--depth-max", o.depth_max, "Deepest depth covered (m; default: the deepest layer)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--resolution", o.resolution, "Metres per texel (default 1)")->check(CLI::PositiveNumber);
  app.add_option("--var", o.variable, "Use this variable's vertical axis (needed when the file has several)");
  ocast::add_levels(app, o.levels);
  return ocast::cli_main(app, argc, argv, [&] { ocast::run_depthid(o); });
}
