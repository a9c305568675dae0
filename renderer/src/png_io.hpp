// SPDX-License-Identifier: MIT
// PNG reading and writing through libpng's simplified API (the renderer's only image library).
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace ocast::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 first, 4 bytes per pixel
};

// Reads any PNG as 8-bit RGBA. Error(input) naming the file when it is missing or not a PNG.
Image read_png_rgba(const std::filesystem::path& file);
// Encodes RGBA8 (row 0 at the top) as PNG bytes; deterministic for equal input.
std::vector<std::uint8_t> encode_png_rgba(const Image& image);
// Writes atomically (temporary name, then rename). Error(output) on failure.
void write_png_rgba(const std::filesystem::path& file, const Image& image);

}  // namespace ocast::render
