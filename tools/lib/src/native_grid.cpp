// SPDX-License-Identifier: MIT
// Curvilinear (ROMS) grids resampled onto the regular grid (ocast/native_grid.hpp).
#include "ocast/native_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "netcdf_file.hpp"
#include "ocast/earth.hpp"
#include "ocast/error.hpp"
#include "ocast/memory.hpp"

namespace ocast {

namespace {

using namespace nc;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 3.14159265358979323846 / 180.0;

enum class Vertical { none, depth, parametric };

// A variable on a curvilinear grid and the grid as the file describes it.
struct Native {
  std::string what;  // "FILE: variable 'NAME'"
  int varid = -1;
  std::string name;
  nc_type type = NC_NAT;
  std::size_t ndims = 0;
  int px = -1, py = -1, pz = -1, pt = -1;  // positions in the variable's dimensions
  std::size_t nx = 0, ny = 0, nz = 1, nt = 0;
  int tvarid = -1;
  std::string tname;
  Resampling info;
  std::vector<double> lon, lat;     // ny * nx; longitudes continuous from lon[0]
  std::vector<double> h;            // seabed depth (m, positive down); empty when absent
  std::vector<std::uint8_t> wet;    // 1 = water (all 1 without a mask)
  int zeta_varid = -1;
  bool zeta_has_time = false;
  Vertical vertical = Vertical::none;
  SLevels s;
  std::vector<double> z_depths;     // Vertical::depth: the axis in metres, positive down
  std::vector<double> pm, pn;       // 1 / metres; empty when absent
  std::vector<int> dims, grid_dims; // netCDF ids: the variable's and the 2-D coordinates' dimensions
  int vlon = -1, vlat = -1, zvar = -1;
  std::string h_name = "h", zeta_name;

  std::size_t plane() const { return nx * ny; }
  // Depth of level k in column c at surface elevation zeta.
  double depth(std::size_t k, std::size_t c, double zeta) const {
    if (vertical == Vertical::parametric) return s_level_depth(s, k, h[c], zeta);
    if (vertical == Vertical::depth) return z_depths[k];
    return 0.0;
  }
};

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

std::string dim_name(int ncid, int dimid) {
  char dn[NC_MAX_NAME + 1];
  nc_inq_dimname(ncid, dimid, dn);
  return dn;
}

std::vector<int> dim_ids(int ncid, int varid) {
  int nd = 0;
  nc_inq_varndims(ncid, varid, &nd);
  std::vector<int> ids(static_cast<std::size_t>(nd));
  if (nd > 0) nc_inq_vardimid(ncid, varid, ids.data());
  return ids;
}

std::string var_name(int ncid, int varid) {
  char nm[NC_MAX_NAME + 1];
  nc_inq_varname(ncid, varid, nm);
  return nm;
}

// "s: s_rho C: Cs_r eta: zeta depth: h depth_c: hc" as term -> variable.
std::map<std::string, std::string> parse_formula_terms(const std::string& text, const std::string& what) {
  std::map<std::string, std::string> terms;
  const auto w = words(text);
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i].size() < 2 || w[i].back() != ':' || i + 1 >= w.size() || w[i + 1].back() == ':')
      throw Error(Exit::variable, what + ": formula_terms '" + text + "' is not a list of 'term: variable' pairs");
    terms[w[i].substr(0, w[i].size() - 1)] = w[i + 1];
    ++i;
  }
  return terms;
}

// The 2-D longitude and latitude variables of varid: from its coordinates attribute, else (no
// attribute, or one naming Cartesian x_rho/y_rho as ROMS writes for h) any 2-D variables on its
// last two dimensions classified as longitude and latitude.
std::pair<int, int> find_lon_lat(int ncid, int varid, const std::vector<int>& dims) {
  auto pick = [&](const std::vector<int>& candidates) {
    int lon = -1, lat = -1;
    for (int v : candidates) {
      if (dim_ids(ncid, v).size() != 2) continue;
      AxisKind k = classify(ncid, v, var_name(ncid, v));
      if (k == AxisKind::x && lon < 0) lon = v;
      if (k == AxisKind::y && lat < 0) lat = v;
    }
    return std::make_pair(lon, lat);
  };
  std::vector<int> named;
  if (auto c = text_att(ncid, varid, "coordinates"))
    for (const std::string& n : words(*c)) {
      int v;
      if (nc_inq_varid(ncid, n.c_str(), &v) == NC_NOERR) named.push_back(v);
    }
  if (auto found = pick(named); found.first >= 0 && found.second >= 0) return found;
  if (dims.size() < 2) return {-1, -1};
  std::vector<int> on_grid;
  int nvars = 0;
  nc_inq_nvars(ncid, &nvars);
  for (int v = 0; v < nvars; ++v)
    if (dim_ids(ncid, v) == std::vector<int>{dims[dims.size() - 2], dims.back()}) on_grid.push_back(v);
  return pick(on_grid);
}

// A 1-D variable on dimension dimid named by varid's coordinates or time attribute: ROMS
// initial files put ocean_time(time) on a dimension named time, with no variable of that name.
int coordinate_on(int ncid, int varid, int dimid) {
  std::vector<std::string> names;
  for (const char* att : {"coordinates", "time"})
    if (auto a = text_att(ncid, varid, att))
      for (const std::string& w : words(*a)) names.push_back(w);
  for (const std::string& n : names) {
    int v;
    if (nc_inq_varid(ncid, n.c_str(), &v) == NC_NOERR && dim_ids(ncid, v) == std::vector<int>{dimid}) return v;
  }
  return -1;
}

std::vector<double> read_2d(const NcFile& f, int varid, std::size_t n, const std::string& what, std::size_t limit) {
  check_memory(static_cast<double>(n) * sizeof(double), limit, what);
  std::vector<double> v(n);
  f.check(nc_get_var_double(f.id(), varid, v.data()), "reading " + what);
  Unpacker u = read_unpacker(f.id(), varid, what);
  for (double& x : v) x = u.unpack(x);
  return v;
}

// A 2-D variable on the grid's dimensions named by a formula term or by its ROMS name.
int grid_variable(const NcFile& f, const std::vector<int>& grid_dims, const std::string& name) {
  int v;
  if (name.empty() || nc_inq_varid(f.id(), name.c_str(), &v) != NC_NOERR) return -1;
  return dim_ids(f.id(), v) == grid_dims ? v : -1;
}

// The variable's dimensions, its 2-D longitudes and latitudes and its time and vertical axes;
// false when it has none (a regular grid or no horizontal coordinates: cf.cpp's to read).
bool inspect_layout(const NcFile& f, const std::string& variable, Native& g) {
  const int ncid = f.id();
  g.varid = find_variable(f, variable);
  g.name = var_name(ncid, g.varid);
  g.what = f.path() + ": variable '" + g.name + "'";
  g.dims = dim_ids(ncid, g.varid);
  g.ndims = g.dims.size();
  for (int d : g.dims) {  // a 1-D longitude or latitude axis: a regular grid, read by cf.cpp
    int cv;
    const std::string dn = dim_name(ncid, d);
    if (nc_inq_varid(ncid, dn.c_str(), &cv) == NC_NOERR && dim_ids(ncid, cv).size() == 1) {
      AxisKind k = classify(ncid, cv, dn);
      if (k == AxisKind::x || k == AxisKind::y) return false;
    }
  }
  std::tie(g.vlon, g.vlat) = find_lon_lat(ncid, g.varid, g.dims);
  if (g.vlon < 0 || g.vlat < 0) return false;
  g.info.lon_variable = var_name(ncid, g.vlon);
  g.info.lat_variable = var_name(ncid, g.vlat);
  g.grid_dims = dim_ids(ncid, g.vlon);
  for (int d : g.grid_dims) {
    const std::string dn = lower(dim_name(ncid, d));
    for (const char* stagger : {"_u", "_v", "_psi"})
      if (dn.size() > std::string(stagger).size() && dn.compare(dn.size() - std::string(stagger).size(), std::string::npos, stagger) == 0)
        throw Error(Exit::variable, g.what + ": lies on the staggered ROMS " + std::string(stagger + 1) + " points (dimension '" +
                                        dim_name(ncid, d) + "'); destaggering is not supported: average it to rho points first, or use a rho-point variable (temp, salt)");
  }
  if (dim_ids(ncid, g.vlat) != g.grid_dims)
    throw Error(Exit::variable, g.what + ": its longitudes '" + g.info.lon_variable + "' and latitudes '" + g.info.lat_variable + "' lie on different dimensions");
  if (g.dims.size() < 2 || g.dims[g.dims.size() - 2] != g.grid_dims[0] || g.dims.back() != g.grid_dims[1])
    throw Error(Exit::variable, g.what + ": its last two dimensions must be those of '" + g.info.lon_variable + "' (" +
                                    dim_name(ncid, g.grid_dims[0]) + ", " + dim_name(ncid, g.grid_dims[1]) + ")");
  g.py = static_cast<int>(g.dims.size()) - 2;
  g.px = static_cast<int>(g.dims.size()) - 1;
  nc_inq_dimlen(ncid, g.grid_dims[0], &g.ny);
  nc_inq_dimlen(ncid, g.grid_dims[1], &g.nx);
  if (g.nx < 2 || g.ny < 2) throw Error(Exit::variable, g.what + ": a curvilinear grid needs at least 2 x 2 points");
  f.check(nc_inq_vartype(ncid, g.varid, &g.type), "variable '" + g.name + "'");
  if (!is_numeric(g.type)) throw Error(Exit::variable, g.what + ": not numeric");

  // The other dimensions: time, the vertical coordinate, or of length 1.
  for (std::size_t p = 0; p + 2 < g.dims.size(); ++p) {
    const std::string dn = dim_name(ncid, g.dims[p]);
    std::size_t len = 0;
    nc_inq_dimlen(ncid, g.dims[p], &len);
    int cv = -1;
    if (nc_inq_varid(ncid, dn.c_str(), &cv) != NC_NOERR || dim_ids(ncid, cv).size() != 1) cv = coordinate_on(ncid, g.varid, g.dims[p]);
    const std::string sn = cv >= 0 ? text_att(ncid, cv, "standard_name").value_or("") : "";
    const AxisKind k = cv >= 0 ? classify(ncid, cv, dn) : AxisKind::none;
    const bool parametric = one_of(sn, {"ocean_s_coordinate_g1", "ocean_s_coordinate_g2", "ocean_s_coordinate", "ocean_sigma_coordinate"});
    if (parametric || k == AxisKind::z) {
      if (g.pz >= 0) throw Error(Exit::variable, g.what + ": two vertical axes");
      g.pz = static_cast<int>(p);
      g.nz = len;
      g.zvar = cv;
      g.info.vertical = parametric ? sn : "depth";
      g.vertical = parametric ? Vertical::parametric : Vertical::depth;
    } else if (k == AxisKind::t) {
      g.pt = static_cast<int>(p);
      g.nt = len;
      g.tvarid = cv;
      g.tname = dn;
    } else if (len != 1) {
      std::string hint = sn.rfind("ocean_", 0) == 0 ? " (vertical coordinate '" + sn + "' is not supported)" : "";
      throw Error(Exit::variable, g.what + ": dimension '" + dn + "' (size " + std::to_string(len) +
                                      ") is not a recognised vertical or time axis" + hint);
    }
  }
  if (g.vertical == Vertical::none) g.info.vertical = "none";
  g.info.native_nx = g.nx;
  g.info.native_ny = g.ny;
  g.info.native_nz = g.nz;

  return true;
}

// The vertical coordinate: its formula terms name the seabed, the free surface and the stretching.
void inspect_vertical(const NcFile& f, Native& g) {
  // The vertical coordinate's formula terms name the seabed, the free surface and the stretching.
  const int ncid = f.id();
  std::map<std::string, std::string> terms;
  if (g.vertical == Vertical::parametric) {
    const std::string zwhat = f.path() + ": vertical coordinate '" + var_name(ncid, g.zvar) + "'";
    auto ft = text_att(ncid, g.zvar, "formula_terms");
    if (!ft) throw Error(Exit::variable, zwhat + ": standard_name " + g.info.vertical + " but no formula_terms attribute");
    terms = parse_formula_terms(*ft, zwhat);
    auto term = [&](const char* t, bool required) -> std::string {
      auto it = terms.find(t);
      if (it == terms.end()) {
        if (required) throw Error(Exit::variable, zwhat + ": formula_terms lacks the '" + t + "' term " + g.info.vertical + " needs");
        return "";
      }
      int v;
      if (nc_inq_varid(ncid, it->second.c_str(), &v) != NC_NOERR)
        throw Error(Exit::variable, zwhat + ": formula_terms names '" + it->second + "' (" + t + "), which the file lacks");
      return it->second;
    };
    const bool sigma = g.info.vertical == "ocean_sigma_coordinate";
    const std::string s_name = term(sigma ? "sigma" : "s", true);
    g.h_name = term("depth", false);
    if (g.h_name.empty())
      throw Error(Exit::variable, zwhat + ": formula_terms has no 'depth' term: s-levels cannot be placed without the seabed depth h "
                                          "(a ROMS grid file without h is not supported)");
    g.zeta_name = term("eta", false);
    g.s.kind = sigma ? SCoordinate::sigma
               : g.info.vertical == "ocean_s_coordinate" ? SCoordinate::classic
               : g.info.vertical == "ocean_s_coordinate_g1" ? SCoordinate::g1 : SCoordinate::g2;
    auto read_1d = [&](const std::string& n, std::size_t want, const char* t) {
      int v;
      nc_inq_varid(ncid, n.c_str(), &v);
      std::size_t len = 1;
      for (int d : dim_ids(ncid, v)) {
        std::size_t l;
        nc_inq_dimlen(ncid, d, &l);
        len *= l;
      }
      if (len != want)
        throw Error(Exit::variable, zwhat + ": '" + n + "' (" + t + ") has " + std::to_string(len) + " values, expected " + std::to_string(want));
      std::vector<double> x(len);
      f.check(nc_get_var_double(ncid, v, x.data()), "reading '" + n + "'");
      for (double y : x)
        if (!std::isfinite(y)) throw Error(Exit::variable, zwhat + ": '" + n + "' (" + t + ") holds a non-finite value");
      return x;
    };
    g.s.s = read_1d(s_name, g.nz, sigma ? "sigma" : "s");
    for (double x : g.s.s)
      if (x < -1 - 1e-9 || x > 1e-9) throw Error(Exit::variable, zwhat + ": s values must lie in [-1, 0] (found " + num(x) + ")");
    if (g.s.kind == SCoordinate::g1 || g.s.kind == SCoordinate::g2) {
      g.s.C = read_1d(term("C", true), g.nz, "C");
      g.s.depth_c = read_1d(term("depth_c", true), 1, "depth_c")[0];
    } else if (g.s.kind == SCoordinate::classic) {
      g.s.a = read_1d(term("a", true), 1, "a")[0];
      g.s.b = read_1d(term("b", true), 1, "b")[0];
      g.s.depth_c = read_1d(term("depth_c", true), 1, "depth_c")[0];
    }
  } else if (g.vertical == Vertical::depth) {
    const std::string units = lower(text_att(ncid, g.zvar, "units").value_or(""));
    if (!one_of(units, {"m", "meter", "meters", "metre", "metres"}))
      throw Error(Exit::variable, f.path() + ": vertical coordinate '" + var_name(ncid, g.zvar) + "' has units '" + units +
                                      "', not metres, and no standard_name of a CF parametric coordinate (ocean_s_coordinate_g1/g2, "
                                      "ocean_s_coordinate, ocean_sigma_coordinate) with formula_terms, so its levels cannot be placed "
                                      "(ROMS files before CF-1.4 lack them: add standard_name and formula_terms, e.g. with ncatted)");
    std::vector<double> z(g.nz);
    f.check(nc_get_var_double(ncid, g.zvar, z.data()), "reading the vertical axis");
    auto pos = text_att(ncid, g.zvar, "positive");
    const bool up = pos ? lower(*pos) == "up" : std::all_of(z.begin(), z.end(), [](double v) { return v <= 0; });
    for (double& v : z) v = up ? -v : v;
    require_monotonic(z, f.path() + ": axis '" + var_name(ncid, g.zvar) + "'");
    g.z_depths = z;
  }
}

// The grid's arrays: longitudes (made continuous), latitudes, seabed, wet mask, free surface and metrics.
void read_grid_arrays(const NcFile& f, Native& g, std::size_t limit) {
  const int ncid = f.id();

  const std::size_t n = g.plane();
  g.lon = read_2d(f, g.vlon, n, f.path() + ": '" + g.info.lon_variable + "'", limit);
  g.lat = read_2d(f, g.vlat, n, f.path() + ": '" + g.info.lat_variable + "'", limit);
  for (std::size_t c = 0; c < n; ++c)
    if (!std::isfinite(g.lon[c]) || !std::isfinite(g.lat[c]) || std::fabs(g.lat[c]) > 90)
      throw Error(Exit::variable, f.path() + ": '" + g.info.lon_variable + "'/'" + g.info.lat_variable + "' hold a missing or out-of-range coordinate at point " + std::to_string(c));
  // Longitudes made continuous across the antimeridian: down the first column, then along each
  // row. A grid around a pole cannot be made continuous: some column then jumps by a turn.
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      const std::size_t c = j * g.nx + i;
      if (c == 0) continue;
      const double ref = i > 0 ? g.lon[c - 1] : g.lon[c - g.nx];
      g.lon[c] = ref + std::remainder(g.lon[c] - ref, 360.0);
      if (j > 0 && std::fabs(g.lon[c] - g.lon[c - g.nx]) > 90)
        throw Error(Exit::variable, f.path() + ": '" + g.info.lon_variable + "' turns around a pole (point " + std::to_string(i) + ", " +
                                        std::to_string(j) + "); curvilinear grids over a pole are not supported");
    }
  if (int hv = grid_variable(f, g.grid_dims, g.h_name); hv >= 0) {
    g.h = read_2d(f, hv, n, f.path() + ": '" + g.h_name + "'", limit);
    g.info.depth_variable = g.h_name;
  } else if (g.vertical == Vertical::parametric) {
    throw Error(Exit::variable, f.path() + ": '" + g.h_name + "' (the seabed depth of the s-levels) is not a 2-D variable on the grid's dimensions");
  }
  // The wet mask: ROMS names it after the longitudes (lon_rho -> mask_rho).
  g.wet.assign(n, 1);
  const std::string suffix = g.info.lon_variable.rfind("lon", 0) == 0 ? g.info.lon_variable.substr(3) : "";
  if (int mv = grid_variable(f, g.grid_dims, "mask" + suffix); mv >= 0) {
    const std::vector<double> m = read_2d(f, mv, n, f.path() + ": 'mask" + suffix + "'", limit);
    for (std::size_t c = 0; c < n; ++c) g.wet[c] = !std::isnan(m[c]) && m[c] > 0.5;
    g.info.mask_variable = "mask" + suffix;
  }
  for (std::size_t c = 0; c < g.h.size(); ++c)
    if (std::isnan(g.h[c])) g.wet[c] = 0;
    else if (g.wet[c] && g.h[c] <= 0 && g.vertical == Vertical::parametric)
      throw Error(Exit::variable, f.path() + ": '" + g.h_name + "' is " + num(g.h[c]) + " m at a wet point; the seabed depth must be positive");
  if (!g.zeta_name.empty()) {
    int zv = -1;
    nc_inq_varid(ncid, g.zeta_name.c_str(), &zv);
    std::vector<int> zd = dim_ids(ncid, zv);
    if (zd.size() >= 2 && zd[zd.size() - 2] == g.grid_dims[0] && zd.back() == g.grid_dims[1] &&
        (zd.size() == 2 || (zd.size() == 3 && g.pt >= 0 && zd[0] == g.dims[static_cast<std::size_t>(g.pt)]))) {
      g.zeta_varid = zv;
      g.zeta_has_time = zd.size() == 3;
      g.info.zeta_variable = g.zeta_name;
    } else {
      throw Error(Exit::variable, f.path() + ": free surface '" + g.zeta_name + "' must lie on (time,) " +
                                      dim_name(ncid, g.grid_dims[0]) + ", " + dim_name(ncid, g.grid_dims[1]));
    }
  }
  if (int a = grid_variable(f, g.grid_dims, "pm"), b = grid_variable(f, g.grid_dims, "pn"); a >= 0 && b >= 0) {
    g.pm = read_2d(f, a, n, f.path() + ": 'pm'", limit);
    g.pn = read_2d(f, b, n, f.path() + ": 'pn'", limit);
  }
}

std::optional<Native> inspect_native(const NcFile& f, const std::string& variable, bool read_grid, std::size_t limit) {
  Native g;
  if (!inspect_layout(f, variable, g)) return std::nullopt;
  inspect_vertical(f, g);
  if (read_grid) read_grid_arrays(f, g, limit);
  return g;
}

// The free surface of one time step (zeros without zeta).
std::vector<double> read_zeta(const NcFile& f, const Native& g, std::size_t step) {
  std::vector<double> z(g.plane(), 0.0);
  if (g.zeta_varid < 0) return z;
  std::vector<size_t> start{0, 0}, count{g.ny, g.nx};
  if (g.zeta_has_time) {
    start.insert(start.begin(), step);
    count.insert(count.begin(), 1);
  }
  f.check(nc_get_vara_double(f.id(), g.zeta_varid, start.data(), count.data(), z.data()), "reading '" + g.info.zeta_variable + "'");
  Unpacker u = read_unpacker(f.id(), g.zeta_varid, f.path() + ": '" + g.info.zeta_variable + "'");
  for (double& x : z) {
    x = u.unpack(x);
    if (std::isnan(x)) x = 0;  // land points
  }
  return z;
}

// The variable's values at one time step, level-major: (k * ny + j) * nx + i.
std::vector<double> read_values(const NcFile& f, const Native& g, std::size_t step, std::size_t limit) {
  check_memory(static_cast<double>(g.plane()) * static_cast<double>(g.nz) * sizeof(double) * 2.5, limit,
               g.what + " (" + std::to_string(g.nx) + " x " + std::to_string(g.ny) + " x " + std::to_string(g.nz) + " native cells)");
  std::vector<size_t> start(g.ndims, 0), count(g.ndims, 1);
  if (g.pt >= 0) start[static_cast<std::size_t>(g.pt)] = step;
  if (g.pz >= 0) count[static_cast<std::size_t>(g.pz)] = g.nz;
  count[static_cast<std::size_t>(g.py)] = g.ny;
  count[static_cast<std::size_t>(g.px)] = g.nx;
  std::vector<double> v(g.plane() * g.nz);
  int rc = nc_get_vara_double(f.id(), g.varid, start.data(), count.data(), v.data());
  if (rc != NC_NOERR && rc != NC_ERANGE)
    throw Error(Exit::input, g.what + ": reading failed: " + nc_strerror(rc) + " (truncated or corrupt file?)");
  Unpacker u = read_unpacker(f.id(), g.varid, g.what);
  for (double& x : v) x = u.unpack(x);
  return v;
}

void check_step(const Native& g, std::size_t step) {
  if (g.pt >= 0 && step >= g.nt)
    throw Error(Exit::selection, g.what + ": --time " + std::to_string(step) + " is out of range (axis '" + g.tname + "' has " +
                                     std::to_string(g.nt) + " steps)");
  if (g.pt < 0 && step != 0)
    throw Error(Exit::selection, g.what + ": --time " + std::to_string(step) + " given but the variable has no time axis");
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The median distance between neighbouring points along both grid directions, in degrees of arc.
double median_spacing(const Native& g) {
  std::vector<double> d;
  d.reserve(2 * g.plane());
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      const std::size_t c = j * g.nx + i;
      const double cl = std::cos(g.lat[c] * kDeg);
      if (i + 1 < g.nx) d.push_back(std::hypot((g.lon[c + 1] - g.lon[c]) * cl, g.lat[c + 1] - g.lat[c]));
      if (j + 1 < g.ny) d.push_back(std::hypot((g.lon[c + g.nx] - g.lon[c]) * cl, g.lat[c + g.nx] - g.lat[c]));
    }
  return median(d);
}

double round_significant(double x, int digits) {
  if (!(x > 0)) return x;
  const double p = std::pow(10.0, std::floor(std::log10(x)) - (digits - 1));
  return std::round(x / p) * p;
}

// Regular cell centres spanning [lo, hi] at step, centred.
RegularAxis span_axis(double lo, double hi, double step) {
  RegularAxis a;
  a.count = static_cast<std::size_t>(std::floor((hi - lo) / step + 1e-9)) + 1;
  a.step = step;
  a.first = lo + ((hi - lo) - static_cast<double>(a.count - 1) * step) / 2;
  return a;
}

// Where each regular cell centre lies in the curvilinear grid: the cell (its (j, i) corner as
// j * nx + i) and the bilinear coordinates inside it; cell -1 outside the grid.
struct Located {
  std::int64_t cell = -1;
  double u = 0, v = 0;
};

// A native cell spanning more regular cells than this along either axis is skipped (reported):
// it is folded or corrupt, and scanning it would cost its area for nothing.
constexpr double kMaxCellSpan = 256;

std::vector<Located> locate(const Native& g, const RegularAxis& lon, const RegularAxis& lat) {
  std::vector<Located> loc(lon.count * lat.count);
  std::size_t skipped = 0;
  for (std::size_t j = 0; j + 1 < g.ny; ++j)
    for (std::size_t i = 0; i + 1 < g.nx; ++i) {
      const std::size_t c[4] = {j * g.nx + i, j * g.nx + i + 1, (j + 1) * g.nx + i + 1, (j + 1) * g.nx + i};
      double x[4], y[4];
      const double cl = std::cos(g.lat[c[0]] * kDeg);
      double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
      for (int q = 0; q < 4; ++q) {
        x0 = std::min(x0, g.lon[c[q]]);
        x1 = std::max(x1, g.lon[c[q]]);
        y0 = std::min(y0, g.lat[c[q]]);
        y1 = std::max(y1, g.lat[c[q]]);
        x[q] = (g.lon[c[q]] - g.lon[c[0]]) * cl;
        y[q] = g.lat[c[q]] - g.lat[c[0]];
      }
      const double ia = std::ceil(lon.index(x0) - 1e-9), ib = std::floor(lon.index(x1) + 1e-9);
      const double ja = std::ceil(lat.index(y1) - 1e-9), jb = std::floor(lat.index(y0) + 1e-9);  // lat.step < 0
      if (ib - ia > kMaxCellSpan || jb - ja > kMaxCellSpan) {  // a folded or corrupt cell: not a quadrilateral to interpolate in
        ++skipped;
        continue;
      }
      for (double tj = std::max(0.0, ja); tj <= std::min(jb, static_cast<double>(lat.count) - 1); ++tj)
        for (double ti = std::max(0.0, ia); ti <= std::min(ib, static_cast<double>(lon.count) - 1); ++ti) {
          Located& L = loc[static_cast<std::size_t>(tj) * lon.count + static_cast<std::size_t>(ti)];
          if (L.cell >= 0) continue;
          auto uv = invert_bilinear(x, y, (lon.value(ti) - g.lon[c[0]]) * cl, lat.value(tj) - g.lat[c[0]]);
          if (uv) L = {static_cast<std::int64_t>(c[0]), uv->first, uv->second};
        }
    }
  if (skipped > 0)
    std::cerr << "ocast: warning: " << g.what << ": skipped " << skipped << " curvilinear cell(s) spanning more than "
              << kMaxCellSpan << " regular cells (a folded or corrupt grid?); their area is missing\n";
  return loc;
}

// One corner column of a target cell: its depths (increasing) and values at the levels.
struct CornerColumn {
  std::vector<double> depth, value;
  double h = INFINITY;
  std::size_t p = 0;  // bracket cursor for increasing target depths
  // The value at depth d by linear interpolation in depth, held beyond the ends; NaN below the seabed.
  double at(double d) {
    const std::size_t n = depth.size();
    if (d > h + 1e-9) return kNaN;
    if (n == 1 || d <= depth[0]) return value[0];
    if (d >= depth[n - 1]) return value[n - 1];
    while (p + 2 < n && depth[p + 1] < d) ++p;
    const double t = (d - depth[p]) / (depth[p + 1] - depth[p]);
    return value[p] + t * (value[p + 1] - value[p]);  // NaN when either is missing
  }
};

// The resampled values at levels (level-major over the located cells) of one time step.
std::vector<double> resample(const Native& g, const std::vector<Located>& loc, const std::vector<double>& values,
                             const std::vector<double>& zeta, const std::vector<double>& levels) {
  const std::size_t ncol = loc.size(), nl = levels.size();
  std::vector<double> out(ncol * nl, kNaN);
  CornerColumn col[4];
  for (auto& cc : col) {
    cc.depth.resize(g.nz);
    cc.value.resize(g.nz);
  }
  std::vector<std::size_t> order(g.nz);
  for (std::size_t c = 0; c < ncol; ++c) {
    const Located& L = loc[c];
    if (L.cell < 0) continue;
    const auto c0 = static_cast<std::size_t>(L.cell);
    const std::size_t idx[4] = {c0, c0 + 1, c0 + g.nx + 1, c0 + g.nx};
    const double w[4] = {(1 - L.u) * (1 - L.v), L.u * (1 - L.v), L.u * L.v, (1 - L.u) * L.v};
    double wsum = 0, hsum = 0;
    for (int q = 0; q < 4; ++q)
      if (g.wet[idx[q]] && w[q] > 0) {
        wsum += w[q];
        hsum += w[q] * (g.h.empty() ? 0 : g.h[idx[q]]);
      }
    if (!(wsum > 0)) continue;
    const double h_local = g.h.empty() ? INFINITY : hsum / wsum;
    bool active[4];
    for (int q = 0; q < 4; ++q) {
      active[q] = g.wet[idx[q]] && w[q] > 0;
      if (!active[q]) continue;
      CornerColumn& cc = col[q];
      for (std::size_t k = 0; k < g.nz; ++k) cc.depth[k] = g.depth(k, idx[q], zeta[idx[q]]);
      for (std::size_t k = 0; k < g.nz; ++k) order[k] = k;
      if (g.nz > 1 && cc.depth[0] > cc.depth[g.nz - 1]) std::reverse(order.begin(), order.end());  // ROMS: k = 0 at the bottom
      std::vector<double> d = cc.depth;
      for (std::size_t k = 0; k < g.nz; ++k) {
        cc.depth[k] = d[order[k]];
        cc.value[k] = values[order[k] * g.plane() + idx[q]];
      }
      cc.h = g.h.empty() ? INFINITY : g.h[idx[q]];
      cc.p = 0;
    }
    for (std::size_t k = 0; k < nl; ++k) {
      if (levels[k] > h_local + 1e-9) break;
      double a = 0, ws = 0;
      for (int q = 0; q < 4; ++q) {
        if (!active[q]) continue;
        const double v = col[q].at(levels[k]);
        if (std::isnan(v)) continue;
        a += w[q] * v;
        ws += w[q];
      }
      if (ws > 0) out[k * ncol + c] = a / ws;
    }
  }
  return out;
}

// The default levels: the depths of the native levels in the deepest wet column, surface at rest.
std::vector<double> default_levels(const Native& g) {
  if (g.vertical == Vertical::none) return {0.0};
  std::vector<double> lv;
  if (g.vertical == Vertical::depth) {
    lv = g.z_depths;
  } else {
    std::size_t deepest = 0;
    double hmax = -INFINITY;
    for (std::size_t c = 0; c < g.plane(); ++c)
      if (g.wet[c] && g.h[c] > hmax) {
        hmax = g.h[c];
        deepest = c;
      }
    if (!std::isfinite(hmax)) throw Error(Exit::selection, g.what + ": the grid has no wet point");
    for (std::size_t k = 0; k < g.nz; ++k) lv.push_back(std::round(g.depth(k, deepest, 0.0) * 100) / 100);
  }
  std::sort(lv.begin(), lv.end());
  lv.erase(std::unique(lv.begin(), lv.end()), lv.end());
  for (double& d : lv) d = std::max(d, 0.0);
  return lv;
}

std::vector<double> choose_levels(const Native& g, const ReadRequest& req, std::string* rule) {
  std::vector<double> lv;
  if (!req.levels.empty()) {
    if (g.vertical == Vertical::none) throw Error(Exit::usage, g.what + ": --levels given but the variable has no vertical axis");
    lv = req.levels;
    for (std::size_t k = 0; k < lv.size(); ++k)
      if (!std::isfinite(lv[k]) || lv[k] < 0 || (k > 0 && !(lv[k] > lv[k - 1])))
        throw Error(Exit::usage, "--levels: expected increasing depths in metres from 0 down (value " + num(lv[k]) + " at index " + std::to_string(k) + ")");
    if (rule) *rule = "--levels";
  } else {
    lv = default_levels(g);
    if (rule)
      *rule = g.vertical == Vertical::parametric ? "the s-levels' depths in the deepest wet column (h " +
                                                       num(*std::max_element(g.h.begin(), g.h.end())) + " m), surface at rest, to the centimetre"
              : g.vertical == Vertical::depth ? "the variable's depth axis" : "the surface (no vertical axis)";
  }
  if (req.depth_max) {
    std::vector<double> kept;
    for (double d : lv)
      if (d <= *req.depth_max + 1e-9) kept.push_back(d);
    if (kept.empty())
      throw Error(Exit::selection, g.what + ": no level at or above --depth-max " + num(*req.depth_max) + " m (shallowest " + num(lv.front()) + " m)");
    lv = kept;
  }
  return lv;
}

// The regular grid: the request's region (in the grid's longitude frame) clipped to the grid's extent.
void choose_axes(const Native& g, const ReadRequest& req, Field& out) {
  const auto [xlo, xhi] = std::minmax_element(g.lon.begin(), g.lon.end());
  const auto [ylo, yhi] = std::minmax_element(g.lat.begin(), g.lat.end());
  double W = *xlo, E = *xhi, S = *ylo, N = *yhi;
  if (req.region) {
    const Region& r = *req.region;
    const double mid = (W + E) / 2;
    const double west = r.west + 360.0 * std::round((mid - (r.west + r.width() / 2)) / 360.0);
    W = std::max(W, west);
    E = std::min(E, west + r.width());
    S = std::max(S, r.south);
    N = std::min(N, r.north);
    if (W > E || S > N)
      throw Error(Exit::selection, g.what + ": region " + r.str() + " does not overlap the grid (" + num(*xlo) + ".." + num(*xhi) + " E, " +
                                       num(*ylo) + ".." + num(*yhi) + " N)");
  }
  double step = req.resolution.value_or(0);
  out.resampling->resolution_rule = req.resolution ? "--resolution" : "the median native spacing (degrees of arc), to 3 significant digits";
  if (!req.resolution) step = round_significant(median_spacing(g), 3);
  if (!(step > 0) || !std::isfinite(step)) throw Error(Exit::usage, g.what + ": --resolution must be a positive number of degrees");
  out.resampling->resolution_deg = step;
  out.lon = span_axis(W, E, step);
  RegularAxis la = span_axis(S, N, step);
  out.lat = {la.last(), -step, la.count};
  out.region = req.region ? *req.region : Region{W, S, E, N};
  if (!req.region && E - W >= 360) out.region.east = out.region.west + 359.999999999;
}

// Midpoint error estimate: the direct resample at the midpoints between regular cell centres
// against the bilinear interpolation of the regular grid there (the mean of the four
// surrounding centres, where all four hold values).
void estimate_error(const Native& g, const std::vector<double>& values, const std::vector<double>& zeta,
                    const std::vector<double>& levels, Field& out, std::size_t limit) {
  if (out.nx() < 2 || out.ny() < 2) return;
  const RegularAxis mlon{out.lon.first + out.lon.step / 2, out.lon.step, out.nx() - 1};
  const RegularAxis mlat{out.lat.first + out.lat.step / 2, out.lat.step, out.ny() - 1};
  check_memory(static_cast<double>(mlon.count * mlat.count) * static_cast<double>(levels.size()) * (sizeof(double) + sizeof(float)), limit,
               g.what + ": the resampling error estimate");
  const std::vector<double> mid = resample(g, locate(g, mlon, mlat), values, zeta, levels);
  std::vector<float> err;
  double sq = 0;
  const std::size_t nx = out.nx(), ny = out.ny(), mcol = mlon.count * mlat.count;
  for (std::size_t k = 0; k < levels.size(); ++k)
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        const double m = mid[k * mcol + j * mlon.count + i];
        const double a = out.at(k, j, i), b = out.at(k, j, i + 1), c = out.at(k, j + 1, i), d = out.at(k, j + 1, i + 1);
        if (std::isnan(m) || std::isnan(a) || std::isnan(b) || std::isnan(c) || std::isnan(d)) continue;
        const double e = std::fabs(m - (a + b + c + d) / 4);
        err.push_back(static_cast<float>(e));
        sq += e * e;
      }
  Resampling& r = *out.resampling;
  r.error_estimated = true;
  r.error_samples = err.size();
  if (err.empty()) return;
  auto p99 = err.begin() + static_cast<std::ptrdiff_t>(std::min(err.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(err.size()))));
  std::nth_element(err.begin(), p99, err.end());
  r.error_p99 = *p99;
  r.error_max = *std::max_element(err.begin(), err.end());
  r.error_rms = std::sqrt(sq / static_cast<double>(err.size()));
}

Native open_grid(const NcFile& f, const std::string& variable, std::size_t limit) {
  std::optional<Native> g = inspect_native(f, variable, true, limit);
  if (!g) throw Error(Exit::internal, f.path() + ": variable '" + variable + "' is not on a curvilinear grid");
  return std::move(*g);
}

}  // namespace

double s_level_depth(const SLevels& L, std::size_t k, double h, double zeta) {
  const double s = L.s[k];
  double z = 0;
  switch (L.kind) {
    case SCoordinate::g1: {
      const double S = L.depth_c * s + (h - L.depth_c) * L.C[k];
      z = S + zeta * (1 + S / h);
      break;
    }
    case SCoordinate::g2: {
      const double S = (L.depth_c * s + h * L.C[k]) / (L.depth_c + h);
      z = zeta + (zeta + h) * S;
      break;
    }
    case SCoordinate::classic: {
      const double C = (1 - L.b) * std::sinh(L.a * s) / std::sinh(L.a) +
                       L.b * (std::tanh(L.a * (s + 0.5)) / (2 * std::tanh(0.5 * L.a)) - 0.5);
      z = zeta * (1 + s) + L.depth_c * s + (h - L.depth_c) * C;
      break;
    }
    case SCoordinate::sigma:
      z = zeta + s * (h + zeta);
      break;
  }
  return -z;
}

std::optional<std::pair<double, double>> invert_bilinear(const double (&x)[4], const double (&y)[4], double px, double py) {
  double u = 0.5, v = 0.5;
  for (int it = 0; it < 20; ++it) {
    const double fx = (1 - u) * (1 - v) * x[0] + u * (1 - v) * x[1] + u * v * x[2] + (1 - u) * v * x[3] - px;
    const double fy = (1 - u) * (1 - v) * y[0] + u * (1 - v) * y[1] + u * v * y[2] + (1 - u) * v * y[3] - py;
    const double xu = (1 - v) * (x[1] - x[0]) + v * (x[2] - x[3]), yu = (1 - v) * (y[1] - y[0]) + v * (y[2] - y[3]);
    const double xv = (1 - u) * (x[3] - x[0]) + u * (x[2] - x[1]), yv = (1 - u) * (y[3] - y[0]) + u * (y[2] - y[1]);
    const double det = xu * yv - xv * yu;
    if (det == 0 || !std::isfinite(det)) return std::nullopt;
    const double du = (fx * yv - fy * xv) / det, dv = (fy * xu - fx * yu) / det;
    u -= du;
    v -= dv;
    if (std::fabs(du) < 1e-13 && std::fabs(dv) < 1e-13) break;
  }
  constexpr double eps = 1e-9;
  if (!(u >= -eps && u <= 1 + eps && v >= -eps && v <= 1 + eps)) return std::nullopt;
  return std::make_pair(std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0));
}

bool is_netcdf_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char m[4] = {};
  in.read(m, 4);
  return in && ((m[0] == 'C' && m[1] == 'D' && m[2] == 'F') || (m[0] == '\x89' && m[1] == 'H' && m[2] == 'D' && m[3] == 'F'));
}

bool has_curvilinear_coordinates(const std::string& file) {
  NcFile f(file);
  int nvars = 0;
  nc_inq_nvars(f.id(), &nvars);
  for (int v = 0; v < nvars; ++v)
    if (dim_ids(f.id(), v).size() == 2 && classify(f.id(), v, var_name(f.id(), v)) == AxisKind::x) return true;
  return false;
}

bool netcdf_has_variable(const std::string& file, const std::string& name) {
  NcFile f(file);
  int v;
  return nc_inq_varid(f.id(), name.c_str(), &v) == NC_NOERR;
}

bool is_curvilinear(const std::string& file, const std::string& variable) {
  NcFile f(file);
  return inspect_native(f, variable, false, 0).has_value();
}

namespace nc {
std::optional<Field> read_curvilinear(const NcFile& f, const ReadRequest& req) {
  const std::size_t limit = req.memory_limit ? req.memory_limit : default_memory_limit();
  std::optional<Native> grid = inspect_native(f, req.variable, true, limit);
  if (!grid) return std::nullopt;
  const Native& g = *grid;
  check_step(g, req.time);
  Field out = field_head(f, g.varid, g.name);
  out.time = req.time;
  out.resampling = g.info;
  choose_axes(g, req, out);
  out.depths = choose_levels(g, req, &out.resampling->levels_rule);
  out.lon_fit = {"curvilinear", 0};
  out.lat_fit = {"curvilinear", 0};
  // Everything resident at once: the native values, the regular grid's values and where its
  // centres lie, and for the error estimate a second grid at the midpoints plus its errors.
  const double columns = static_cast<double>(out.nx()) * static_cast<double>(out.ny());
  const double cells = columns * static_cast<double>(out.nz());
  const double native = static_cast<double>(g.plane()) * static_cast<double>(g.nz) * sizeof(double);
  check_memory(native + cells * sizeof(double) + columns * sizeof(Located) +
                   (req.estimate_error ? cells * (sizeof(double) + sizeof(float)) + columns * sizeof(Located) : 0.0),
               limit, g.what + ": resampling " + std::to_string(g.nx) + " x " + std::to_string(g.ny) + " x " + std::to_string(g.nz) +
                          " native cells onto " + std::to_string(out.nx()) + " x " + std::to_string(out.ny()) + " x " +
                          std::to_string(out.nz()));
  const std::vector<double> values = read_values(f, g, req.time, limit);
  const std::vector<double> zeta = read_zeta(f, g, req.time);
  out.values = resample(g, locate(g, out.lon, out.lat), values, zeta, out.depths);
  if (req.estimate_error) estimate_error(g, values, zeta, out.depths, out, limit);
  // The longitudes' frame as pick_longitudes gives it: the first centre in [-180, 180).
  const double shift = 360.0 * std::floor((out.lon.first + 180.0) / 360.0);
  out.lon.first -= shift;
  return out;
}
}  // namespace nc

namespace nc {
bool read_curvilinear_time_axis(const NcFile& f, const std::string& variable, std::size_t limit, std::optional<TimeAxis>& axis) {
  std::optional<Native> g = inspect_native(f, variable, false, limit);
  if (!g) return false;
  if (g->pt >= 0) axis = read_time_variable(f, g->tvarid, g->tname, g->nt, limit);
  return true;
}
}  // namespace nc

std::optional<std::vector<double>> read_native_layer_depths(const std::string& file, const std::string& variable,
                                                            const std::vector<double>& levels) {
  NcFile f(file);
  const std::size_t limit = default_memory_limit();
  std::string name = variable;
  if (name.empty()) {  // the first curvilinear variable with a vertical axis
    int nvars = 0;
    nc_inq_nvars(f.id(), &nvars);
    for (int v = 0; v < nvars && name.empty(); ++v) {
      if (dim_ids(f.id(), v).size() < 3) continue;
      try {
        if (auto g = inspect_native(f, var_name(f.id(), v), false, limit); g && g->vertical != Vertical::none) name = g->name;
      } catch (const Error&) {
      }
    }
    if (name.empty()) return std::nullopt;
  }
  std::optional<Native> grid = inspect_native(f, name, true, limit);
  if (!grid) return std::nullopt;
  const Native& g = *grid;
  if (g.vertical == Vertical::none) throw Error(Exit::variable, g.what + " has no vertical axis");
  ReadRequest r;
  r.levels = levels;
  return choose_levels(g, r, nullptr);
}

NativeCells read_native_cells(const std::string& file, const ReadRequest& req) {
  const std::size_t limit = req.memory_limit ? req.memory_limit : default_memory_limit();
  NcFile f(file);
  Native g = open_grid(f, req.variable, limit);
  check_step(g, req.time);
  NativeCells nc;
  nc.field = field_head(f, g.varid, g.name);
  nc.field.time = req.time;
  nc.field.resampling = g.info;
  choose_axes(g, req, nc.field);
  ReadRequest lr;
  lr.levels = req.levels;
  lr.depth_max = req.depth_max;
  nc.field.depths = choose_levels(g, lr, nullptr);
  const std::vector<double> values = read_values(f, g, req.time, limit);
  const std::vector<double> zeta = read_zeta(f, g, req.time);
  const std::size_t n = g.plane();
  // Horizontal areas (m^2).
  std::vector<double> area(n);
  const bool metric = !g.pm.empty();
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      const std::size_t c = j * g.nx + i;
      if (metric && g.pm[c] > 0 && g.pn[c] > 0) {
        area[c] = 1.0 / (g.pm[c] * g.pn[c]);
        continue;
      }
      auto dist = [&](std::size_t a, std::size_t b) {
        const double cl = std::cos(0.5 * (g.lat[a] + g.lat[b]) * kDeg);
        return kEarthRadius * kDeg * std::hypot((g.lon[b] - g.lon[a]) * cl, g.lat[b] - g.lat[a]);
      };
      const std::size_t i0 = i > 0 ? c - 1 : c, i1 = i + 1 < g.nx ? c + 1 : c;
      const std::size_t j0 = j > 0 ? c - g.nx : c, j1 = j + 1 < g.ny ? c + g.nx : c;
      area[c] = dist(i0, i1) / static_cast<double>((i1 - i0)) * dist(j0, j1) / static_cast<double>((j1 - j0) / g.nx);
    }
  const Region* region = req.region ? &*req.region : nullptr;
  std::vector<double> dep(g.nz), top(g.nz), bottom(g.nz);
  for (std::size_t c = 0; c < n; ++c) {
    if (region && !(region->contains_lon(g.lon[c]) && region->contains_lat(g.lat[c]))) continue;
    for (std::size_t k = 0; k < g.nz; ++k) dep[k] = g.depth(k, c, zeta[c]);
    // Layer bounds: midpoints between adjacent levels, closed by the surface and the seabed.
    std::vector<std::size_t> order(g.nz);
    for (std::size_t k = 0; k < g.nz; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dep[a] < dep[b]; });
    for (std::size_t r = 0; r < g.nz; ++r) {
      const std::size_t k = order[r];
      top[k] = r == 0 ? (g.vertical == Vertical::parametric ? -zeta[c] : std::min(0.0, dep[k])) : 0.5 * (dep[order[r - 1]] + dep[k]);
      bottom[k] = r + 1 < g.nz ? 0.5 * (dep[k] + dep[order[r + 1]])
                  : !g.h.empty() ? std::max(g.h[c], dep[k])
                  : g.nz > 1 ? dep[k] + 0.5 * (dep[k] - dep[order[r - 1]]) : 1.0;
    }
    for (std::size_t k = 0; k < g.nz; ++k) {
      if (req.depth_max && dep[k] > *req.depth_max + 1e-9) continue;
      ++nc.cells;
      const double v = values[k * n + c];
      if (!g.wet[c] || std::isnan(v)) continue;
      nc.values.push_back(v);
      nc.weights.push_back(area[c] * std::max(0.0, bottom[k] - top[k]));
    }
  }
  nc.weighting = std::string("native cell volume: horizontal area ") + (metric ? "1/(pm pn)" : "from the lon/lat spacing on the sphere") +
                 " times the layer thickness between the midpoints of adjacent levels' depths, closed by the free surface and the seabed";
  return nc;
}

}  // namespace ocast
