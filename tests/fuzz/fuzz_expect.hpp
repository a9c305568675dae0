// SPDX-License-Identifier: MIT
// What every whole-input fuzz target expects of the code it drives: success, or an ocast::Error
// (other than internal, unless allowed). Anything else escaping is a finding: its message is
// printed and the target traps, so libFuzzer saves the input.
#pragma once
#include <cstdio>
#include <exception>

#include "ocast/error.hpp"

template <class F>
void expect_success_or_refusal(F work, bool internal_is_finding = false) {
  try {
    work();
  } catch (const ocast::Error& e) {
    if (internal_is_finding && e.code() == ocast::Exit::internal) {
      std::fprintf(stderr, "internal error: %s\n", e.what());
      __builtin_trap();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "escaped: %s\n", e.what());
    __builtin_trap();
  } catch (...) {
    __builtin_trap();
  }
}
