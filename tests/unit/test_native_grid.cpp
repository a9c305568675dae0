// SPDX-License-Identifier: MIT
// Curvilinear (ROMS) grids: the CF s-coordinate formulas, the bilinear inversion, and the
// resampled ROMS-native file of ocast-synth against the analytic field it was written from.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "exit_code.hpp"
#include "nc_fixture.hpp"
#include "ocast/cf.hpp"
#include "ocast/cf_time.hpp"
#include "ocast/dem.hpp"
#include "ocast/error.hpp"
#include "ocast/native_grid.hpp"
#include "ocast/synth.hpp"

using namespace ocast;
using test::nc_ok;

namespace {
std::string message_of(const std::function<void()>& f, Exit expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no ocast::Error thrown";
  return "";
}

std::string roms_file(const std::string& name, std::size_t nx = 160, std::size_t ny = 140, std::size_t nz = 20,
                      double centre_lon = 122.3, double centre_lat = 36.4) {
  SynthOptions o;
  o.centre_lon = centre_lon;
  o.centre_lat = centre_lat;
  o.kind = "roms-native";
  o.out = (test::temp_dir() / name).string();
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  run_synth(o);
  return o.out;
}

// Removes variable `drop` by copying every other variable of a classic file (netCDF-C only).
std::string without(const std::string& src, const std::string& drop, const std::string& name) {
  const std::string out = (test::temp_dir() / name).string();
  int in, o;
  nc_ok(nc_open(src.c_str(), NC_NOWRITE, &in));
  nc_ok(nc_create(out.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &o));
  int ndims, nvars, natts, unlim;
  nc_ok(nc_inq(in, &ndims, &nvars, &natts, &unlim));
  for (int d = 0; d < ndims; ++d) {
    char n[NC_MAX_NAME + 1];
    size_t len;
    nc_ok(nc_inq_dim(in, d, n, &len));
    int id;
    nc_ok(nc_def_dim(o, n, d == unlim ? NC_UNLIMITED : len, &id));
  }
  for (int a = 0; a < natts; ++a) {
    char n[NC_MAX_NAME + 1];
    nc_ok(nc_inq_attname(in, NC_GLOBAL, a, n));
    nc_ok(nc_copy_att(in, NC_GLOBAL, n, o, NC_GLOBAL));
  }
  std::vector<std::pair<int, int>> copied;
  for (int v = 0; v < nvars; ++v) {
    char n[NC_MAX_NAME + 1];
    nc_type t;
    int nd, dims[NC_MAX_VAR_DIMS], na;
    nc_ok(nc_inq_var(in, v, n, &t, &nd, dims, &na));
    if (drop == n) continue;
    int id;
    nc_ok(nc_def_var(o, n, t, nd, dims, &id));
    for (int a = 0; a < na; ++a) {
      char an[NC_MAX_NAME + 1];
      nc_ok(nc_inq_attname(in, v, a, an));
      nc_ok(nc_copy_att(in, v, an, o, id));
    }
    copied.emplace_back(v, id);
  }
  nc_ok(nc_enddef(o));
  for (auto [v, id] : copied) {
    int nd, dims[NC_MAX_VAR_DIMS];
    nc_ok(nc_inq_varndims(in, v, &nd));
    nc_ok(nc_inq_vardimid(in, v, dims));
    std::size_t n = 1;
    std::vector<size_t> start(static_cast<std::size_t>(nd), 0), count(static_cast<std::size_t>(nd));
    for (int d = 0; d < nd; ++d) {
      nc_ok(nc_inq_dimlen(in, dims[d], &count[static_cast<std::size_t>(d)]));
      n *= count[static_cast<std::size_t>(d)];
    }
    std::vector<double> buf(std::max<std::size_t>(n, 1));
    nc_ok(nc_get_vara_double(in, v, start.data(), count.data(), buf.data()));
    nc_ok(nc_put_vara_double(o, id, start.data(), count.data(), buf.data()));
  }
  nc_close(in);
  nc_ok(nc_close(o));
  return out;
}
}  // namespace

TEST(NativeGrid, SCoordinateDepthsFollowCfAppendixD) {
  // h 100 m, zeta 0.5 m, depth_c 10 m, s -0.5, C -0.3, worked by hand from CF 1.11 Appendix D.
  SLevels L;
  L.s = {-0.5};
  L.C = {-0.3};
  L.depth_c = 10;
  L.kind = SCoordinate::g2;  // S = (10 * -0.5 + 100 * -0.3) / 110; z = 0.5 + 100.5 S
  EXPECT_NEAR(s_level_depth(L, 0, 100, 0.5), -(0.5 + 100.5 * (-35.0 / 110.0)), 1e-12);
  L.kind = SCoordinate::g1;  // S = 10 * -0.5 + 90 * -0.3 = -32; z = S + 0.5 (1 + S / 100)
  EXPECT_NEAR(s_level_depth(L, 0, 100, 0.5), 32 - 0.5 * 0.68, 1e-12);
  L.kind = SCoordinate::sigma;  // z = 0.5 - 0.5 * 100.5
  EXPECT_NEAR(s_level_depth(L, 0, 100, 0.5), 49.75, 1e-12);
  L.kind = SCoordinate::classic;  // b = 0: C = sinh(a s) / sinh(a)
  L.a = 2;
  L.b = 0;
  const double C = std::sinh(-1.0) / std::sinh(2.0);
  EXPECT_NEAR(s_level_depth(L, 0, 100, 0.5), -(0.5 * 0.5 + 10 * -0.5 + 90 * C), 1e-12);
  // The surface and the seabed: s = 0 at -zeta, s = -1 at h, whatever the stretching.
  L.kind = SCoordinate::g2;
  L.s = {-1, 0};
  L.C = {-1, 0};
  EXPECT_NEAR(s_level_depth(L, 0, 80, 0.3), 80, 1e-12);
  EXPECT_NEAR(s_level_depth(L, 1, 80, 0.3), -0.3, 1e-12);
}

TEST(NativeGrid, BilinearInversionRecoversTheParameters) {
  const double x[4] = {0, 2, 3, 0}, y[4] = {0, 0, 2, 1};
  const double u = 0.3, v = 0.6;
  const double px = (1 - u) * (1 - v) * x[0] + u * (1 - v) * x[1] + u * v * x[2] + (1 - u) * v * x[3];
  const double py = (1 - u) * (1 - v) * y[0] + u * (1 - v) * y[1] + u * v * y[2] + (1 - u) * v * y[3];
  auto uv = invert_bilinear(x, y, px, py);
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->first, u, 1e-12);
  EXPECT_NEAR(uv->second, v, 1e-12);
  EXPECT_FALSE(invert_bilinear(x, y, 2.9, 0.1));  // right of the edge (2,0)-(3,2)
  EXPECT_FALSE(invert_bilinear(x, y, -0.1, 0.5));
}

// Every resampled cell against the analytic field at its centre and depth: the error is the
// interpolation's (bilinear in the curvilinear cell, linear between s-levels, held to the
// surface and seabed) plus float32 storage.
// Bounds a little above what was measured: p99 and maximum over all cells, p99 between levels.
// Between levels the error is the native vertical resolution's: over Fiji's 4000 m deep water
// the top s-levels lie tens of metres apart while the field's thermocline e-folds in 25 m.
struct Site {
  const char* name;
  double lon, lat;
  double p99, max, inner_p99;
};
class RomsSites : public ::testing::TestWithParam<Site> {};

TEST_P(RomsSites, RomsNativeFileResamplesToTheAnalyticField) {
  const Site site = GetParam();
  const std::string file = roms_file(std::string("roms-") + site.name + ".nc", 160, 140, 20, site.lon, site.lat);
  ASSERT_TRUE(is_curvilinear(file, "temp"));
  if (site.lon > 178) {  // the stored longitudes jump across the antimeridian; the regular grid's are continuous
    const Field f = read_field(file, ReadRequest{"h"});
    EXPECT_LT(f.lon.first, 180);
    EXPECT_GT(f.lon.last(), 180);
  }
  for (std::size_t step : {0, 1}) {
    ReadRequest r;
    r.variable = "temp";
    r.time = step;
    r.estimate_error = true;
    const Field f = read_field(file, r);
    ASSERT_TRUE(f.resampling);
    EXPECT_EQ(f.resampling->vertical, "ocean_s_coordinate_g2");
    EXPECT_EQ(f.resampling->mask_variable, "mask_rho");
    EXPECT_EQ(f.resampling->zeta_variable, "zeta");
    EXPECT_EQ(f.nz(), 20u);
    // All cells, and those between two valid levels below the first (neither held from the
    // bottom level down to the seabed nor above a lowered free surface).
    std::vector<double> err, inner;
    for (std::size_t k = 0; k < f.nz(); ++k)
      for (std::size_t j = 0; j < f.ny(); ++j)
        for (std::size_t i = 0; i < f.nx(); ++i) {
          const double v = f.at(k, j, i);
          if (std::isnan(v)) continue;
          const double e = std::fabs(v - roms_native_temperature(f.lon.value(static_cast<double>(i)), f.lat.value(static_cast<double>(j)), f.depths[k], step));
          err.push_back(e);
          if (k > 0 && k + 1 < f.nz() && !std::isnan(f.at(k + 1, j, i))) inner.push_back(e);
        }
    ASSERT_GT(err.size(), 100000u);  // most of each site is sea
    std::sort(err.begin(), err.end());
    std::sort(inner.begin(), inner.end());
    const double p99 = err[err.size() * 99 / 100], mx = err.back(), inner_p99 = inner[inner.size() * 99 / 100];
    std::printf("%s step %zu: %zu cells, error p50 %.4g p99 %.4g max %.4g degC; %zu between levels: p99 %.4g max %.4g; "
                "midpoint estimate p99 %.4g max %.4g\n",
                site.name, step, err.size(), err[err.size() / 2], p99, mx, inner.size(), inner_p99, inner.back(), f.resampling->error_p99,
                f.resampling->error_max);
    EXPECT_LT(p99, site.p99);
    EXPECT_LT(mx, site.max);
    EXPECT_LT(inner_p99, site.inner_p99);
    EXPECT_GT(mx, 1e-3);  // an interpolation, not the analytic function
    EXPECT_TRUE(f.resampling->error_estimated);
    EXPECT_GT(f.resampling->error_samples, 10000u);
  }
}

// The Yellow Sea, a grid across the antimeridian (Fiji, stored longitudes jump from 180 to
// -180) and one at high latitude (the Barents Sea).
INSTANTIATE_TEST_SUITE_P(NativeGrid, RomsSites,
                         ::testing::Values(Site{"yellow-sea", 122.3, 36.4, 0.25, 0.5, 0.05}, Site{"fiji", 179.0, -17.5, 0.25, 0.5, 0.25},
                                           Site{"barents", 35.0, 74.0, 0.15, 0.5, 0.08}),
                         [](const auto& info) { return std::string(info.param.name == std::string("yellow-sea") ? "YellowSea" : info.param.name == std::string("fiji") ? "FijiAntimeridian" : "BarentsSea"); });

TEST(NativeGrid, RomsVariantsWeCannotReadAreRefusedClearly) {
  const std::string file = roms_file("roms-variants.nc", 40, 30, 6);
  // Staggered u points.
  std::string m = message_of([&] { (void)read_field(file, ReadRequest{"u"}); }, Exit::variable);
  EXPECT_NE(m.find("staggered ROMS u points"), std::string::npos) << m;
  // A file without h (e.g. a grid file without bathymetry): the s-levels cannot be placed.
  const std::string no_h = without(file, "h", "roms-no-h.nc");
  m = message_of([&] { (void)read_field(no_h, ReadRequest{"temp"}); }, Exit::variable);
  EXPECT_NE(m.find("'h'"), std::string::npos) << m;
  DemOptions d;
  d.input = no_h;
  d.out = (test::temp_dir() / "no-h-dem.png").string();
  d.region = Region{120, 33, 125, 38};
  m = message_of([&] { (void)run_dem(d); }, Exit::variable);
  EXPECT_NE(m.find("without 'h'"), std::string::npos) << m;
  // Stretching only from the file: no Cs_r, no guess.
  const std::string no_cs = without(file, "Cs_r", "roms-no-cs.nc");
  m = message_of([&] { (void)read_field(no_cs, ReadRequest{"temp"}); }, Exit::variable);
  EXPECT_NE(m.find("Cs_r"), std::string::npos) << m;
}

namespace {
// Rewrites (or with an empty value deletes) a text attribute of a copy of file.
std::string with_attribute(const std::string& src, const std::string& var, const std::string& att, const std::string& value,
                           const std::string& name) {
  const std::string out = without(src, "", name);
  int id, v;
  nc_ok(nc_open(out.c_str(), NC_WRITE, &id));
  nc_ok(nc_redef(id));
  nc_ok(nc_inq_varid(id, var.c_str(), &v));
  if (value.empty()) nc_ok(nc_del_att(id, v, att.c_str()));
  else nc_ok(nc_put_att_text(id, v, att.c_str(), value.size(), value.c_str()));
  nc_ok(nc_close(id));
  return out;
}
}  // namespace

// The other CF parametric coordinates and ROMS files without CF attributes.
TEST(NativeGrid, SigmaCoordinatesAndOlderRomsFiles) {
  const std::string file = roms_file("roms-sigma-src.nc", 40, 30, 6);
  // ocean_sigma_coordinate: depth = -sigma (h + eta); the default levels are -sigma * h_max.
  std::string sigma = with_attribute(file, "s_rho", "standard_name", "ocean_sigma_coordinate", "roms-sigma-1.nc");
  sigma = with_attribute(sigma, "s_rho", "formula_terms", "sigma: s_rho eta: zeta depth: h", "roms-sigma.nc");
  const Field f = read_field(sigma, ReadRequest{"temp"});
  EXPECT_EQ(f.resampling->vertical, "ocean_sigma_coordinate");
  double hmax = 0;
  int id, v;
  nc_ok(nc_open(file.c_str(), NC_NOWRITE, &id));
  std::vector<double> hv(40 * 30), mask(hv.size()), s(6);
  nc_ok(nc_inq_varid(id, "h", &v));
  nc_ok(nc_get_var_double(id, v, hv.data()));
  nc_ok(nc_inq_varid(id, "mask_rho", &v));
  nc_ok(nc_get_var_double(id, v, mask.data()));
  nc_ok(nc_inq_varid(id, "s_rho", &v));
  nc_ok(nc_get_var_double(id, v, s.data()));
  nc_close(id);
  for (std::size_t p = 0; p < hv.size(); ++p)
    if (mask[p] > 0.5) hmax = std::max(hmax, hv[p]);
  ASSERT_EQ(f.depths.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(f.depths[k], std::round(-s[5 - k] * hmax * 100) / 100, 1e-9) << k;
  // No coordinates attribute: the 2-D lon/lat on the variable's last two dimensions are found.
  const std::string bare = with_attribute(file, "temp", "coordinates", "", "roms-no-coordinates.nc");
  const Field b = read_field(bare, ReadRequest{"temp"});
  const Field a = read_field(file, ReadRequest{"temp"});
  EXPECT_EQ(b.values.size(), a.values.size());
  EXPECT_EQ(b.resampling->lon_variable, "lon_rho");
  // ROMS writes h:coordinates = "x_rho y_rho" in some files (Cartesian names) while lon_rho exists.
  const std::string xy = with_attribute(file, "h", "coordinates", "x_rho y_rho", "roms-h-xy.nc");
  EXPECT_EQ(read_field(xy, ReadRequest{"h"}).values.size(), read_field(file, ReadRequest{"h"}).values.size());
  // No standard_name on s_rho (ROMS before CF-1.4): dimensionless levels are refused, not read as metres.
  const std::string old = with_attribute(file, "s_rho", "standard_name", "", "roms-no-standard-name.nc");
  const std::string m = message_of([&] { (void)read_field(old, ReadRequest{"temp"}); }, Exit::variable);
  EXPECT_NE(m.find("formula_terms"), std::string::npos) << m;
}

TEST(NativeGrid, RegionAndLevelsAreHonoured) {
  const std::string file = roms_file("roms-region.nc", 60, 50, 8);
  ReadRequest r{"salt"};
  r.region = Region{120, 34, 123, 37};
  r.levels = {0, 5, 10, 20};
  r.resolution = 0.1;
  const Field f = read_field(file, r);
  EXPECT_EQ(f.depths, (std::vector<double>{0, 5, 10, 20}));
  EXPECT_NEAR(f.lon.step, 0.1, 1e-12);
  EXPECT_GE(f.lon.first, 120 - 1e-9);
  EXPECT_LE(f.lon.last(), 123 + 1e-9);
  EXPECT_EQ(f.nx(), 31u);
  EXPECT_EQ(f.ny(), 31u);
  EXPECT_EQ(read_layer_depths(file, "salt", {0, 5}), (std::vector<double>{0, 5}));
  EXPECT_EQ(read_layer_depths(file, "", {}).size(), 8u);
  r.region = Region{10, 10, 11, 11};
  EXPECT_EQ(test::code_of([&] { (void)read_field(file, r); }), Exit::selection);
}

TEST(NativeGrid, StatsCellsCarryVolumes) {
  const std::string file = roms_file("roms-cells.nc", 60, 50, 8);
  const NativeCells c = read_native_cells(file, ReadRequest{"temp"});
  ASSERT_FALSE(c.values.empty());
  EXPECT_EQ(c.values.size(), c.weights.size());
  // The wet volume: the sum of the weights is the integral of (h + zeta) dA over wet cells,
  // and cells differ in size (terrain-following layers).
  const auto [lo, hi] = std::minmax_element(c.weights.begin(), c.weights.end());
  EXPECT_GT(*lo, 0);
  EXPECT_GT(*hi / *lo, 10);
  EXPECT_NE(c.weighting.find("1/(pm pn)"), std::string::npos);
  // The layers of each column fill it from the free surface to the seabed: the weights sum to
  // the integral of (h + zeta) / (pm pn) over the wet points, read here straight from the file.
  int id, v;
  nc_ok(nc_open(file.c_str(), NC_NOWRITE, &id));
  std::vector<double> h(60 * 50), pm(h.size()), pn(h.size()), mask(h.size()), zeta(h.size());
  for (auto [name, buf] : {std::pair{"h", &h}, {"pm", &pm}, {"pn", &pn}, {"mask_rho", &mask}}) {
    nc_ok(nc_inq_varid(id, name, &v));
    nc_ok(nc_get_var_double(id, v, buf->data()));
  }
  size_t start[3] = {0, 0, 0}, count[3] = {1, 50, 60};
  nc_ok(nc_inq_varid(id, "zeta", &v));
  nc_ok(nc_get_vara_double(id, v, start, count, zeta.data()));
  nc_close(id);
  double volume = 0, sum = 0;
  for (std::size_t p = 0; p < h.size(); ++p)
    if (mask[p] > 0.5) volume += (h[p] + zeta[p]) / (pm[p] * pn[p]);
  for (double w : c.weights) sum += w;
  EXPECT_NEAR(sum / volume, 1.0, 1e-6);
  EXPECT_EQ(c.cells, 60u * 50u * 8u);
}

// A grid around the North Pole cannot be unrolled into continuous longitudes.
TEST(NativeGrid, GridAroundAPoleIsRefused) {
  const std::string path = (test::temp_dir() / "polar.nc").string();
  int id, de, dx, vlon, vlat, vt;
  nc_ok(nc_create(path.c_str(), NC_CLOBBER, &id));
  nc_ok(nc_def_dim(id, "eta_rho", 8, &de));
  nc_ok(nc_def_dim(id, "xi_rho", 8, &dx));
  int dims[2] = {de, dx};
  nc_ok(nc_def_var(id, "lon_rho", NC_DOUBLE, 2, dims, &vlon));
  nc_ok(nc_put_att_text(id, vlon, "units", 11, "degree_east"));
  nc_ok(nc_def_var(id, "lat_rho", NC_DOUBLE, 2, dims, &vlat));
  nc_ok(nc_put_att_text(id, vlat, "units", 12, "degree_north"));
  nc_ok(nc_def_var(id, "temp", NC_DOUBLE, 2, dims, &vt));
  nc_ok(nc_put_att_text(id, vt, "coordinates", 15, "lon_rho lat_rho"));
  nc_ok(nc_enddef(id));
  std::vector<double> lon(64), lat(64), t(64, 1.0);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {  // a polar stereographic patch 100 km a cell, centred on the pole
      const double x = (i - 3.5) * 100e3, y = (j - 3.5) * 100e3;
      lon[static_cast<std::size_t>(j * 8 + i)] = std::atan2(y, x) * 180 / M_PI;
      lat[static_cast<std::size_t>(j * 8 + i)] = 90 - std::hypot(x, y) / 6371e3 * 180 / M_PI;
    }
  nc_ok(nc_put_var_double(id, vlon, lon.data()));
  nc_ok(nc_put_var_double(id, vlat, lat.data()));
  nc_ok(nc_put_var_double(id, vt, t.data()));
  nc_ok(nc_close(id));
  const std::string m = message_of([&] { (void)read_field(path, ReadRequest{"temp"}); }, Exit::variable);
  EXPECT_NE(m.find("pole"), std::string::npos) << m;
}

// The layout of ROMS's initial-conditions files (Data/ROMS/CDL/ini_hydro.cdl in the ROMS
// repository, rewritten here): the time dimension is named "time" but its coordinate is
// ocean_time(time); the calendar is ROMS's legacy "360.0 days in every year"; no mask_rho; no
// _FillValue. An affine grid, h linear in xi and linear stretching (Cs_r = s_rho) make every
// level's depth linear in h, so a field linear in depth resamples exactly.
TEST(NativeGrid, RomsInitialFileLayout) {
  const std::string path = (test::temp_dir() / "roms-ini.nc").string();
  const std::size_t nx = 30, ny = 20, nz = 10;
  int id, dx, dy, ds, dt;
  nc_ok(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &id));
  nc_ok(nc_def_dim(id, "xi_rho", nx, &dx));
  nc_ok(nc_def_dim(id, "eta_rho", ny, &dy));
  nc_ok(nc_def_dim(id, "s_rho", nz, &ds));
  nc_ok(nc_def_dim(id, "time", NC_UNLIMITED, &dt));
  auto text = [&](int v, const char* a, const std::string& t) { nc_ok(nc_put_att_text(id, v, a, t.size(), t.c_str())); };
  auto def = [&](const char* name, std::vector<int> dims) {
    int v;
    nc_ok(nc_def_var(id, name, NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &v));
    return v;
  };
  const int v_hc = def("hc", {}), v_s = def("s_rho", {ds}), v_c = def("Cs_r", {ds}), v_h = def("h", {dy, dx});
  const int v_lon = def("lon_rho", {dy, dx}), v_lat = def("lat_rho", {dy, dx}), v_t = def("ocean_time", {dt});
  const int v_z = def("zeta", {dt, dy, dx}), v_T = def("temp", {dt, ds, dy, dx});
  text(v_s, "positive", "up");
  text(v_s, "standard_name", "ocean_s_coordinate_g1");
  text(v_s, "formula_terms", "s: s_rho C: Cs_r eta: zeta depth: h depth_c: hc");
  text(v_h, "units", "meter");
  text(v_h, "coordinates", "lon_rho lat_rho");
  text(v_lon, "units", "degree_east");
  text(v_lat, "units", "degree_north");
  text(v_t, "units", "seconds since 0000-01-01 00:00:00");
  text(v_t, "calendar", "360.0 days in every year");
  text(v_z, "time", "ocean_time");
  text(v_T, "time", "ocean_time");
  text(v_T, "coordinates", "lon_rho lat_rho s_rho ocean_time");
  text(v_T, "units", "Celsius");
  nc_ok(nc_enddef(id));
  const double hc = 5;
  std::vector<double> s(nz), h(nx * ny), lon(nx * ny), lat(nx * ny), zeta(nx * ny, 0.0), T(nx * ny * nz);
  for (std::size_t k = 0; k < nz; ++k) s[k] = (static_cast<double>(k) - static_cast<double>(nz) + 0.5) / static_cast<double>(nz);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t c = j * nx + i;
      lon[c] = 120 + 0.05 * static_cast<double>(i) + 0.02 * static_cast<double>(j);  // sheared: not orthogonal
      lat[c] = 30 + 0.05 * static_cast<double>(j) - 0.01 * static_cast<double>(i);
      h[c] = 10 + 2.0 * static_cast<double>(i);
      for (std::size_t k = 0; k < nz; ++k) T[k * nx * ny + c] = 20 - 0.1 * (-s[k] * h[c]);  // depth = -s h (g1, C = s, zeta 0)
    }
  nc_ok(nc_put_var_double(id, v_hc, &hc));
  nc_ok(nc_put_var_double(id, v_s, s.data()));
  nc_ok(nc_put_var_double(id, v_c, s.data()));
  nc_ok(nc_put_var_double(id, v_h, h.data()));
  nc_ok(nc_put_var_double(id, v_lon, lon.data()));
  nc_ok(nc_put_var_double(id, v_lat, lat.data()));
  for (std::size_t t = 0; t < 2; ++t) {
    const double time = 86400.0 * 45 * static_cast<double>(t);
    size_t st[4] = {t, 0, 0, 0}, c1[1] = {1}, cz[3] = {1, ny, nx}, cT[4] = {1, nz, ny, nx};
    nc_ok(nc_put_vara_double(id, v_t, st, c1, &time));
    nc_ok(nc_put_vara_double(id, v_z, st, cz, zeta.data()));
    nc_ok(nc_put_vara_double(id, v_T, st, cT, T.data()));
  }
  nc_ok(nc_close(id));

  const auto axis = read_time_axis(path, "temp");
  ASSERT_TRUE(axis);
  ASSERT_EQ(axis->steps.size(), 2u);
  EXPECT_EQ(axis->calendar, Calendar::day360);
  EXPECT_EQ(axis->steps[1].iso, "0000-02-16T00:00:00");  // 45 days of 30-day months
  ReadRequest r{"temp"};
  r.time = 1;
  const Field f = read_field(path, r);
  std::size_t n = 0, exact = 0;
  for (std::size_t k = 0; k < f.nz(); ++k)
    for (std::size_t j = 0; j < f.ny(); ++j)
      for (std::size_t i = 0; i < f.nx(); ++i) {
        const double v = f.at(k, j, i);
        if (std::isnan(v)) continue;
        ++n;
        if (std::fabs(v - (20 - 0.1 * f.depths[k])) < 1e-9) ++exact;
      }
  EXPECT_GT(n, 2000u);
  EXPECT_GT(static_cast<double>(exact), 0.9 * static_cast<double>(n));  // the rest: held above the top or below the bottom level
  EXPECT_EQ(f.resampling->mask_variable, "");  // no mask: every point wet
}
