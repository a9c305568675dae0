// SPDX-License-Identifier: MIT
// ocast-manifest's work: reads and validates descriptors and writes their scene document
// (ocast/scene.hpp: scene_document).
#pragma once
#include <string>
#include <vector>

#include "ocast/document.hpp"

namespace ocast {

struct ManifestOptions {
  std::vector<std::string> descriptors;
  std::string out;
};
json run_manifest(const ManifestOptions& o);

}  // namespace ocast
