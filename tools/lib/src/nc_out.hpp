// SPDX-License-Identifier: MIT
// A NetCDF file being written by ocast-synth (internal): errors name the target, not the
// temporary file it is written to before the rename.
#pragma once
#include <netcdf.h>

#include <string>

#include "ocast/error.hpp"

namespace ocast {

class NcOut {
 public:
  NcOut(const std::string& path, const std::string& target) : target_(target) {
    check(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &id_));
  }
  ~NcOut() {
    if (id_ >= 0) nc_close(id_);
  }
  int id() const { return id_; }
  void check(int rc) const {
    if (rc != NC_NOERR) throw Error(Exit::output, target_ + ": " + nc_strerror(rc));
  }
  void text(int var, const char* name, const std::string& v) const {
    check(nc_put_att_text(id_, var, name, v.size(), v.c_str()));
  }
  int coord(const char* name, int dim, const char* units, const char* axis, const char* standard_name,
            nc_type type = NC_DOUBLE) {
    int v;
    check(nc_def_var(id_, name, type, 1, &dim, &v));
    text(v, "units", units);
    text(v, "axis", axis);
    text(v, "standard_name", standard_name);
    return v;
  }
  void close() {
    check(nc_close(id_));
    id_ = -1;
  }

 private:
  std::string target_;
  int id_ = -1;
};

}  // namespace ocast
