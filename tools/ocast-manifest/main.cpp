// SPDX-License-Identifier: MIT
// ocast-manifest: assembles descriptors into the scene manifest the renderer reads.
#include "ocast/cli.hpp"
#include "ocast/manifest.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Assemble pack, depthid, dem and stats descriptors into a checked scene manifest", "ocast-manifest"};
  ocast::ManifestOptions o;
  app.add_option("DESCRIPTOR", o.descriptors, "Descriptor and statistics JSON files")->required();
  app.add_option("--out", o.out, "Output scene JSON; paths in it are relative to its folder")->required();
  return ocast::cli_main(app, argc, argv, [&] { ocast::run_manifest(o); });
}
