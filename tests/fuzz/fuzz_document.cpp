// SPDX-License-Identifier: MIT
// libFuzzer target: JSON parsing and schema validation of descriptors and manifests. Any input
// must either validate or be refused with ocast::Error(descriptor); nothing else may escape.
#include <cstdint>
#include <string>

#include "ocast/error.hpp"
#include "ocast/document.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ocast::json doc;
  try {
    doc = ocast::json::parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const ocast::json::exception&) {
    return 0;
  }
  try {
    ocast::validate_document(doc, "fuzz.json");
    (void)ocast::dump_json(doc);
  } catch (const ocast::Error& e) {
    if (e.code() != ocast::Exit::descriptor) __builtin_trap();
  }
  return 0;
}
