// SPDX-License-Identifier: MIT
// ocast-manifest: the scene manifest the renderer reads, assembled from descriptors by
// scene_document (ocast/scene.hpp), which owns the format.
#include "ocast/manifest.hpp"

#include <filesystem>
#include <iostream>

#include "ocast/descriptor.hpp"
#include "ocast/error.hpp"
#include "ocast/scene.hpp"

namespace ocast {

json run_manifest(const ManifestOptions& o) {
  std::vector<DescriptorFile> docs;
  for (const std::string& f : o.descriptors) {
    json d = read_json_file(f);
    validate_document(d, f);
    docs.push_back({f, std::move(d)});
  }
  const json scene = scene_document(std::move(docs), std::filesystem::path(o.out).parent_path(),
                                    [](const std::filesystem::path& p) { return sha256_file(p.string()); });
  validate_document(scene, o.out, "ocast-scene");
  write_text_atomic(o.out, dump_json(scene));
  const json& pack = scene["variables"][0]["pack"];
  std::cerr << "ocast-manifest: wrote " << o.out << " (" << scene["variables"].size() << " variable(s)"
            << (pack.contains("time") ? ", " + std::to_string(pack["time"]["steps"].size()) + " time step(s)" : "")
            << (scene.contains("dem") ? ", DEM" : ", no DEM") << (scene.contains("proxy") ? ", proxy" : ", no proxy") << ")\n";
  return scene;
}

}  // namespace ocast
