// SPDX-License-Identifier: MIT
// The memory guard of the tools (--memory-limit, exit 6 before an allocation that cannot fit).
#pragma once
#include <cstddef>
#include <string>

namespace ocast {

// Default memory limit: half of physical memory.
std::size_t default_memory_limit();
// Parses "512M", "2G", "1.5GiB", "1000000" into bytes; Error(usage) on bad text.
std::size_t parse_bytes(const std::string& text);
// Throws Error(memory) when bytes > limit; `what` says what the memory is for.
void check_memory(double bytes, std::size_t limit, const std::string& what);
std::string human_bytes(double bytes);

}  // namespace ocast
