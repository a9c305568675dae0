// SPDX-License-Identifier: MIT
// PNG reading and writing through libpng's simplified API: the one PNG codec of the tools'
// textures and the renderers' images (8 bits a channel, colour values stored as given).
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "ocast/document.hpp"

namespace ocast {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 first, 4 bytes per pixel
};

// Reads any PNG as 8-bit RGBA. Error(input) naming the file when it is missing or not a PNG.
Image read_png_rgba(const std::filesystem::path& file);
// Encodes 8-bit pixels of `channels` (3: RGB, 4: RGBA) bytes, row 0 at the top; deterministic.
std::vector<std::uint8_t> encode_png(int width, int height, int channels, const std::vector<std::uint8_t>& pixels);
// Writes an image atomically (temporary name, then rename). Error(output) on failure.
void write_png_rgba(const std::filesystem::path& file, const Image& image);
// Writes the pixels into the atomic file's temporary path (the caller commits it).
void write_png(AtomicFile& out, int width, int height, int channels, const std::vector<std::uint8_t>& pixels);

// A descriptor's texture object ({path, width, height, ...}) read as RGBA: Error(input) when
// the PNG at dir/path is missing, Error(descriptor) when its size disagrees with the object.
// `where` names the descriptor file and JSON path in messages.
Image read_texture_png(const json& texture, const std::filesystem::path& dir, const std::string& where);

}  // namespace ocast
