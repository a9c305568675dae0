// SPDX-License-Identifier: MIT
// Error type and the documented exit codes shared by every OceanCast tool.
#pragma once
#include <sstream>
#include <stdexcept>
#include <string>

namespace ocast {

// Stable exit codes (documented in README.md). Codes avoid 124-127 and 137,
// which `timeout` and the shell use.
enum class Exit : int {
  ok = 0,
  internal = 1,   // a bug or an unexpected library failure
  usage = 2,      // bad command line (unknown option, malformed value)
  input = 3,      // an input file is missing, unreadable, truncated or of the wrong format
  variable = 4,   // a variable or axis is missing, of the wrong type, or not monotonic
  selection = 5,  // region / depth / time selection is empty or out of range
  memory = 6,     // the request needs more memory than the limit allows
  output = 7,     // an output file cannot be written
  descriptor = 8, // a descriptor or manifest is invalid, of an unknown version or inconsistent
  geometry = 9,   // a land polygon is unusable: unclosed or zero-area ring, unrepairable
  gl = 10,        // no usable OpenGL 4.5 context (EGL or the window system failed) or a GL failure
};

// A number as people write it in messages: up to 10 significant digits, no trailing zeros.
inline std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

class Error : public std::runtime_error {
 public:
  Error(Exit code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Exit code() const { return code_; }

 private:
  Exit code_;
};

}  // namespace ocast
