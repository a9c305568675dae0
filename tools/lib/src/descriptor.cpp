// SPDX-License-Identifier: MIT
#include "ocast/descriptor.hpp"

#include <openssl/evp.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "ocast/error.hpp"

namespace ocast {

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

json source_json(const std::string& input) {
  return {{"file", std::filesystem::path(input).filename().string()}, {"sha256", sha256_file(input)}};
}

void commit_with_descriptor(AtomicFile& data, const json& d, const std::string& kind) {
  const std::string file = data.target().string() + ".json";
  validate_document(d, file, kind);
  AtomicFile desc(file);
  desc.write(dump_json(d));
  data.commit();
  desc.commit();
}

void commit_with_descriptor(std::vector<std::unique_ptr<AtomicFile>>& data, const std::filesystem::path& descriptor_for,
                            const json& d, const std::string& kind) {
  const std::string file = descriptor_for.string() + ".json";
  validate_document(d, file, kind);
  AtomicFile desc(file);
  desc.write(dump_json(d));
  for (auto& f : data) f->commit();
  desc.commit();
}

}  // namespace ocast
