// SPDX-License-Identifier: MIT
// ocast-synth --kind roms-native: a ROMS history file laid out as ROMS writes it (ocast/synth.hpp).
// Names, dimensions and attributes follow ROMS 4's history output (ocean_his.nc): rho, u and
// psi point dimensions, s_rho/s_w with CF formula_terms, Cs_r/Cs_w, hc, Vtransform,
// Vstretching, theta_s/theta_b, h, mask_rho, pm/pn, angle, zeta and the tracers.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <tuple>

#include "nc_out.hpp"
#include "ocast/cf.hpp"
#include "ocast/document.hpp"
#include "ocast/earth.hpp"
#include "ocast/native_grid.hpp"
#include "ocast/synth.hpp"

namespace ocast {

namespace {

constexpr double kAngle = 30.0;                 // degrees from east to the xi axis
constexpr double kLx = 700e3, kLy = 820e3;      // extent along xi and eta (m)
constexpr double kHmin = 5.0, kHc = 10.0, kThetaS = 5.0, kThetaB = 0.4;

// ROMS Vstretching 4 (Shchepetkin 2010) at s in [-1, 0].
double stretching(double s) {
  double C = (1 - std::cosh(kThetaS * s)) / (std::cosh(kThetaS) - 1);
  return (std::exp(kThetaB * C) - 1) / (1 - std::exp(-kThetaB));
}

// Rho point (i, j) of an nx x ny grid: rotated by kAngle and bent, so cells are neither aligned
// with lon/lat nor exactly rectangular.
std::pair<double, double> rho_point(double i, double j, const SynthOptions& o) {
  const std::size_t nx = o.nx, ny = o.ny;
  const double lon0 = o.centre_lon, lat0 = o.centre_lat;
  const double x = (i / static_cast<double>(nx - 1) - 0.5) * kLx, y = (j / static_cast<double>(ny - 1) - 0.5) * kLy;
  const double yb = y + 0.06 * kLy * (x / kLx) * (x / kLx) * 4;  // a gentle bend
  const double a = radians(kAngle);
  const double e = x * std::cos(a) - yb * std::sin(a), n = x * std::sin(a) + yb * std::cos(a);
  const double lat = lat0 + degrees(n / kEarthRadius);
  const double lon = lon0 + degrees(e / (kEarthRadius * std::cos(radians(lat))));
  return {lon, lat};
}

double bilinear(const Field& f, double lon, double lat) {
  const double fi = std::clamp(f.lon.index(lon), 0.0, static_cast<double>(f.nx() - 1));
  const double fj = std::clamp(f.lat.index(lat), 0.0, static_cast<double>(f.ny() - 1));
  const auto i0 = std::min(static_cast<std::size_t>(fi), f.nx() - 2), j0 = std::min(static_cast<std::size_t>(fj), f.ny() - 2);
  const double u = fi - static_cast<double>(i0), v = fj - static_cast<double>(j0);
  return (1 - u) * (1 - v) * f.at(0, j0, i0) + u * (1 - v) * f.at(0, j0, i0 + 1) + u * v * f.at(0, j0 + 1, i0 + 1) +
         (1 - u) * v * f.at(0, j0 + 1, i0);
}

}  // namespace

double roms_native_temperature(double lon, double lat, double depth, std::size_t step) {
  return 8.0 + 14.0 * std::exp(-depth / 25.0) + 1.5 * std::sin(2 * kPi * (lon - 117.0) / 4.0) * std::cos(2 * kPi * (lat - 31.0) / 5.0) -
         0.25 * (lat - 36.0) + 0.5 * static_cast<double>(step);
}

double roms_native_salinity(double lon, double lat, double depth, std::size_t step) {
  return 31.0 + 0.02 * depth + 0.4 * std::cos(2 * kPi * (lon - 118.0) / 3.0) + 0.1 * (lat - 36.0) - 0.1 * static_cast<double>(step);
}

double roms_native_zeta(double lon, double lat, std::size_t step) {
  return 0.4 * std::sin(2 * kPi * (lon - 118.0) / 6.0 + static_cast<double>(step)) * std::cos(2 * kPi * (lat - 33.0) / 8.0);
}

namespace {

// The rho grid: points, then h and the mask from the seabed raster (h at least kHmin, land where
// the relief is at or above 0 m), the metrics, and the s-levels with their stretching.
struct RomsGrid {
  std::vector<double> lon, lat, h, mask, pm, pn, angle, s_rho, cs_r, s_w, cs_w;
};

RomsGrid make_grid(const SynthOptions& o) {
  const std::size_t nx = o.nx, ny = o.ny, nz = o.nz, n = nx * ny;
  std::vector<double> lon(n), lat(n);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      std::tie(lon[j * nx + i], lat[j * nx + i]) = rho_point(static_cast<double>(i), static_cast<double>(j), o);
  const auto [xlo, xhi] = std::minmax_element(lon.begin(), lon.end());
  const auto [ylo, yhi] = std::minmax_element(lat.begin(), lat.end());
  ReadRequest rq;
  rq.variable = o.seabed_var;
  rq.region = Region{*xlo - 0.2, *ylo - 0.2, *xhi + 0.2, *yhi + 0.2};
  const Field relief = read_field(o.seabed, rq);
  std::vector<double> h(n), mask(n), pm(n), pn(n), angle(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double e = bilinear(relief, lon[c], lat[c]);
    mask[c] = std::isfinite(e) && e < 0 ? 1 : 0;
    h[c] = mask[c] > 0 ? std::max(kHmin, -e) : kHmin;
  }
  auto dist = [&](std::size_t a, std::size_t b) {
    const double cl = std::cos(radians(0.5 * (lat[a] + lat[b])));
    return kEarthRadius * radians(std::hypot((lon[b] - lon[a]) * cl, lat[b] - lat[a]));
  };
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t c = j * nx + i;
      const std::size_t a = i > 0 ? c - 1 : c, b = i + 1 < nx ? c + 1 : c;
      const std::size_t d = j > 0 ? c - nx : c, u = j + 1 < ny ? c + nx : c;
      pm[c] = static_cast<double>(b - a) / dist(a, b);
      pn[c] = static_cast<double>((u - d) / nx) / dist(d, u);
      const double cl = std::cos(radians(lat[c]));
      angle[c] = std::atan2(lat[b] - lat[a], (lon[b] - lon[a]) * cl);
    }
  std::vector<double> s_rho(nz), cs_r(nz), s_w(nz + 1), cs_w(nz + 1);
  for (std::size_t k = 0; k < nz; ++k) {
    s_rho[k] = (static_cast<double>(k) - static_cast<double>(nz) + 0.5) / static_cast<double>(nz);
    cs_r[k] = stretching(s_rho[k]);
  }
  for (std::size_t k = 0; k <= nz; ++k) {
    s_w[k] = (static_cast<double>(k) - static_cast<double>(nz)) / static_cast<double>(nz);
    cs_w[k] = stretching(s_w[k]);
  }
  return {lon, lat, h, mask, pm, pn, angle, s_rho, cs_r, s_w, cs_w};
}

// The u points' longitudes and latitudes, half a cell along xi from the rho points.
void write_u_points(const NcOut& nc, const SynthOptions& o, int v_lonu, int v_latu) {
  const std::size_t nx = o.nx, ny = o.ny;
  std::vector<double> lu((nx - 1) * ny), la((nx - 1) * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i)
      std::tie(lu[j * (nx - 1) + i], la[j * (nx - 1) + i]) = rho_point(static_cast<double>(i) + 0.5, static_cast<double>(j), o);
  nc.check(nc_put_var_double(nc.id(), v_lonu, lu.data()));
  nc.check(nc_put_var_double(nc.id(), v_latu, la.data()));
}

// Each time step's free surface and fields (temp and salt analytic at each rho point's depth).
void write_steps(const NcOut& nc, const SynthOptions& o, const RomsGrid& g, int v_t, int v_zeta, int v_temp, int v_salt, int v_u) {
  const int id = nc.id();
  const std::size_t nx = o.nx, ny = o.ny, nz = o.nz, nt = o.steps, n = nx * ny;
  const auto &lon = g.lon, &lat = g.lat, &h = g.h, &mask = g.mask;
  std::vector<float> zeta(n), temp(n), salt(n), u((nx - 1) * ny, 0.1f);
  for (std::size_t t = 0; t < nt; ++t) {
    const double time = 86400.0 * static_cast<double>(t);
    size_t t1[1] = {t}, one[1] = {1};
    nc.check(nc_put_vara_double(id, v_t, t1, one, &time));
    for (std::size_t c = 0; c < n; ++c) zeta[c] = mask[c] > 0 ? static_cast<float>(roms_native_zeta(lon[c], lat[c], t)) : 1e37f;
    size_t zs[3] = {t, 0, 0}, zc[3] = {1, ny, nx};
    nc.check(nc_put_vara_float(id, v_zeta, zs, zc, zeta.data()));
    SLevels L;
    L.s = g.s_rho;
    L.C = g.cs_r;
    L.depth_c = kHc;
    for (std::size_t k = 0; k < nz; ++k) {
      for (std::size_t c = 0; c < n; ++c) {
        const double d = s_level_depth(L, k, h[c], mask[c] > 0 ? zeta[c] : 0.0);
        temp[c] = mask[c] > 0 ? static_cast<float>(roms_native_temperature(lon[c], lat[c], d, t)) : 1e37f;
        salt[c] = mask[c] > 0 ? static_cast<float>(roms_native_salinity(lon[c], lat[c], d, t)) : 1e37f;
      }
      size_t st[4] = {t, k, 0, 0}, ct[4] = {1, 1, ny, nx}, cu[4] = {1, 1, ny, nx - 1};
      nc.check(nc_put_vara_float(id, v_temp, st, ct, temp.data()));
      nc.check(nc_put_vara_float(id, v_salt, st, ct, salt.data()));
      nc.check(nc_put_vara_float(id, v_u, st, cu, u.data()));
    }
  }
}

}  // namespace

void write_roms_native(const SynthOptions& o) {
  const std::size_t nx = o.nx, ny = o.ny, nz = o.nz;
  if (nx < 3 || ny < 3 || nz < 1 || o.steps < 1) throw Error(Exit::usage, "--size needs at least 3 x 3 x 1 points and --steps at least 1");
  const RomsGrid grid = make_grid(o);
  const auto &lon = grid.lon, &lat = grid.lat, &h = grid.h, &mask = grid.mask, &pm = grid.pm, &pn = grid.pn, &angle = grid.angle;
  const auto &s_rho = grid.s_rho, &cs_r = grid.cs_r, &s_w = grid.s_w, &cs_w = grid.cs_w;
  AtomicFile af(o.out);
  NcOut nc(af.temp_path().string(), o.out);
  const int id = nc.id();
  int d_xr, d_er, d_xu, d_eu, d_sr, d_sw, d_t;
  nc.check(nc_def_dim(id, "xi_rho", nx, &d_xr));
  nc.check(nc_def_dim(id, "eta_rho", ny, &d_er));
  nc.check(nc_def_dim(id, "xi_u", nx - 1, &d_xu));
  nc.check(nc_def_dim(id, "eta_u", ny, &d_eu));
  nc.check(nc_def_dim(id, "s_rho", nz, &d_sr));
  nc.check(nc_def_dim(id, "s_w", nz + 1, &d_sw));
  nc.check(nc_def_dim(id, "ocean_time", NC_UNLIMITED, &d_t));
  auto def = [&](const char* name, nc_type t, std::vector<int> dims, const char* long_name, const char* units) {
    int v;
    nc.check(nc_def_var(id, name, t, static_cast<int>(dims.size()), dims.data(), &v));
    nc.text(v, "long_name", long_name);
    if (units[0]) nc.text(v, "units", units);
    return v;
  };
  const int v_vt = def("Vtransform", NC_INT, {}, "vertical terrain-following transformation equation", "");
  const int v_vs = def("Vstretching", NC_INT, {}, "vertical terrain-following stretching function", "");
  const int v_ts = def("theta_s", NC_DOUBLE, {}, "S-coordinate surface control parameter", "");
  const int v_tb = def("theta_b", NC_DOUBLE, {}, "S-coordinate bottom control parameter", "");
  const int v_hc = def("hc", NC_DOUBLE, {}, "S-coordinate parameter, critical depth", "meter");
  const int v_sr = def("s_rho", NC_DOUBLE, {d_sr}, "S-coordinate at RHO-points", "");
  const int v_sw = def("s_w", NC_DOUBLE, {d_sw}, "S-coordinate at W-points", "");
  for (int v : {v_sr, v_sw}) {
    double r[2] = {-1.0, 0.0};
    nc.check(nc_put_att_double(id, v, "valid_min", NC_DOUBLE, 1, &r[0]));
    nc.check(nc_put_att_double(id, v, "valid_max", NC_DOUBLE, 1, &r[1]));
    nc.text(v, "positive", "up");
    nc.text(v, "standard_name", "ocean_s_coordinate_g2");
  }
  nc.text(v_sr, "formula_terms", "s: s_rho C: Cs_r eta: zeta depth: h depth_c: hc");
  nc.text(v_sw, "formula_terms", "s: s_w C: Cs_w eta: zeta depth: h depth_c: hc");
  const int v_cr = def("Cs_r", NC_DOUBLE, {d_sr}, "S-coordinate stretching curves at RHO-points", "");
  const int v_cw = def("Cs_w", NC_DOUBLE, {d_sw}, "S-coordinate stretching curves at W-points", "");
  const int v_h = def("h", NC_DOUBLE, {d_er, d_xr}, "bathymetry at RHO-points", "meter");
  nc.text(v_h, "coordinates", "lon_rho lat_rho");
  const int v_pm = def("pm", NC_DOUBLE, {d_er, d_xr}, "curvilinear coordinate metric in XI", "meter-1");
  const int v_pn = def("pn", NC_DOUBLE, {d_er, d_xr}, "curvilinear coordinate metric in ETA", "meter-1");
  const int v_an = def("angle", NC_DOUBLE, {d_er, d_xr}, "angle between XI-axis and EAST", "radians");
  for (int v : {v_pm, v_pn, v_an}) nc.text(v, "coordinates", "lon_rho lat_rho");
  const int v_lon = def("lon_rho", NC_DOUBLE, {d_er, d_xr}, "longitude of RHO-points", "degree_east");
  nc.text(v_lon, "standard_name", "longitude");
  const int v_lat = def("lat_rho", NC_DOUBLE, {d_er, d_xr}, "latitude of RHO-points", "degree_north");
  nc.text(v_lat, "standard_name", "latitude");
  const int v_lonu = def("lon_u", NC_DOUBLE, {d_eu, d_xu}, "longitude of U-points", "degree_east");
  nc.text(v_lonu, "standard_name", "longitude");
  const int v_latu = def("lat_u", NC_DOUBLE, {d_eu, d_xu}, "latitude of U-points", "degree_north");
  nc.text(v_latu, "standard_name", "latitude");
  const int v_mask = def("mask_rho", NC_DOUBLE, {d_er, d_xr}, "mask on RHO-points", "");
  nc.text(v_mask, "flag_meanings", "land water");
  nc.text(v_mask, "coordinates", "lon_rho lat_rho");
  {
    double fv[2] = {0, 1};
    nc.check(nc_put_att_double(id, v_mask, "flag_values", NC_DOUBLE, 2, fv));
  }
  const int v_t = def("ocean_time", NC_DOUBLE, {d_t}, "time since initialization", "seconds since 2020-07-01 00:00:00");
  nc.text(v_t, "calendar", "proleptic_gregorian");
  const int v_zeta = def("zeta", NC_FLOAT, {d_t, d_er, d_xr}, "free-surface", "meter");
  nc.text(v_zeta, "time", "ocean_time");
  nc.text(v_zeta, "coordinates", "lon_rho lat_rho ocean_time");
  const int v_temp = def("temp", NC_FLOAT, {d_t, d_sr, d_er, d_xr}, "potential temperature", "Celsius");
  nc.text(v_temp, "standard_name", "sea_water_potential_temperature");
  const int v_salt = def("salt", NC_FLOAT, {d_t, d_sr, d_er, d_xr}, "salinity", "");
  nc.text(v_salt, "standard_name", "sea_water_practical_salinity");
  const int v_u = def("u", NC_FLOAT, {d_t, d_sr, d_eu, d_xu}, "u-momentum component", "meter second-1");
  nc.text(v_u, "coordinates", "lon_u lat_u s_rho ocean_time");
  for (int v : {v_zeta, v_temp, v_salt, v_u}) {
    const float fill = 1e37f;
    nc.check(nc_put_att_float(id, v, "_FillValue", NC_FLOAT, 1, &fill));
  }
  for (int v : {v_temp, v_salt, v_u}) {
    nc.text(v, "time", "ocean_time");
    if (v != v_u) nc.text(v, "coordinates", "lon_rho lat_rho s_rho ocean_time");
    nc.text(v, "grid", "grid");
    nc.text(v, "location", v == v_u ? "edge1" : "face");
  }
  nc.text(NC_GLOBAL, "type", "ROMS/TOMS history file");
  nc.text(NC_GLOBAL, "Conventions", "CF-1.4, SGRID-0.3");
  nc.text(NC_GLOBAL, "title", "OceanCast synthetic ROMS-native history file (ocast-synth --kind roms-native): analytic temp and salt over " +
                                  o.seabed + " bathymetry");
  nc.check(nc_enddef(id));

  const int vt = 2, vs = 4;
  const double ts = kThetaS, tb = kThetaB, hc = kHc;
  nc.check(nc_put_var_int(id, v_vt, &vt));
  nc.check(nc_put_var_int(id, v_vs, &vs));
  nc.check(nc_put_var_double(id, v_ts, &ts));
  nc.check(nc_put_var_double(id, v_tb, &tb));
  nc.check(nc_put_var_double(id, v_hc, &hc));
  nc.check(nc_put_var_double(id, v_sr, s_rho.data()));
  nc.check(nc_put_var_double(id, v_sw, s_w.data()));
  nc.check(nc_put_var_double(id, v_cr, cs_r.data()));
  nc.check(nc_put_var_double(id, v_cw, cs_w.data()));
  nc.check(nc_put_var_double(id, v_h, h.data()));
  nc.check(nc_put_var_double(id, v_pm, pm.data()));
  nc.check(nc_put_var_double(id, v_pn, pn.data()));
  nc.check(nc_put_var_double(id, v_an, angle.data()));
  std::vector<double> lon_stored = lon;  // as models write them: in [-180, 180), so a grid across the antimeridian jumps
  for (double& x : lon_stored) x -= 360.0 * std::floor((x + 180.0) / 360.0);
  nc.check(nc_put_var_double(id, v_lon, lon_stored.data()));
  nc.check(nc_put_var_double(id, v_lat, lat.data()));
  nc.check(nc_put_var_double(id, v_mask, mask.data()));
  write_u_points(nc, o, v_lonu, v_latu);
  write_steps(nc, o, grid, v_t, v_zeta, v_temp, v_salt, v_u);
  nc.close();
  af.commit();
}

}  // namespace ocast
