// SPDX-License-Identifier: MIT
// ocast-test-validate FILE...: validates each OceanCast JSON document against the schema of
// its kind; prints one line per file and exits 1 if any is invalid.
#include <iostream>

#include "ocast/error.hpp"
#include "ocast/document.hpp"

int main(int argc, char** argv) {
  int failed = 0;
  for (int i = 1; i < argc; ++i) {
    try {
      ocast::validate_document(ocast::read_json_file(argv[i]), argv[i]);
      std::cout << "valid: " << argv[i] << "\n";
    } catch (const ocast::Error& e) {
      std::cout << "INVALID: " << e.what() << "\n";
      ++failed;
    }
  }
  return failed ? 1 : 0;
}
