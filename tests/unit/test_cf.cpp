// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "exit_code.hpp"
#include "nc_fixture.hpp"
#include "ocast/cf.hpp"
#include "ocast/error.hpp"

using namespace ocast;
using test::nc_ok;

namespace {
// The message of the Error that f throws, after checking its code; fails the test if none.
template <class F>
std::string message_of(F f, Exit expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), expected);
    return e.what();
  }
  ADD_FAILURE() << "no ocast::Error thrown";
  return "";
}

using test::code_of;
}  // namespace

TEST(CF, HycomPackedShortsUnpackInTheRightOrder) {
  // short with scale 0.001, offset 20, fill -30000 (HYCOM), valid_range in the packed domain.
  test::GridSpec g{test::range(100, 1, 3), test::range(0, 1, 2), {0, 10}, NC_SHORT};
  auto path = test::write_grid(
      "hycom.nc", g,
      [](int id, int v) {
        short fill = -30000, range[2] = {-20000, 20000};
        float scale = 0.001f, offset = 20.f;
        nc_ok(nc_put_att_short(id, v, "_FillValue", NC_SHORT, 1, &fill));
        nc_ok(nc_put_att_short(id, v, "valid_range", NC_SHORT, 2, range));
        nc_ok(nc_put_att_float(id, v, "scale_factor", NC_FLOAT, 1, &scale));
        nc_ok(nc_put_att_float(id, v, "add_offset", NC_FLOAT, 1, &offset));
      },
      [](int id, int v) {
        // layer 0: rows lat=0 then lat=1
        short d[12] = {1000, -30000, 25000, 0, -1, 20000, /*layer 1*/ -20001, 5, 6, 7, 8, 9};
        nc_ok(nc_put_var_short(id, v, d));
      });
  Field f = read_field(path, ReadRequest{"v"});
  ASSERT_EQ(f.nx(), 3u);
  ASSERT_EQ(f.ny(), 2u);
  ASSERT_EQ(f.nz(), 2u);
  // Row 0 is the northernmost latitude (lat=1), the second source row.
  EXPECT_NEAR(f.at(0, 1, 0), 21.0, 1e-6);  // 1000 * 0.001 + 20
  EXPECT_TRUE(std::isnan(f.at(0, 1, 1)));  // fill
  EXPECT_TRUE(std::isnan(f.at(0, 1, 2)));  // 25000 > valid_max (packed)
  EXPECT_NEAR(f.at(0, 0, 0), 20.0, 1e-6);
  EXPECT_NEAR(f.at(0, 0, 1), 19.999, 1e-6);
  EXPECT_NEAR(f.at(0, 0, 2), 40.0, 1e-5);  // 20000 is inside valid_range
  EXPECT_TRUE(std::isnan(f.at(1, 1, 0)));  // -20001 < valid_min
  EXPECT_NEAR(f.at(1, 0, 2), 20.009, 1e-6);
}

TEST(CF, ValidRangeTypedLikeScaleIsUnpacked) {
  // CF: valid_range of the scale_factor's type (not the variable's) is in physical units.
  test::GridSpec g{test::range(0, 1, 2), test::range(0, 1, 2), {}, NC_SHORT};
  auto path = test::write_grid(
      "unpacked_range.nc", g,
      [](int id, int v) {
        float scale = 0.5f, range[2] = {0.f, 10.f};
        nc_ok(nc_put_att_float(id, v, "scale_factor", NC_FLOAT, 1, &scale));
        nc_ok(nc_put_att_float(id, v, "valid_range", NC_FLOAT, 2, range));
      },
      [](int id, int v) {
        short d[4] = {20, 21, 20, 21};  // 10.0 valid, 10.5 not
        nc_ok(nc_put_var_short(id, v, d));
      });
  Field f = read_field(path, ReadRequest{"v"});
  EXPECT_DOUBLE_EQ(f.at(0, 0, 0), 10.0);
  EXPECT_TRUE(std::isnan(f.at(0, 0, 1)));
}

TEST(CF, MissingValueNanInfAndDefaultFill) {
  test::GridSpec g{test::range(0, 1, 5), test::range(0, 1, 2), {}, NC_FLOAT};
  auto path = test::write_grid(
      "floats.nc", g,
      [](int id, int v) {
        float mv[2] = {-1e10f, -999.f};
        nc_ok(nc_put_att_float(id, v, "missing_value", NC_FLOAT, 2, mv));
      },
      [](int id, int v) {
        float d[10] = {1.5f, -999.f, NAN, INFINITY, -1e10f, 1.5f, -999.f, NAN, INFINITY, -1e10f};
        nc_ok(nc_put_var_float(id, v, d));
      });
  Field f = read_field(path, ReadRequest{"v"});
  EXPECT_FLOAT_EQ(static_cast<float>(f.at(0, 0, 0)), 1.5f);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_TRUE(std::isnan(f.at(0, 0, i))) << i;
  EXPECT_DOUBLE_EQ(f.depths.at(0), 0.0);  // 2-D variable: one layer at the surface

  // Without _FillValue or valid_*, netCDF's default fill for the type is missing.
  auto p2 = test::write_grid(
      "default_fill.nc", g, [](int, int) {},
      [](int id, int v) {
        float d[10] = {1, NC_FILL_FLOAT, 3, 4, 5, 1, NC_FILL_FLOAT, 3, 4, 5};
        nc_ok(nc_put_var_float(id, v, d));
      });
  Field f2 = read_field(p2, ReadRequest{"v"});
  EXPECT_TRUE(std::isnan(f2.at(0, 0, 1)));
  EXPECT_DOUBLE_EQ(f2.at(0, 0, 2), 3);
}

TEST(CF, NegativeHeightsDescendingLatitudeAndTime) {
  test::GridSpec g{test::range(10, 1, 2), test::range(5, -1, 3), {0, -5, -20}, NC_DOUBLE, "up", true, 2};
  auto path = test::write_grid(
      "heights.nc", g, [](int, int) {},
      [](int id, int v) {
        std::vector<double> d(2 * 3 * 3 * 2);
        for (std::size_t i = 0; i < d.size(); ++i) d[i] = static_cast<double>(i);
        nc_ok(nc_put_var_double(id, v, d.data()));
      });
  ReadRequest r{"v"};
  r.time = 1;
  r.depth_max = 10;
  Field f = read_field(path, r);
  ASSERT_EQ(f.depths, (std::vector<double>{0, 5}));
  EXPECT_DOUBLE_EQ(f.lat.first, 5);  // source is already north-first
  // time 1, layer z=-5 (k=1), lat 5 (j=0), lon 11 (i=1): 1*18 + 1*6 + 0*2 + 1
  EXPECT_DOUBLE_EQ(f.at(1, 0, 1), 25);
  r.time = 2;
  EXPECT_EQ(code_of([&] { read_field(path, r); }), Exit::selection);
  EXPECT_EQ(read_layer_depths(path, ""), (std::vector<double>{0, 5, 20}));
}

TEST(CF, FindsVariableByStandardName) {
  test::GridSpec g{test::range(0, 1, 2), test::range(0, 1, 2)};
  auto path = test::write_grid(
      "stdname.nc", g,
      [](int id, int v) { nc_ok(nc_put_att_text(id, v, "standard_name", 22, "sea_water_temperature")); },
      [](int id, int v) {
        float d[4] = {1, 2, 1, 2};
        nc_ok(nc_put_var_float(id, v, d));
      });
  Field f = read_field(path, ReadRequest{"sea_water_temperature"});
  EXPECT_EQ(f.variable, "v");
  const std::string m = message_of([&] { read_field(path, ReadRequest{"salinity"}); }, Exit::variable);
  EXPECT_NE(m.find("no variable named 'salinity'"), std::string::npos);
  EXPECT_NE(m.find("stdname.nc"), std::string::npos);
}

// A HYCOM-shaped 0.08 degree grid whose axes are float32 (as Copernicus Marine stores them):
// the centres are off the regular axis by up to half a float32 unit, which a double tolerance refused.
TEST(CF, Float32AxesFitWithinTheirPrecision) {
  test::GridSpec g;
  g.lon = test::range(98.8, 0.08, 391);
  g.lat = test::range(-9.0, 0.08, 463);
  g.coord_type = NC_FLOAT;
  auto path = test::write_grid("float_axes.nc", g, [](int, int) {}, [&](int id, int v) {
    std::vector<float> data(391 * 463, 1.5f);
    test::nc_ok(nc_put_var_float(id, v, data.data()));
  });
  ReadRequest r;
  r.variable = "v";
  Field f = read_field(path, r);
  EXPECT_EQ(f.lon.count, 391u);
  EXPECT_NEAR(f.lon.first, 98.8, 1e-5);
  EXPECT_NEAR(f.lon.step, 0.08, 1e-9);
  EXPECT_NEAR(f.lat.step, -0.08, 1e-9);
  EXPECT_EQ(f.lon_fit.stored_type, "float");
  EXPECT_GT(f.lon_fit.max_deviation, 1e-7);     // float32 rounding is there
  EXPECT_LT(f.lon_fit.max_deviation, 1.6e-5);   // and within two float32 units at 130
  EXPECT_LT(f.lat_fit.max_deviation, 4e-6);
  // The same centres with one off by 0.001 degree are still refused.
  g.lon[200] += 0.001;
  auto bad = test::write_grid("float_axes_bad.nc", g, [](int, int) {}, [&](int id, int v) {
    std::vector<float> data(391 * 463, 1.5f);
    test::nc_ok(nc_put_var_float(id, v, data.data()));
  });
  try {
    read_field(bad, r);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::variable);
    EXPECT_NE(std::string(e.what()).find("not evenly spaced (value 114.801"), std::string::npos) << e.what();
  }
}

TEST(CF, SinglePointAxisIsRefused) {
  test::GridSpec g{test::range(0, 1, 3), {5.0}};
  auto path = test::write_grid("onepoint.nc", g, [](int, int) {}, [](int id, int v) {
    float d[3] = {1, 2, 3};
    nc_ok(nc_put_var_float(id, v, d));
  });
  const std::string m = message_of([&] { read_field(path, ReadRequest{"v"}); }, Exit::variable);
  EXPECT_NE(m.find("axis 'lat' has a single point"), std::string::npos) << m;
}

TEST(CF, BadAxesAndTypes) {
  test::GridSpec g{{0, 2, 1}, test::range(0, 1, 2)};
  auto path = test::write_grid("nonmono.nc", g, [](int, int) {}, [](int id, int v) {
    float d[6] = {1, 2, 3, 4, 5, 6};
    nc_ok(nc_put_var_float(id, v, d));
  });
  const std::string m = message_of([&] { read_field(path, ReadRequest{"v"}); }, Exit::variable);
  EXPECT_NE(m.find("axis 'lon': axis is not strictly monotonic"), std::string::npos);
  test::GridSpec c{test::range(0, 1, 2), test::range(0, 1, 2), {}, NC_CHAR};
  auto p2 = test::write_grid("chars.nc", c, [](int, int) {}, [](int id, int v) { nc_ok(nc_put_var_text(id, v, "abcd")); });
  EXPECT_EQ(code_of([&] { read_field(p2, ReadRequest{"v"}); }), Exit::variable);
  EXPECT_EQ(code_of([&] { read_field("/nonexistent/x.nc", ReadRequest{"v"}); }), Exit::input);
}

TEST(CF, RefusesHugeRequestsBeforeAllocating) {
  // Declared 200000 x 200000 x 1 floats (~298 GiB as doubles), never written: netCDF-4 keeps it sparse.
  auto path = (test::temp_dir() / "huge.nc").string();
  int id, dy, dx, vy, vx, v;
  nc_ok(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id));
  nc_ok(nc_def_dim(id, "lat", 200000, &dy));
  nc_ok(nc_def_dim(id, "lon", 200000, &dx));
  nc_ok(nc_def_var(id, "lat", NC_DOUBLE, 1, &dy, &vy));
  nc_ok(nc_put_att_text(id, vy, "units", 13, "degrees_north"));
  nc_ok(nc_def_var(id, "lon", NC_DOUBLE, 1, &dx, &vx));
  nc_ok(nc_put_att_text(id, vx, "units", 12, "degrees_east"));
  int dims[2] = {dy, dx};
  nc_ok(nc_def_var(id, "v", NC_FLOAT, 2, dims, &v));
  size_t chunks[2] = {1000, 1000};
  nc_ok(nc_def_var_chunking(id, v, NC_CHUNKED, chunks));  // unwritten chunks take no space
  nc_ok(nc_enddef(id));
  auto lat = test::range(-89.9995, 0.0009, 200000), lon = test::range(-179.9995, 0.0018, 200000);
  nc_ok(nc_put_var_double(id, vy, lat.data()));
  nc_ok(nc_put_var_double(id, vx, lon.data()));
  nc_ok(nc_close(id));
  const std::string m = message_of([&] { read_field(path, ReadRequest{"v"}); }, Exit::memory);
  EXPECT_NE(m.find("GiB, more than the memory limit"), std::string::npos) << m;
  ReadRequest small{"v", Region{0, 0, 0.01, 0.01}};
  EXPECT_NO_THROW(read_field(path, small));  // a small region of it is fine
}

TEST(Memory, ParsesSizes) {
  EXPECT_EQ(parse_bytes("512M"), 512u << 20);
  EXPECT_EQ(parse_bytes("2G"), 2ull << 30);
  EXPECT_EQ(parse_bytes("1000"), 1000u);
  EXPECT_THROW(parse_bytes("lots"), Error);
  EXPECT_THROW(parse_bytes("5Q"), Error);
  EXPECT_GT(default_memory_limit(), 0u);
}

namespace ocast {
std::optional<std::uint64_t> classic_expected_size(const std::string& file, std::string* problem = nullptr);
}

TEST(CF, ClassicHeaderSizeMatchesCompleteFiles) {
  // Complete real files (ferret-datasets; one has a record dimension) and one written here.
  std::vector<std::string> files = {"/usr/share/ferret-vis/data/levitus_climatology.cdf",
                                    "/usr/share/ferret-vis/data/etopo20.cdf",
                                    "/usr/share/ferret-vis/data/ocean_atlas_subset.nc",
                                    "/usr/share/ferret-vis/data/coads_climatology.cdf"};
  test::GridSpec g{test::range(0, 1, 3), test::range(0, 1, 2), {0, 10}, NC_SHORT, "down", true, 2};
  files.push_back(test::write_grid("records.nc", g, [](int, int) {}, [](int id, int v) {
    std::vector<short> d(2 * 2 * 2 * 3, 7);
    nc_ok(nc_put_var_short(id, v, d.data()));
  }));
  for (const auto& f : files) {
    std::string problem;
    auto expected = classic_expected_size(f, &problem);
    ASSERT_TRUE(expected.has_value()) << f;
    EXPECT_EQ(*expected, std::filesystem::file_size(f)) << f;
    EXPECT_EQ(problem, "") << f;
  }
}

TEST(CF, ClassicHeaderCountsBeyondTheFileAreRefusedBeforeNetcdfReadsThem) {
  // A variable declaring 2^30 dimensions in a 900-byte file: netCDF-C 4.9 allocates for them in
  // nc_open (7.7 GB for the input fuzz_netcdf found); the reader refuses the file first.
  test::GridSpec g{test::range(0, 1, 3), test::range(0, 1, 2), {0, 10}, NC_SHORT, "down", false, 1};
  const std::string f = test::write_grid("counts.nc", g, [](int, int) {}, [](int id, int v) {
    std::vector<short> d(2 * 2 * 3, 7);
    nc_ok(nc_put_var_short(id, v, d.data()));
  });
  std::string bytes;
  {
    std::ifstream in(f, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // The last variable's name "v" is followed by its dimension count (big-endian 3): make it 2^30.
  const std::string marker = std::string("\0\0\0\x01v\0\0\0\0\0\0\x03", 12);
  const auto at = bytes.rfind(marker);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 8] = 0x40;
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  std::string problem;
  (void)classic_expected_size(f, &problem);
  EXPECT_NE(problem.find("declares 1073741827 dimensions of a variable"), std::string::npos) << problem;
  ReadRequest r;
  r.variable = "v";
  try {
    (void)read_field(f, r);
    FAIL() << "read a corrupt header";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::input);
    EXPECT_NE(std::string(e.what()).find("corrupt header"), std::string::npos) << e.what();
  }
}

TEST(CF, ClassicHeaderWithAnUnknownVariableTypeIsRefusedBeforeNetcdfDividesByItsSize) {
  // fuzz_netcdf's SIGFPE: netCDF-C 4.9 divides by the size of a variable's type in nc_open
  // (NC_check_vlen), and an unknown type code has size 0. The reader refuses the file first.
  const std::string f = (test::temp_dir() / "badtype.nc").string();
  int id, dim, var;
  nc_ok(nc_create(f.c_str(), NC_CLOBBER, &id));
  nc_ok(nc_def_dim(id, "x", 2, &dim));
  nc_ok(nc_def_var(id, "w", NC_SHORT, 1, &dim, &var));
  nc_ok(nc_close(id));
  std::string bytes;
  {
    std::ifstream in(f, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // name "w", 1 dimension (id 0), no attributes (ABSENT, 0), then the type code: NC_SHORT = 3.
  const std::string marker = std::string("\0\0\0\x01w\0\0\0\0\0\0\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x03", 28);
  const auto at = bytes.find(marker);
  ASSERT_NE(at, std::string::npos);
  {
    std::string problem;
    EXPECT_TRUE(classic_expected_size(f, &problem).has_value());
    EXPECT_EQ(problem, "");
  }
  bytes[at + 27] = 12;
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  std::string problem;
  (void)classic_expected_size(f, &problem);
  EXPECT_EQ(problem, "corrupt header: a variable has type code 12, not a classic type");
  ReadRequest r;
  r.variable = "w";
  try {
    (void)read_field(f, r);
    FAIL() << "read a corrupt header";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::input);
    EXPECT_NE(std::string(e.what()).find("type code 12"), std::string::npos) << e.what();
  }
}
