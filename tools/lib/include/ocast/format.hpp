// SPDX-License-Identifier: MIT
// The on-disk formats shared by the tools and the renderer: rgb24 value encoding,
// JSON documents (descriptors, statistics, scene manifest) and their schemas,
// and atomic file replacement. Depends on nlohmann-json and valijson only.
#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ocast {

using json = nlohmann::json;

// Version of the descriptor and manifest formats this build writes and reads.
inline constexpr int kFormatMajor = 1;
inline constexpr const char* kFormatVersion = "1.0.0";

// ---- rgb24: value = min + (R*65536 + G*256 + B) / (2^24 - 1) * (max - min) ----
inline constexpr double kRgb24Levels = 16777215.0;  // 2^24 - 1
struct Rgb { std::uint8_t r, g, b; };
// Quantizes v (clamped to [min, max]) to the nearest of the 2^24 levels.
Rgb encode_rgb24(double v, double min, double max);
double decode_rgb24(Rgb c, double min, double max);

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

// Makes the path of `file` relative to folder `base` (both may be relative to the cwd).
std::string relative_path(const std::filesystem::path& file, const std::filesystem::path& base);

}  // namespace ocast
