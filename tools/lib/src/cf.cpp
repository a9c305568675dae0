// SPDX-License-Identifier: MIT
#include "ocast/cf.hpp"

#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "ocast/error.hpp"
#include "ocast/native_grid.hpp"
#include "netcdf_file.hpp"

namespace ocast {

namespace {

using namespace nc;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::optional<double> default_fill(nc_type t) {
  switch (t) {
    case NC_SHORT: return NC_FILL_SHORT;
    case NC_USHORT: return NC_FILL_USHORT;
    case NC_INT: return NC_FILL_INT;
    case NC_UINT: return NC_FILL_UINT;
    case NC_FLOAT: return static_cast<double>(NC_FILL_FLOAT);
    case NC_DOUBLE: return NC_FILL_DOUBLE;
    default: return std::nullopt;  // NUG: no default fill for bytes; 64-bit ints not exact in double
  }
}

// A dimension of the variable as the file declares it, with its coordinate values and what
// kind of axis they make (a description of the file, not a grid axis: see RegularAxis).
struct Dimension {
  AxisKind kind = AxisKind::none;
  int dimid = -1;
  int varid = -1;  // coordinate variable, -1 if none
  std::string name;
  std::size_t size = 0;
  std::vector<double> values;
  nc_type type = NC_NAT;  // of the coordinate variable
  bool down = true;       // for Z: depth positive down
};

// The precision the coordinate values were stored with (float32: one unit in the last place).
double stored_resolution(const Dimension& d) { return d.type == NC_FLOAT ? float32_resolution(d.values) : 0.0; }

std::string type_name(nc_type t) {
  switch (t) {
    case NC_FLOAT: return "float";
    case NC_DOUBLE: return "double";
    case NC_SHORT: return "short";
    case NC_INT: return "int";
    case NC_BYTE: return "byte";
    default: return "type " + std::to_string(t);
  }
}

std::vector<double> read_coord(const NcFile& f, int varid, std::size_t size, const std::string& what,
                               std::size_t limit) {
  check_memory(static_cast<double>(size) * sizeof(double), limit, what + " coordinates");
  std::vector<double> v(size);
  f.check(nc_get_var_double(f.id(), varid, v.data()), "reading " + what);
  return v;
}

// Converts vertical coordinates to depths in metres, positive down.
void to_depths(int ncid, Dimension& a, const std::string& what) {
  std::string units = lower(text_att(ncid, a.varid, "units").value_or("m"));
  double scale = 1.0;
  if (one_of(units, {"m", "meter", "meters", "metre", "metres"})) scale = 1.0;
  else if (one_of(units, {"km", "kilometer", "kilometers", "kilometre", "kilometres"})) scale = 1000.0;
  else if (one_of(units, {"cm", "centimeter", "centimeters"})) scale = 0.01;
  else
    throw Error(Exit::variable, what + ": vertical units '" + units +
                                    "' are not a length; depth levels in metres are required");
  auto pos = text_att(ncid, a.varid, "positive");
  std::string sn = lower(text_att(ncid, a.varid, "standard_name").value_or(""));
  if (pos) a.down = lower(*pos) != "up";
  else if (sn == "height" || sn == "altitude") a.down = false;
  else if (sn == "depth" || lower(a.name).find("depth") != std::string::npos) a.down = true;
  else a.down = !std::all_of(a.values.begin(), a.values.end(), [](double v) { return v <= 0; });
  for (double& v : a.values) v = (a.down ? v : -v) * scale;
}

struct Layout {
  int varid = -1;
  std::string name;
  nc_type type = NC_NAT;
  std::vector<Dimension> dims;  // in the variable's dimension order
  int x = -1, y = -1, z = -1, t = -1;  // positions in dims
};

Layout inspect(const NcFile& f, const std::string& wanted, std::size_t limit) {
  Layout L;
  int ncid = f.id();
  L.varid = find_variable(f, wanted);
  char nm[NC_MAX_NAME + 1];
  nc_inq_varname(ncid, L.varid, nm);
  L.name = nm;
  const std::string what = f.path() + ": variable '" + L.name + "'";
  f.check(nc_inq_vartype(ncid, L.varid, &L.type), "variable '" + L.name + "'");
  if (!is_numeric(L.type)) throw Error(Exit::variable, what + ": not numeric (type " + std::to_string(L.type) + ")");
  int ndims = 0;
  nc_inq_varndims(ncid, L.varid, &ndims);
  std::vector<int> dimids(static_cast<std::size_t>(ndims));
  nc_inq_vardimid(ncid, L.varid, dimids.data());
  for (int d = 0; d < ndims; ++d) {
    Dimension a;
    a.dimid = dimids[static_cast<std::size_t>(d)];
    char dn[NC_MAX_NAME + 1];
    nc_inq_dim(ncid, a.dimid, dn, &a.size);
    a.name = dn;
    int cv = -1;
    if (nc_inq_varid(ncid, dn, &cv) == NC_NOERR) {
      int cnd = 0;
      nc_inq_varndims(ncid, cv, &cnd);
      if (cnd == 1) a.varid = cv;
    }
    a.kind = classify(ncid, a.varid, a.name);
    auto pos = static_cast<int>(L.dims.size());
    auto claim = [&](int& slot, const char* axis) {
      if (slot >= 0)
        throw Error(Exit::variable, what + ": two " + axis + " axes ('" + L.dims[slot].name + "' and '" + a.name + "')");
      slot = pos;
    };
    switch (a.kind) {
      case AxisKind::x: claim(L.x, "longitude"); break;
      case AxisKind::y: claim(L.y, "latitude"); break;
      case AxisKind::z: claim(L.z, "vertical"); break;
      case AxisKind::t: claim(L.t, "time"); break;
      case AxisKind::none:
        if (a.size != 1)
          throw Error(Exit::variable, what + ": dimension '" + a.name + "' (size " + std::to_string(a.size) +
                                          ") is not a recognised longitude, latitude, vertical or time axis");
    }
    if (a.size == 0) throw Error(Exit::variable, what + ": dimension '" + a.name + "' has length 0");
    if (a.kind != AxisKind::none && a.kind != AxisKind::t) {
      a.values = read_coord(f, a.varid, a.size, f.path() + ": axis '" + a.name + "'", limit);
      nc_inq_vartype(ncid, a.varid, &a.type);
    }
    L.dims.push_back(std::move(a));
  }
  if (L.x < 0 || L.y < 0)
    throw Error(Exit::variable, what + ": needs a longitude and a latitude axis (CF units degrees_east / degrees_north)");
  for (int p : {L.x, L.y})
    if (L.dims[p].size < 2)
      throw Error(Exit::variable, what + ": axis '" + L.dims[p].name +
                                      "' has a single point, so its cell size is unknown (need at least 2)");
  for (int p : {L.x, L.y, L.z})
    if (p >= 0) require_monotonic(L.dims[p].values, f.path() + ": axis '" + L.dims[p].name + "'");
  if (L.z >= 0) to_depths(ncid, L.dims[L.z], f.path() + ": axis '" + L.dims[L.z].name + "'");
  return L;
}

}  // namespace

namespace nc {
Field field_head(const NcFile& f, int varid, const std::string& name) {
  Field out;
  out.file = f.path();
  out.variable = name;
  out.units = text_att(f.id(), varid, "units").value_or("");
  out.long_name = text_att(f.id(), varid, "long_name").value_or(name);
  out.standard_name = text_att(f.id(), varid, "standard_name").value_or("");
  return out;
}

int find_variable(const NcFile& f, const std::string& wanted) {
  const int ncid = f.id();
  int varid = -1;
  if (nc_inq_varid(ncid, wanted.c_str(), &varid) == NC_NOERR) return varid;
  varid = -1;
  int nvars = 0;
  nc_inq_nvars(ncid, &nvars);
  std::vector<std::string> names;
  for (int v = 0; v < nvars; ++v) {
    char nm[NC_MAX_NAME + 1];
    nc_inq_varname(ncid, v, nm);
    int ndims = 0;
    nc_inq_varndims(ncid, v, &ndims);
    if (ndims >= 2) names.push_back(nm);
    if (varid < 0 && text_att(ncid, v, "standard_name").value_or("") == wanted) varid = v;
  }
  if (varid >= 0) return varid;
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < 12; ++i) list += (i ? ", " : "") + names[i];
  throw Error(Exit::variable, f.path() + ": no variable named '" + wanted + "' or with that standard_name" +
                                  (list.empty() ? "" : " (gridded variables: " + list + ")"));
}
}  // namespace nc

double Unpacker::unpack(double raw) const {
  if (std::isnan(raw)) return kNaN;
  if (fill && raw == *fill) return kNaN;
  for (double m : missing)
    if (raw == m) return kNaN;
  if (!valid_unpacked) {
    if (valid_min && raw < *valid_min) return kNaN;
    if (valid_max && raw > *valid_max) return kNaN;
  }
  double v = raw * scale + offset;
  if (!std::isfinite(v)) return kNaN;
  if (valid_unpacked) {
    if (valid_min && v < *valid_min) return kNaN;
    if (valid_max && v > *valid_max) return kNaN;
  }
  return v;
}

Unpacker read_unpacker(int ncid, int varid, const std::string& what) {
  Unpacker u;
  nc_type vt;
  nc_inq_vartype(ncid, varid, &vt);
  nc_type st = vt, t;
  if (auto s = num_att(ncid, varid, "scale_factor", &t)) { u.scale = (*s)[0]; st = t; }
  if (auto o = num_att(ncid, varid, "add_offset", &t)) { u.offset = (*o)[0]; st = t; }
  if (!std::isfinite(u.scale) || !std::isfinite(u.offset) || u.scale == 0.0)
    throw Error(Exit::variable, what + ": scale_factor/add_offset are not finite non-zero numbers");
  if (auto f = num_att(ncid, varid, "_FillValue")) u.fill = (*f)[0];
  if (auto m = num_att(ncid, varid, "missing_value")) u.missing = *m;
  nc_type valid_type = vt;
  if (auto r = num_att(ncid, varid, "valid_range", &t)) {
    if (r->size() != 2) throw Error(Exit::variable, what + ": valid_range must have 2 values");
    u.valid_min = (*r)[0];
    u.valid_max = (*r)[1];
    valid_type = t;
  } else {
    if (auto a = num_att(ncid, varid, "valid_min", &t)) { u.valid_min = (*a)[0]; valid_type = t; }
    if (auto b = num_att(ncid, varid, "valid_max", &t)) { u.valid_max = (*b)[0]; valid_type = t; }
  }
  u.valid_unpacked = valid_type != vt && valid_type == st && st != vt;
  if (!u.fill && !u.valid_min && !u.valid_max) u.fill = default_fill(vt);
  return u;
}

Field read_field(const std::string& file, const ReadRequest& req) {
  NcFile f(file);
  if (std::optional<Field> native = read_curvilinear(f, req)) return std::move(*native);
  if (req.resolution || !req.levels.empty())
    throw Error(Exit::usage, file + ": --resolution and --levels apply to curvilinear (ROMS) grids only; variable '" +
                                 req.variable + "' lies on a regular grid");
  const std::size_t limit = req.memory_limit ? req.memory_limit : default_memory_limit();
  Layout L = inspect(f, req.variable, limit);
  const std::string what = file + ": variable '" + L.name + "'";
  Field out = field_head(f, L.varid, L.name);

  const Dimension& ax = L.dims[L.x];
  const Dimension& ay = L.dims[L.y];
  Region region;
  if (req.region) {
    region = *req.region;
  } else {
    auto [lo, hi] = std::minmax_element(ax.values.begin(), ax.values.end());
    auto [la, lb] = std::minmax_element(ay.values.begin(), ay.values.end());
    region = Region{*lo, *la, *hi, *lb};
    if (*hi - *lo >= 360.0) region.east = region.west + 359.999999999;
  }
  out.region = region;
  AxisPick px = pick_longitudes(ax.values, region, file + ": axis '" + ax.name + "'", stored_resolution(ax));
  AxisPick py = pick_latitudes(ay.values, region, file + ": axis '" + ay.name + "'", stored_resolution(ay));
  out.lon = px.axis;
  out.lat = py.axis;
  out.lon_fit = {type_name(ax.type), px.max_deviation};
  out.lat_fit = {type_name(ay.type), py.max_deviation};

  // Vertical selection, shallowest first.
  std::vector<std::size_t> zsrc;
  if (L.z >= 0) {
    const Dimension& az = L.dims[L.z];
    std::vector<std::size_t> order(az.size);
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return az.values[a] < az.values[b]; });
    for (std::size_t k : order)
      if (!req.depth_max || az.values[k] <= *req.depth_max + 1e-9) {
        zsrc.push_back(k);
        out.depths.push_back(az.values[k]);
      }
    if (zsrc.empty())
      throw Error(Exit::selection, what + ": no layer at or above --depth-max " + num(*req.depth_max) +
                                       " m (shallowest layer at " + num(az.values[order[0]]) + " m)");
  } else {
    zsrc.push_back(0);
    out.depths.push_back(0.0);
  }
  if (L.t >= 0) {
    if (req.time >= L.dims[L.t].size)
      throw Error(Exit::selection, what + ": --time " + std::to_string(req.time) + " is out of range (axis '" +
                                       L.dims[L.t].name + "' has " + std::to_string(L.dims[L.t].size) + " steps)");
  } else if (req.time != 0) {
    throw Error(Exit::selection, what + ": --time " + std::to_string(req.time) + " given but the variable has no time axis");
  }
  out.time = req.time;

  // Contiguous runs of source longitudes (a region across the source's seam gives two).
  struct Run { std::size_t src0, len, out0; };
  std::vector<Run> runs;
  for (std::size_t i = 0; i < px.source.size(); ++i) {
    if (!runs.empty() && px.source[i] == runs.back().src0 + runs.back().len && runs.back().out0 + runs.back().len == i)
      ++runs.back().len;
    else
      runs.push_back({px.source[i], 1, i});
  }
  auto [jlo, jhi] = std::minmax_element(py.source.begin(), py.source.end());
  const std::size_t j0 = *jlo, nj = *jhi - *jlo + 1;
  std::size_t max_run = 0;
  for (const Run& r : runs) max_run = std::max(max_run, r.len);
  const double cells = static_cast<double>(out.nx()) * static_cast<double>(out.ny()) * static_cast<double>(zsrc.size());
  check_memory(cells * sizeof(double) + static_cast<double>(nj) * static_cast<double>(max_run) * sizeof(double),
               limit, what + " (" + std::to_string(out.nx()) + " x " + std::to_string(out.ny()) + " x " +
                          std::to_string(zsrc.size()) + " cells)");
  out.values.assign(static_cast<std::size_t>(cells), kNaN);

  Unpacker u = read_unpacker(f.id(), L.varid, what);
  // Row j of the output reads source row py.source[j]; build the inverse map.
  std::vector<std::ptrdiff_t> out_row(nj, -1);
  for (std::size_t j = 0; j < py.source.size(); ++j) out_row[py.source[j] - j0] = static_cast<std::ptrdiff_t>(j);

  const std::size_t nd = L.dims.size();
  std::vector<size_t> start(nd, 0), count(nd, 1);
  std::vector<double> buf;
  for (std::size_t k = 0; k < zsrc.size(); ++k) {
    for (const Run& r : runs) {
      for (std::size_t d = 0; d < nd; ++d) {
        start[d] = 0;
        count[d] = 1;
      }
      if (L.t >= 0) start[L.t] = req.time;
      if (L.z >= 0) start[L.z] = zsrc[k];
      start[L.y] = j0;
      count[L.y] = nj;
      start[L.x] = r.src0;
      count[L.x] = r.len;
      buf.resize(nj * r.len);
      int rc = nc_get_vara_double(f.id(), L.varid, start.data(), count.data(), buf.data());
      if (rc != NC_NOERR && rc != NC_ERANGE)
        throw Error(Exit::input, what + ": reading layer " + std::to_string(k) + " failed: " + nc_strerror(rc) +
                                     " (truncated or corrupt file?)");
      const bool x_fastest = L.x > L.y;  // C order: the later dimension varies fastest
      for (std::size_t jj = 0; jj < nj; ++jj) {
        std::ptrdiff_t j = out_row[jj];
        if (j < 0) continue;
        double* dst = &out.values[(k * out.ny() + static_cast<std::size_t>(j)) * out.nx() + r.out0];
        for (std::size_t ii = 0; ii < r.len; ++ii)
          dst[ii] = u.unpack(x_fastest ? buf[jj * r.len + ii] : buf[ii * nj + jj]);
      }
    }
  }
  return out;
}

namespace nc {
TimeAxis read_time_variable(const NcFile& f, int varid, const std::string& name, std::size_t size, std::size_t limit) {
  const std::string what = f.path() + ": axis '" + name + "'";
  const std::vector<double> values = read_coord(f, varid, size, what, limit);
  const std::string units = text_att(f.id(), varid, "units").value_or("");
  const bool climatology = text_att(f.id(), varid, "climatology").has_value() ||
                           nc_inq_att(f.id(), varid, "modulo", nullptr, nullptr) == NC_NOERR;
  if (units.find(" since ") == std::string::npos) {
    TimeAxis a;
    a.name = name;
    for (std::size_t i = 0; i < size; ++i) a.steps.push_back({i, values[i], static_cast<double>(i), ""});
    return a;
  }
  return decode_time_axis(name, units, text_att(f.id(), varid, "calendar").value_or(""), climatology, values, what);
}
}  // namespace nc

std::optional<TimeAxis> read_time_axis(const std::string& file, const std::string& variable, std::size_t memory_limit) {
  const std::size_t limit = memory_limit ? memory_limit : default_memory_limit();
  NcFile f(file);
  if (std::optional<TimeAxis> axis; read_curvilinear_time_axis(f, variable, limit, axis)) return axis;
  Layout L = inspect(f, variable, limit);
  if (L.t < 0) return std::nullopt;
  const Dimension& t = L.dims[L.t];
  // (A time axis is recognised by its coordinate variable, so t.varid is valid here.)
  return read_time_variable(f, t.varid, t.name, t.size, limit);
}

std::vector<double> read_layer_depths(const std::string& file, const std::string& variable, const std::vector<double>& levels) {
  if (auto native = read_native_layer_depths(file, variable, levels)) return *native;
  if (!levels.empty()) throw Error(Exit::usage, file + ": --levels applies to curvilinear (ROMS) grids only");
  NcFile f(file);
  const std::size_t limit = default_memory_limit();
  if (!variable.empty()) {
    Layout L = inspect(f, variable, limit);
    if (L.z < 0) throw Error(Exit::variable, file + ": variable '" + L.name + "' has no vertical axis");
    auto v = L.dims[L.z].values;
    std::sort(v.begin(), v.end());
    return v;
  }
  int ndims = 0;
  nc_inq_ndims(f.id(), &ndims);
  std::vector<Dimension> found;
  for (int d = 0; d < ndims; ++d) {
    char dn[NC_MAX_NAME + 1];
    size_t len;
    nc_inq_dim(f.id(), d, dn, &len);
    int cv;
    if (nc_inq_varid(f.id(), dn, &cv) != NC_NOERR) continue;
    int cnd = 0;
    nc_inq_varndims(f.id(), cv, &cnd);
    if (cnd != 1 || classify(f.id(), cv, dn) != AxisKind::z) continue;
    Dimension a;
    a.varid = cv;
    a.name = dn;
    a.size = len;
    a.values = read_coord(f, cv, len, file + ": axis '" + a.name + "'", limit);
    found.push_back(std::move(a));
  }
  if (found.empty()) throw Error(Exit::variable, file + ": no vertical axis (CF 'positive' or axis=\"Z\") found");
  if (found.size() > 1)
    throw Error(Exit::variable, file + ": several vertical axes ('" + found[0].name + "', '" + found[1].name +
                                    "'); choose one with --var");
  Dimension& a = found[0];
  require_monotonic(a.values, file + ": axis '" + a.name + "'");
  to_depths(f.id(), a, file + ": axis '" + a.name + "'");
  std::sort(a.values.begin(), a.values.end());
  return a.values;
}

}  // namespace ocast
