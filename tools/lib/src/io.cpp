// SPDX-License-Identifier: MIT
#include <openssl/evp.h>

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "ocast/error.hpp"
#include "ocast/tools.hpp"

namespace ocast {

const char* const kToolVersion = OCAST_VERSION;

std::string sha256_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(Exit::input, file + ": cannot open file");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr);
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (in.gcount() > 0) EVP_DigestUpdate(ctx.get(), buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw Error(Exit::input, file + ": read error");
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx.get(), md, &len);
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < len; ++i) {
    s += hex[md[i] >> 4];
    s += hex[md[i] & 15];
  }
  return s;
}

json axis_json(const RegularAxis& a) { return {{"first", a.first}, {"step", a.step}, {"count", a.count}}; }

json region_json(const Region& r) {
  return {{"west", r.west}, {"south", r.south}, {"east", r.east}, {"north", r.north}};
}

json tool_json(const char* name) { return {{"name", name}, {"version", kToolVersion}}; }

json source_json(const std::string& input) {
  return {{"file", std::filesystem::path(input).filename().string()}, {"sha256", sha256_file(input)}};
}

void Quantizer::put(double v, std::uint8_t* p) {
  Rgb c = encode_rgb24(v, min_, max_);
  const double err = std::fabs(decode_rgb24(c, min_, max_) - v);
  max_err_ = std::max(max_err_, err);
  sum_sq_ += err * err;
  ++n_;
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = 255;
}

json Quantizer::report(std::size_t missing) const {
  return {{"max_abs_error", max_err_},
          {"rms_error", n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0},
          {"valid_cells", n_},
          {"missing_cells", missing}};
}

void commit_with_descriptor(AtomicFile& data, const json& d, const std::string& kind) {
  const std::string file = data.target().string() + ".json";
  validate_document(d, file, kind);
  AtomicFile desc(file);
  desc.write(dump_json(d));
  data.commit();
  desc.commit();
}

void write_png(const AtomicFile& out, int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
  auto png = OIIO::ImageOutput::create("png");
  if (!png) throw Error(Exit::internal, "OpenImageIO has no PNG writer");
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  spec.attribute("png:compressionLevel", 6);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // store RGB as given, not premultiplied
  if (!png->open(out.temp_path().string(), spec))
    throw Error(Exit::output, out.target().string() + ": cannot create: " + png->geterror());
  if (!png->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !png->close())
    throw Error(Exit::output, out.target().string() + ": write failed: " + png->geterror());
}

}  // namespace ocast
