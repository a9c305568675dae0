// SPDX-License-Identifier: MIT
// The netCDF-C pieces shared by the CF reader (cf.cpp) and the curvilinear-grid reader
// (native_grid.cpp): the checked file handle, attribute access and axis classification.
// Internal to the tools' library.
#pragma once
#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "ocast/cf.hpp"
#include "ocast/cf_time.hpp"
#include "ocast/error.hpp"

namespace ocast {

std::optional<std::uint64_t> classic_expected_size(const std::string& file, std::string* problem = nullptr);  // nc3_size.cpp

// Why a NetCDF-4/HDF5 file's metadata cannot be read without crashing the HDF5 library, found by
// reading it in a child process first; empty when it can (and for classic files). nc4_probe.cpp
std::string probe_hdf5_metadata(const std::string& path);

namespace nc {

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// RAII netCDF handle; errors name the file.
class NcFile {
 public:
  explicit NcFile(const std::string& path) : path_(path) {
    if (::access(path.c_str(), R_OK) != 0) throw Error(Exit::input, path + ": cannot open file (does it exist?)");
    std::string problem;
    (void)classic_expected_size(path, &problem);  // before netCDF-C trusts the header's counts
    if (!problem.empty()) throw Error(Exit::input, path + ": not a readable NetCDF file (" + problem + ")");
    problem = probe_hdf5_metadata(path);  // before this process lets libhdf5 read it
    if (!problem.empty()) throw Error(Exit::input, path + ": not a readable NetCDF file (" + problem + ")");
    int rc = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (rc != NC_NOERR)
      throw Error(Exit::input, path + ": not a readable NetCDF file (" + nc_strerror(rc) + ")");
    if (auto expected = classic_expected_size(path)) {
      std::error_code ec;
      auto actual = std::filesystem::file_size(path, ec);
      if (!ec && actual < *expected) {
        nc_close(id_);
        throw Error(Exit::input, path + ": truncated: its header describes " + std::to_string(*expected) +
                                     " bytes but the file has " + std::to_string(actual));
      }
    }
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  int id() const { return id_; }
  const std::string& path() const { return path_; }
  void check(int rc, const std::string& what) const {
    if (rc != NC_NOERR) throw Error(Exit::input, path_ + ": " + what + ": " + nc_strerror(rc));
  }

 private:
  std::string path_;
  int id_ = -1;
};

inline std::optional<std::string> text_att(int ncid, int varid, const char* name) {
  nc_type t;
  size_t len;
  if (nc_inq_att(ncid, varid, name, &t, &len) != NC_NOERR || t != NC_CHAR) return std::nullopt;
  std::string s(len, '\0');
  if (nc_get_att_text(ncid, varid, name, s.data()) != NC_NOERR) return std::nullopt;
  while (!s.empty() && (s.back() == '\0' || std::isspace(static_cast<unsigned char>(s.back())))) s.pop_back();
  return s;
}

inline std::optional<std::vector<double>> num_att(int ncid, int varid, const char* name, nc_type* type = nullptr) {
  nc_type t;
  size_t len;
  if (nc_inq_att(ncid, varid, name, &t, &len) != NC_NOERR || t == NC_CHAR || t == NC_STRING || len == 0)
    return std::nullopt;
  std::vector<double> v(len);
  if (nc_get_att_double(ncid, varid, name, v.data()) != NC_NOERR) return std::nullopt;
  if (type) *type = t;
  return v;
}

inline bool is_numeric(nc_type t) {
  switch (t) {
    case NC_BYTE: case NC_UBYTE: case NC_SHORT: case NC_USHORT: case NC_INT: case NC_UINT:
    case NC_INT64: case NC_UINT64: case NC_FLOAT: case NC_DOUBLE:
      return true;
    default:
      return false;
  }
}

enum class AxisKind { none, x, y, z, t };

inline bool one_of(const std::string& s, std::initializer_list<const char*> list) {
  for (const char* x : list)
    if (s == x) return true;
  return false;
}

inline AxisKind classify(int ncid, int varid, const std::string& name) {
  if (varid < 0) return AxisKind::none;
  std::string axis = lower(text_att(ncid, varid, "axis").value_or(""));
  std::string units = lower(text_att(ncid, varid, "units").value_or(""));
  std::string sn = lower(text_att(ncid, varid, "standard_name").value_or(""));
  std::string n = lower(name);
  if (axis == "x" || one_of(units, {"degrees_east", "degree_east", "degree_e", "degrees_e", "degreee", "degreese"}) ||
      sn == "longitude")
    return AxisKind::x;
  if (axis == "y" || one_of(units, {"degrees_north", "degree_north", "degree_n", "degrees_n", "degreen", "degreesn"}) ||
      sn == "latitude")
    return AxisKind::y;
  if (axis == "t" || units.find(" since ") != std::string::npos || sn == "time") return AxisKind::t;
  if (axis == "z" || text_att(ncid, varid, "positive") || one_of(sn, {"depth", "height", "altitude"}))
    return AxisKind::z;
  if (units.empty()) {
    if (one_of(n, {"lon", "longitude"})) return AxisKind::x;
    if (one_of(n, {"lat", "latitude"})) return AxisKind::y;
    if (one_of(n, {"depth", "z", "lev", "level"})) return AxisKind::z;
    if (n == "time") return AxisKind::t;
  }
  return AxisKind::none;
}


// The variable named `wanted`, or else the first with that standard_name; Error(variable)
// listing the gridded variables when there is none.
int find_variable(const NcFile& f, const std::string& wanted);

// read_field for a variable on a curvilinear grid (native_grid.cpp); nullopt for any other.
std::optional<Field> read_curvilinear(const NcFile& f, const ReadRequest& request);

// Whether variable lies on a curvilinear grid, and then its time axis (none without one).
bool read_curvilinear_time_axis(const NcFile& f, const std::string& variable, std::size_t limit, std::optional<TimeAxis>& axis);

// A Field with the variable's names and units filled in (no grid, no values).
Field field_head(const NcFile& f, int varid, const std::string& name);

// The time coordinate variable `varid` (dimension `name` of `size` steps) decoded by its CF
// units and calendar (cf.cpp).
TimeAxis read_time_variable(const NcFile& f, int varid, const std::string& name, std::size_t size, std::size_t limit);

}  // namespace nc
}  // namespace ocast
