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

json resampling_json(const Resampling& r, const std::string& units) {
  json native = {{"nx", r.native_nx}, {"ny", r.native_ny}, {"nz", r.native_nz}, {"lon", r.lon_variable},
                 {"lat", r.lat_variable}, {"vertical_coordinate", r.vertical}};
  if (!r.mask_variable.empty()) native["mask"] = r.mask_variable;
  if (!r.depth_variable.empty()) native["seabed"] = r.depth_variable;
  if (!r.zeta_variable.empty()) native["free_surface"] = r.zeta_variable;
  json j = {{"source_grid", "curvilinear"},
            {"native", native},
            {"horizontal", "bilinear inside the curvilinear cell holding each cell centre (its bilinear map inverted), over the wet corners"},
            {"vertical", "linear in true depth within each corner's column (z from the vertical coordinate's formula_terms and zeta); "
                         "the top and bottom levels' values held up to the surface and down to the seabed; missing below the local seabed"},
            {"resolution_deg", r.resolution_deg},
            {"resolution_rule", r.resolution_rule},
            {"levels_rule", r.levels_rule}};
  if (r.error_estimated)
    j["error_estimate"] = {{"method", "native field resampled at the midpoints between cell centres against the mean of the four surrounding centres"},
                           {"samples", r.error_samples}, {"max", r.error_max}, {"p99", r.error_p99}, {"rms", r.error_rms}, {"units", units}};
  return j;
}

}  // namespace ocast
