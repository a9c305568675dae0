// SPDX-License-Identifier: MIT
// JSON documents (descriptors, statistics, scene manifest, measurements) and their schemas,
// the descriptor pieces every document shares (tool, region, axis), and atomic file
// replacement. Depends on nlohmann-json and valijson only.
#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ocast/region.hpp"

namespace ocast {

using json = nlohmann::json;

// Version of the descriptor and manifest formats this build writes and reads.
inline constexpr int kFormatMajor = 1;
inline constexpr const char* kFormatVersion = "1.0.0";

// ---- JSON documents ----
// Reads and parses a JSON file; Error(input) if unreadable, Error(descriptor) if malformed.
json read_json_file(const std::filesystem::path& file);
// Serializes deterministically (sorted keys, 2-space indent, trailing newline).
std::string dump_json(const json& doc);

// Checks `kind` and `format_version` (refusing an unknown major version), then validates
// doc against the schema of its kind. Throws Error(descriptor) with "FILE: json.path: why".
void validate_document(const json& doc, const std::string& file);
// Same, requiring a specific kind ("ocast-pack", "ocast-depthid", "ocast-dem", "ocast-stats", "ocast-scene").
void validate_document(const json& doc, const std::string& file, const std::string& kind);
// The schema text compiled into this build for a kind; throws Error(descriptor) if unknown.
const std::string& schema_text(const std::string& kind);
std::vector<std::string> schema_kinds();

// ---- Atomic output ----
// A file written under a temporary name in the target's folder and renamed over the
// target by commit(). Destroying it uncommitted removes the temporary file, so a failed
// or interrupted tool never leaves a partial file under the final name.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  void write(const std::string& bytes);  // writes the whole temporary file
  void commit();                          // fsync + rename; Error(output) on failure

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

// Writes text to file atomically (temporary name, then rename). Error(output) on failure.
void write_text_atomic(const std::filesystem::path& file, const std::string& text);

// ---- Descriptor pieces shared by every document ----
json axis_json(const RegularAxis& a);            // {first, step, count}
RegularAxis axis_from_json(const json& a);
json region_json(const Region& r);               // {west, south, east, north}
Region region_from_json(const json& r);
json tool_json(const char* name);                // {name, version}
// The common head of a document: {kind, format_version, tool: {name: tool, version}}.
json document_head(const std::string& kind, const char* tool);

// Makes the path of `file` relative to folder `base` (both may be relative to the cwd).
std::string relative_path(const std::filesystem::path& file, const std::filesystem::path& base);

}  // namespace ocast
