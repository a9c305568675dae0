// SPDX-License-Identifier: MIT
#include "ocast/png.hpp"

#include <png.h>

#include "ocast/error.hpp"

namespace ocast {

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

std::vector<std::uint8_t> encode_png(int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
  if (channels != 3 && channels != 4) throw Error(Exit::internal, "PNG encoding: " + std::to_string(channels) + " channels");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(width);
  png.height = static_cast<png_uint_32>(height);
  png.format = channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, pixels.data(), 0, nullptr))
    throw Error(Exit::internal, std::string("PNG encoding failed: ") + png.message);
  std::vector<std::uint8_t> out(size);
  if (!png_image_write_to_memory(&png, out.data(), &size, 0, pixels.data(), 0, nullptr))
    throw Error(Exit::internal, std::string("PNG encoding failed: ") + png.message);
  out.resize(size);
  return out;
}

void write_png(AtomicFile& out, int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
  const auto bytes = encode_png(width, height, channels, pixels);
  out.write(std::string(bytes.begin(), bytes.end()));
}

void write_png_rgba(const std::filesystem::path& file, const Image& image) {
  AtomicFile out(file);
  write_png(out, image.width, image.height, 4, image.rgba);
  out.commit();
}

Image read_texture_png(const json& tex, const std::filesystem::path& dir, const std::string& where) {
  const std::filesystem::path file = dir / tex.at("path").get<std::string>();
  if (!std::filesystem::exists(file)) throw Error(Exit::input, where + ".path: " + file.string() + " does not exist");
  Image img = read_png_rgba(file);
  const int w = tex.at("width").get<int>(), h = tex.at("height").get<int>();
  if (img.width != w || img.height != h)
    throw Error(Exit::descriptor, where + ": " + file.string() + " is " + std::to_string(img.width) + "x" +
                                      std::to_string(img.height) + ", the descriptor says " + std::to_string(w) + "x" +
                                      std::to_string(h));
  return img;
}

}  // namespace ocast
