// SPDX-License-Identifier: MIT
// Colormaps oceanographers use, as 256-entry RGB8 tables.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ocast::render {

using Colormap = std::array<std::array<std::uint8_t, 3>, 256>;

// "thermal", "haline" (cmocean) or "viridis"; Error(usage) listing them otherwise.
Colormap colormap(const std::string& name);
std::vector<std::string> colormap_names();
// The default for a variable: thermal for temperature, haline for salinity, else viridis.
std::string default_colormap(const std::string& name, const std::string& long_name);

}  // namespace ocast::render
