// SPDX-License-Identifier: MIT
// Expected size of a classic-format NetCDF file (CDF-1, CDF-2, CDF-5), read from its header.
// netCDF-C reads past the end of a truncated classic file without an error (it returns
// zeros), so the reader compares this size with the file's before trusting any data.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace ocast {
namespace {

class Header {
 public:
  Header(std::ifstream& in, std::uint64_t file_size) : in_(in), size_(file_size) {}
  bool ok() const { return ok_ && problem_.empty(); }
  const std::string& problem() const { return problem_; }
  // A count read from the header, each of its items taking at least `bytes` bytes: more than the
  // file can hold is a corrupt header (netCDF-C would try to allocate it: 7.7 GB for one
  // fuzzed variable's dimension count).
  std::uint64_t counted(const char* what, int bytes_per_item) {
    const std::uint64_t n = non_neg();
    if (ok_ && problem_.empty() && n > size_ / static_cast<std::uint64_t>(bytes_per_item))
      problem_ = "corrupt header: it declares " + std::to_string(n) + " " + what + " in a file of " + std::to_string(size_) + " bytes";
    return n;
  }
  std::uint64_t u32() { return be(4); }
  std::uint64_t non_neg() { return be(cdf5_ ? 8 : 4); }
  std::uint64_t offset() { return be(version_ == 1 ? 4 : 8); }
  // Skips n bytes of a name or values; past the end of the file is a corrupt header (netCDF-C
  // would go on reading the counts that follow from beyond it: a fuzzed name length of 8962 in
  // a 10 kB file made it allocate 6.7 GB for a variable).
  void skip(std::uint64_t n) {
    const std::streamoff at = in_.tellg();
    if (ok_ && problem_.empty() && at >= 0 && static_cast<std::uint64_t>(at) + n > size_)
      problem_ = "corrupt header: a name or value of " + std::to_string(n) + " bytes at byte " + std::to_string(at) +
                 " runs past the end of the file (" + std::to_string(size_) + " bytes)";
    in_.seekg(static_cast<std::streamoff>(n), std::ios::cur);
    ok_ = ok_ && in_.good();
  }
  void name() { skip(pad4(counted("name bytes", 1))); }
  // An external type code: 1-6 in CDF-1/2, 1-11 in CDF-5. netCDF-C divides by the size of an
  // unknown variable type (SIGFPE in NC_check_vlen), so an unknown one is refused here.
  std::uint64_t type(const char* what) {
    const std::uint64_t t = u32();
    if (ok_ && problem_.empty() && (t < 1 || t > (cdf5_ ? 11u : 6u)))
      problem_ = "corrupt header: " + std::string(what) + " has type code " + std::to_string(t) + ", not a " + (cdf5_ ? "CDF-5" : "classic") + " type";
    return t;
  }
  void set_version(int v) {
    version_ = v;
    cdf5_ = v == 5;
  }
  void attributes() {
    std::uint64_t tag = u32(), n = counted("attributes", 12);
    if (tag == 0 && n == 0) return;
    for (std::uint64_t i = 0; i < n && ok(); ++i) {
      name();
      std::uint64_t type = this->type("an attribute"), count = counted("attribute values", std::max<int>(1, static_cast<int>(type_size(type))));
      skip(pad4(count * type_size(type)));
    }
  }
  static std::uint64_t pad4(std::uint64_t n) { return (n + 3) / 4 * 4; }
  static std::uint64_t type_size(std::uint64_t t) {
    switch (t) {
      case 1: case 2: case 7: return 1;   // byte, char, ubyte
      case 3: case 8: return 2;           // short, ushort
      case 4: case 5: case 9: return 4;   // int, float, uint
      case 6: case 10: case 11: return 8; // double, int64, uint64
      default: return 0;
    }
  }

 private:
  std::uint64_t be(int bytes) {
    unsigned char b[8] = {0};
    in_.read(reinterpret_cast<char*>(b), bytes);
    ok_ = ok_ && in_.good();
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = v << 8 | b[i];
    return v;
  }
  std::ifstream& in_;
  std::uint64_t size_;
  std::string problem_;
  bool ok_ = true, cdf5_ = false;
  int version_ = 1;
};

}  // namespace

// Returns the byte size the header implies, or nullopt when the file is not classic
// format or its header cannot be parsed (netCDF-C will then report the problem itself).
// `problem` is set when a count in the header cannot fit in the file: refuse it before nc_open.
std::optional<std::uint64_t> classic_expected_size(const std::string& file, std::string* problem) {
  std::ifstream in(file, std::ios::binary);
  char magic[4];
  if (!in.read(magic, 4) || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F') return std::nullopt;
  if (magic[3] != 1 && magic[3] != 2 && magic[3] != 5) return std::nullopt;
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(file, ec);
  if (ec) return std::nullopt;
  Header h(in, file_size);
  struct Report {
    const Header& h;
    std::string* out;
    ~Report() { if (out) *out = h.problem(); }
  } report{h, problem};
  h.set_version(magic[3]);
  std::uint64_t numrecs = h.non_neg();
  if (numrecs == (magic[3] == 5 ? UINT64_MAX : 0xFFFFFFFFull)) return std::nullopt;  // streaming
  std::vector<std::uint64_t> dims;
  std::uint64_t tag = h.u32(), n = h.counted("dimensions", 8);
  if (tag != 0 || n != 0)
    for (std::uint64_t i = 0; i < n && h.ok(); ++i) {
      h.name();
      dims.push_back(h.non_neg());
    }
  h.attributes();
  struct Var {
    bool record;
    std::uint64_t size, begin;  // size: whole variable, or one record of it
  };
  std::vector<Var> vars;
  bool sizes_known = true;
  tag = h.u32();
  n = h.counted("variables", 16);
  if (tag != 0 || n != 0)
    for (std::uint64_t i = 0; i < n && h.ok(); ++i) {
      h.name();
      std::uint64_t ndims = h.counted("dimensions of a variable", 4);
      Var v{false, 1, 0};
      for (std::uint64_t d = 0; d < ndims && h.ok(); ++d) {
        std::uint64_t id = h.non_neg();
        if (id >= dims.size()) {  // no size to compute, but the rest of the header's counts are checked
          sizes_known = false;
          continue;
        }
        if (d == 0 && dims[id] == 0) v.record = true;
        else v.size *= dims[id];
      }
      h.attributes();
      v.size *= Header::type_size(h.type("a variable"));
      h.non_neg();  // vsize: capped for large variables, so recomputed above
      v.begin = h.offset();
      vars.push_back(v);
    }
  if (!h.ok() || !sizes_known) return std::nullopt;
  std::uint64_t recsize = 0, nrecvars = 0;
  for (const Var& v : vars)
    if (v.record) {
      recsize += Header::pad4(v.size);
      ++nrecvars;
    }
  if (nrecvars == 1)
    for (const Var& v : vars)
      if (v.record) recsize = v.size;  // a single record variable is not padded
  std::uint64_t end = static_cast<std::uint64_t>(in.tellg());
  for (const Var& v : vars) {
    std::uint64_t e = v.record ? (numrecs ? v.begin + (numrecs - 1) * recsize + v.size : v.begin) : v.begin + v.size;
    end = std::max(end, e);
  }
  return end;
}

}  // namespace ocast
