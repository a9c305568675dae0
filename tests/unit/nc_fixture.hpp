// SPDX-License-Identifier: MIT
// Small NetCDF files written with netCDF-C for the unit tests.
#pragma once
#include <netcdf.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ocast::test {

inline void nc_ok(int rc) {
  if (rc != NC_NOERR) throw std::runtime_error(nc_strerror(rc));
}

inline std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("ocast-unit-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// A file with lon(nx), lat(ny), optional depth(nz) and one variable `v` of the given type
// over (depth, lat, lon); attributes are set by `attrs` before enddef, data by `data`.
struct GridSpec {
  std::vector<double> lon, lat, depth;
  nc_type type = NC_FLOAT;
  std::string depth_positive = "down";
  bool with_time = false;
  std::size_t ntime = 1;
  nc_type coord_type = NC_DOUBLE;  // of lon and lat
};

template <class Attrs, class Data>
std::string write_grid(const std::string& name, const GridSpec& g, Attrs attrs, Data data) {
  auto path = (temp_dir() / name).string();
  int id, dt = -1, dz = -1, dy, dx, vx, vy, vz, vt, v;
  nc_ok(nc_create(path.c_str(), NC_CLOBBER, &id));
  if (g.with_time) {
    nc_ok(nc_def_dim(id, "time", g.ntime, &dt));
    nc_ok(nc_def_var(id, "time", NC_DOUBLE, 1, &dt, &vt));
    nc_ok(nc_put_att_text(id, vt, "units", 30, "hours since 2000-01-01 00:00:00"));
  }
  if (!g.depth.empty()) {
    nc_ok(nc_def_dim(id, "depth", g.depth.size(), &dz));
    nc_ok(nc_def_var(id, "depth", NC_DOUBLE, 1, &dz, &vz));
    nc_ok(nc_put_att_text(id, vz, "positive", g.depth_positive.size(), g.depth_positive.c_str()));
    nc_ok(nc_put_att_text(id, vz, "units", 1, "m"));
  }
  nc_ok(nc_def_dim(id, "lat", g.lat.size(), &dy));
  nc_ok(nc_def_dim(id, "lon", g.lon.size(), &dx));
  nc_ok(nc_def_var(id, "lat", g.coord_type, 1, &dy, &vy));
  nc_ok(nc_put_att_text(id, vy, "units", 13, "degrees_north"));
  nc_ok(nc_def_var(id, "lon", g.coord_type, 1, &dx, &vx));
  nc_ok(nc_put_att_text(id, vx, "units", 12, "degrees_east"));
  std::vector<int> dims;
  if (g.with_time) dims.push_back(dt);
  if (!g.depth.empty()) dims.push_back(dz);
  dims.push_back(dy);
  dims.push_back(dx);
  nc_ok(nc_def_var(id, "v", g.type, static_cast<int>(dims.size()), dims.data(), &v));
  attrs(id, v);
  nc_ok(nc_enddef(id));
  if (g.with_time) {
    std::vector<double> t(g.ntime);
    for (std::size_t i = 0; i < g.ntime; ++i) t[i] = static_cast<double>(i);
    nc_ok(nc_put_var_double(id, vt, t.data()));
  }
  if (!g.depth.empty()) nc_ok(nc_put_var_double(id, vz, g.depth.data()));
  nc_ok(nc_put_var_double(id, vy, g.lat.data()));
  nc_ok(nc_put_var_double(id, vx, g.lon.data()));
  data(id, v);
  nc_ok(nc_close(id));
  return path;
}

inline std::vector<double> range(double first, double step, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = first + step * static_cast<double>(i);
  return v;
}

}  // namespace ocast::test
