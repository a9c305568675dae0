// SPDX-License-Identifier: MIT
#include "ocast/memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "ocast/error.hpp"

namespace ocast {
namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
}  // namespace

std::size_t default_memory_limit() {
  long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return std::size_t{4} << 30;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(size) / 2;
}

std::size_t parse_bytes(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw Error(Exit::usage, "--memory-limit '" + text + "': expected a size such as 512M or 2G");
  }
  std::string unit = lower(text.substr(used));
  double mul = 1;
  if (unit.empty() || unit == "b") mul = 1;
  else if (unit == "k" || unit == "kib" || unit == "kb") mul = 1024.0;
  else if (unit == "m" || unit == "mib" || unit == "mb") mul = 1024.0 * 1024;
  else if (unit == "g" || unit == "gib" || unit == "gb") mul = 1024.0 * 1024 * 1024;
  else if (unit == "t" || unit == "tib" || unit == "tb") mul = 1024.0 * 1024 * 1024 * 1024;
  else throw Error(Exit::usage, "--memory-limit '" + text + "': unknown unit '" + unit + "'");
  if (!(v > 0)) throw Error(Exit::usage, "--memory-limit '" + text + "': must be positive");
  return static_cast<std::size_t>(v * mul);
}

std::string human_bytes(double b) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (b >= 1024.0 && u < 5) {
    b /= 1024.0;
    ++u;
  }
  std::ostringstream s;
  s.precision(u ? 1 : 0);
  s << std::fixed << b << " " << units[u];
  return s.str();
}

void check_memory(double bytes, std::size_t limit, const std::string& what) {
  if (bytes > static_cast<double>(limit))
    throw Error(Exit::memory, what + ": needs " + human_bytes(bytes) + ", more than the memory limit of " +
                                  human_bytes(static_cast<double>(limit)) + " (raise it with --memory-limit)");
}

}  // namespace ocast
