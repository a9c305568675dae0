// SPDX-License-Identifier: MIT
// What every preprocessing tool does with its outputs: hash its sources and data files, and
// commit a data file with its validated descriptor (the descriptor last).
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ocast/cf.hpp"
#include "ocast/document.hpp"

namespace ocast {

// Lowercase hex SHA-256 of a file's bytes; Error(input) if unreadable.
std::string sha256_file(const std::string& file);
json source_json(const std::string& input);  // {file: basename, sha256}
// A curvilinear field's resampling (common.schema.json#/definitions/resampling); units of its values.
json resampling_json(const Resampling& r, const std::string& units);

// Validates the descriptor `d` of kind, writes it to OUT.json under a temporary name, then
// renames the data file and the descriptor into place (the descriptor last).
void commit_with_descriptor(AtomicFile& data, const json& d, const std::string& kind);
// The same for several data files; the descriptor is written to DESCRIPTOR_FOR.json.
void commit_with_descriptor(std::vector<std::unique_ptr<AtomicFile>>& data, const std::filesystem::path& descriptor_for,
                            const json& d, const std::string& kind);

}  // namespace ocast
