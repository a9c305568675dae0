// SPDX-License-Identifier: MIT
// The exit code a call fails with (Exit::ok when it does not throw ocast::Error).
#pragma once
#include "ocast/error.hpp"

namespace ocast::test {
template <class F>
Exit code_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  return Exit::ok;
}
}  // namespace ocast::test
