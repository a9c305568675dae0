// SPDX-License-Identifier: MIT
#include "png_io.hpp"

#include <png.h>

#include "ocast/error.hpp"
#include "ocast/format.hpp"

namespace ocast::render {

Image read_png_rgba(const std::filesystem::path& file) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, file.c_str()))
    throw Error(Exit::input, file.string() + ": cannot read PNG: " + png.message);
  png.format = PNG_FORMAT_RGBA;
  Image img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, img.rgba.data(), 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw Error(Exit::input, file.string() + ": cannot decode PNG: " + why);
  }
  return img;
}

std::vector<std::uint8_t> encode_png_rgba(const Image& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, image.rgba.data(), 0, nullptr))
    throw Error(Exit::internal, std::string("PNG encoding failed: ") + png.message);
  std::vector<std::uint8_t> out(size);
  if (!png_image_write_to_memory(&png, out.data(), &size, 0, image.rgba.data(), 0, nullptr))
    throw Error(Exit::internal, std::string("PNG encoding failed: ") + png.message);
  out.resize(size);
  return out;
}

void write_png_rgba(const std::filesystem::path& file, const Image& image) {
  const auto bytes = encode_png_rgba(image);
  AtomicFile out(file);
  out.write(std::string(bytes.begin(), bytes.end()));
  out.commit();
}

}  // namespace ocast::render
