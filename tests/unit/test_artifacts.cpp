// SPDX-License-Identifier: MIT
// The artifact modules of tools/format: each writer's output read back by its reader.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "nc_fixture.hpp"
#include "ocast/atlas.hpp"
#include "ocast/colour_mapping.hpp"
#include "ocast/depthid_texture.hpp"
#include "ocast/error.hpp"
#include "ocast/png.hpp"
#include "ocast/proxy_mesh.hpp"

using namespace ocast;

namespace {

// Writes `pixels` as PNG to dir/name and returns a texture object for it.
json texture_file(const std::filesystem::path& dir, const std::string& name, int w, int h, int channels,
                  const std::vector<std::uint8_t>& pixels) {
  AtomicFile f(dir / name);
  write_png(f, w, h, channels, pixels);
  f.commit();
  return {{"path", name}, {"width", w}, {"height", h}};
}

}  // namespace

TEST(Atlas, LayoutIsAboutSquareAndHoldsEveryLayer) {
  const AtlasLayout a = AtlasLayout::for_grid(391, 463, 40);
  EXPECT_GE(a.columns * a.rows, a.layers);
  EXPECT_LT((a.columns - 1) * a.rows, a.layers);  // no empty column
  const double aspect = static_cast<double>(a.width()) / static_cast<double>(a.height());
  EXPECT_GT(aspect, 0.5);
  EXPECT_LT(aspect, 2.0);
  EXPECT_EQ(a.tile_x(7), (7 % a.columns) * 391);
  EXPECT_EQ(a.tile_y(7), (7 / a.columns) * 463);
}

TEST(Atlas, EncodedVolumeReadsBackWithinQuantization) {
  const auto dir = test::temp_dir();
  const std::size_t nx = 5, ny = 3, nz = 4;
  std::vector<double> values(nx * ny * nz);
  for (std::size_t c = 0; c < values.size(); ++c) values[c] = c % 7 == 3 ? NAN : 10.0 + 0.37 * static_cast<double>(c);
  const AtlasLayout layout = AtlasLayout::for_grid(nx, ny, nz);
  Quantizer q(10.0, 10.0 + 0.37 * static_cast<double>(values.size() - 1));
  const auto px = encode_atlas(layout, values, q);
  json pack = {{"variable", {{"name", "t"}, {"units", "degC"}, {"long_name", "T"}}},
               {"grid", {{"lon", axis_json({100, 0.5, nx})}, {"lat", axis_json({20, -0.5, ny})}, {"depths_m", {0, 5, 10, 20}}}}};
  json tex = texture_file(dir, "a.png", static_cast<int>(layout.width()), static_cast<int>(layout.height()), 4, px);
  pack["texture"] = atlas_texture_json(layout, "a.png", "", 10.0, 10.0 + 0.37 * static_cast<double>(values.size() - 1));
  const PackVolume v = read_pack_volume(pack, dir, "a.png.json", -1.0f);
  ASSERT_EQ(v.values.size(), values.size());
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (std::isnan(values[c])) {
      EXPECT_EQ(v.valid[c], 0) << c;
      EXPECT_EQ(v.values[c], -1.0f) << c;
    } else {
      EXPECT_EQ(v.valid[c], 1) << c;
      EXPECT_NEAR(v.values[c], values[c], 1e-5) << c;
    }
  }
  EXPECT_EQ(v.lon.count, nx);
  EXPECT_EQ(v.depths_m.size(), nz);
}

TEST(Atlas, TilesThatDisagreeWithTheGridAreRefused) {
  const auto dir = test::temp_dir();
  const AtlasLayout layout = AtlasLayout::for_grid(4, 4, 2);
  json pack = {{"variable", {{"name", "t"}, {"units", ""}, {"long_name", ""}}},
               {"grid", {{"lon", axis_json({0, 1, 5})}, {"lat", axis_json({3, -1, 4})}, {"depths_m", {0, 10}}}},
               {"texture", atlas_texture_json(layout, "x.png", "", 0, 1)}};
  try {
    read_pack_volume(pack, dir, "p.json", 0);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::descriptor);
    EXPECT_NE(std::string(e.what()).find("p.json.texture: tiles of 4x4x2 do not match the grid"), std::string::npos) << e.what();
  }
}

TEST(DepthId, TexelsReadBackAsLayersAndIntervals) {
  const auto dir = test::temp_dir();
  const std::vector<double> depths = {0, 2, 5, 10, 30};
  std::size_t width = 0;
  const double unit = depthid_interval_unit(depths);
  const auto rgb = depthid_texels(depths, 30, 1.0, unit, &width);
  json tex = texture_file(dir, "d.png", static_cast<int>(width), 1, 3, rgb);
  json doc = {{"texture", depthid_texture_json("d.png", "", width, 1.0, 30, unit)}};
  const DepthIdTable t = read_depthid(doc, dir, depths.size(), "d.png.json");
  ASSERT_EQ(t.layer.size(), 31u);
  EXPECT_EQ(t.layer[0], 0);
  EXPECT_EQ(t.layer[4], 1);   // 4 m lies in [2, 5)
  EXPECT_EQ(t.layer[5], 2);
  EXPECT_EQ(t.layer[29], 3);
  EXPECT_EQ(t.layer[30], 4);
  EXPECT_NEAR(t.interval_m[4], 3.0, 1e-6);
  EXPECT_NEAR(t.interval_m[12], 20.0, 1e-6);
  EXPECT_NEAR(t.interval_m[30], 20.0, 1e-6);  // below the deepest layer the last interval repeats
  try {
    read_depthid(doc, dir, 3, "d.png.json");  // a grid of 3 layers: texel 29 names layer 3
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::descriptor);
  }
}

TEST(ProxyMesh, PlyRoundTripsAndRefusesTruncation) {
  const auto dir = test::temp_dir();
  Mesh m;
  m.lon = {110, 111, 110.5, 110.5};
  m.lat = {10, 10, 11, 10.5};
  m.depth = {-2.5, -2.5, -2.5, 120.25};
  m.indices = {0, 1, 2, 0, 3, 1, 1, 3, 2, 2, 3, 0};
  m.part = {kTop, kWall, kWall, kBottom};
  const std::string bytes = encode_ply(m);
  EXPECT_EQ(bytes.rfind("ply\nformat binary_little_endian 1.0\ncomment", 0), 0u);
  std::ofstream(dir / "m.ply", std::ios::binary) << bytes;
  const Mesh back = read_ply(dir / "m.ply", "m.ply");
  EXPECT_EQ(back.lon, m.lon);
  EXPECT_EQ(back.lat, m.lat);
  EXPECT_EQ(back.depth, m.depth);
  EXPECT_EQ(back.indices, m.indices);
  EXPECT_EQ(back.part, m.part);
  std::ofstream(dir / "t.ply", std::ios::binary) << bytes.substr(0, bytes.size() - 5);
  try {
    read_ply(dir / "t.ply", "t.ply");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::input);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(ColourMapping, InverseUndoesTheMapAndTheLastIntervalWins) {
  for (double L : {1.0 / 6, 0.5, 1.0, 1.0 + 1e-9, 4.0, 32.0})
    for (double v = 0; v <= 1.0; v += 0.125) EXPECT_NEAR(inverse_nonlinear_map(nonlinear_map(v, L), L), v, 1e-9) << L;
  EXPECT_NEAR(nonlinear_map(0.5, 4.0), 1.0 / 3.0, 1e-12);  // (4^0.5 - 1) / 3
  const std::vector<Interval> tf = {{0.0, 1.0, 0.1}, {0.4, 0.6, 0.8}, {0.5, 0.5, 0.3}};
  EXPECT_EQ(opacity_at(tf, 0.2), 0.1);
  EXPECT_EQ(opacity_at(tf, 0.45), 0.8);
  EXPECT_EQ(opacity_at(tf, 0.5), 0.3);
  EXPECT_EQ(opacity_at({{0.2, 0.3, 1.0}}, 0.9), 0.0);
  EXPECT_EQ(opacity_at(default_transfer_function(), 0.7), 0.02);
  EXPECT_EQ(opacity_reference_length(100, 300), 300);
}

// The renderer's macrocells take their skip and step factor from these bounds (update_occupancy).
TEST(ColourMapping, OpacityBoundsSeeEveryIntervalEdgeInTheRange) {
  const std::vector<Interval> tf = {{0.0, 1.0, 0.1}, {0.4, 0.6, 0.8}, {0.5, 0.5, 0.3}};
  EXPECT_EQ(opacity_bounds(tf, 0.1, 0.3), (std::array<double, 2>{0.1, 0.1}));
  EXPECT_EQ(opacity_bounds(tf, 0.3, 0.45), (std::array<double, 2>{0.1, 0.8}));  // the edge at 0.4 inside
  EXPECT_EQ(opacity_bounds(tf, 0.45, 0.55), (std::array<double, 2>{0.3, 0.8}));  // the point interval at 0.5
  const std::vector<Interval> warm = {{0.9, 1.0, 1.0}};
  EXPECT_EQ(opacity_bounds(warm, 0.0, 0.89), (std::array<double, 2>{0.0, 0.0}));  // hidden
  EXPECT_EQ(opacity_bounds(warm, 0.85, 0.95), (std::array<double, 2>{0.0, 1.0}));
  EXPECT_EQ(opacity_bounds(warm, 0.92, 0.98), (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(opacity_bounds(warm, 0.0, 1.0), (std::array<double, 2>{0.0, 1.0}));
  EXPECT_EQ(opacity_bounds({{0.2, 0.3, 0.0}, {0.0, 1.0, 0.5}}, 0.0, 1.0), (std::array<double, 2>{0.5, 0.5}));  // later wins
}
