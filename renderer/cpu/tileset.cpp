// SPDX-License-Identifier: MIT
#include "tileset.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <system_error>

#include "legend.hpp"
#include "ocast/colour_mapping.hpp"
#include "ocast/document.hpp"
#include "ocast/error.hpp"
#include "ocast/proxy_mesh.hpp"
#include "reference.hpp"
#include "scene_geometry.hpp"

namespace ocast::render {
namespace {

// 3D Tiles metadata identifiers: ^[a-zA-Z_][a-zA-Z0-9_]*$.
std::string identifier(const std::string& name) {
  std::string s;
  for (char c : name) s.push_back(std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_');
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s.insert(s.begin(), '_');
  return s;
}

// Invalid voxels next to water (26-neighbourhood) take the valid-weighted mean of their water
// neighbours, so that Cesium's trilinear filtering keeps the coast's values; the rest noData.
void fill_next_to_water(VoxelLevel& l) {
  const std::vector<float> value = l.value;
  for (int z = 0; z < l.nz; ++z)
    for (int y = 0; y < l.ny; ++y)
      for (int x = 0; x < l.nx; ++x) {
        const std::size_t at = l.at(x, y, z);
        if (l.valid[at] > 0) continue;
        double sum = 0, w = 0;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int X = x + dx, Y = y + dy, Z = z + dz;
              if (X < 0 || Y < 0 || Z < 0 || X >= l.nx || Y >= l.ny || Z >= l.nz) continue;
              const std::size_t n = l.at(X, Y, Z);
              if (l.valid[n] > 0) sum += l.valid[n] * value[n], w += l.valid[n];
            }
        l.value[at] = w > 0 ? static_cast<float>(sum / w) : kTilesNoData;
      }
}

// The level above: 2 x 2 x 2 voxels into one, valid their mean, value the valid-weighted mean.
VoxelLevel coarsen(const VoxelLevel& f) {
  VoxelLevel c;
  c.nx = f.nx / 2, c.ny = f.ny / 2, c.nz = f.nz / 2;
  c.value.assign(static_cast<std::size_t>(c.nx) * c.ny * c.nz, kTilesNoData);
  c.valid.assign(c.value.size(), 0.0f);
  for (int z = 0; z < c.nz; ++z)
    for (int y = 0; y < c.ny; ++y)
      for (int x = 0; x < c.nx; ++x) {
        double sum = 0, w = 0;
        for (int k = 0; k < 8; ++k) {
          const std::size_t n = f.at(2 * x + (k & 1), 2 * y + (k >> 1 & 1), 2 * z + (k >> 2));
          if (f.valid[n] > 0) sum += f.valid[n] * f.value[n], w += f.valid[n];
        }
        const std::size_t at = c.at(x, y, z);
        c.valid[at] = static_cast<float>(w / 8);
        if (w > 0) c.value[at] = static_cast<float>(sum / w);
      }
  return c;
}

void put(std::string& s, const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); }
void pad(std::string& s, char c, std::size_t to) {
  while (s.size() % to) s.push_back(c);
}

struct Names {
  std::string value, valid = "water_fraction";
};

json metadata_schema(const Variable& var, const Names& n) {
  std::string about = var.long_name.empty() ? var.name : var.long_name;
  if (!var.units.empty()) about += " (" + var.units + ")";
  return {{"id", "oceancast"},
          {"classes",
           {{"ocean",
             {{"name", "OceanCast scene voxels"},
              {"properties",
               {{n.value,
                 {{"name", var.name},
                  {"description", about + "; noData where no water is within one cell; next to water, the mean of the water "
                                          "neighbours (read " + n.valid + ")"},
                  {"type", "SCALAR"},
                  {"componentType", "FLOAT32"},
                  {"noData", kTilesNoData},
                  {"extras", {{"units", var.units}}}}},
                {n.valid,
                 {{"name", "water fraction"},
                  {"description", "share of the voxel that is water with data (0: land, below the seabed or missing)"},
                  {"type", "SCALAR"},
                  {"componentType", "FLOAT32"}}}}}}}}}};
}

// The voxels of tile (tx, ty, tz) of a level with one voxel of padding on each side (edges clamped).
void tile_voxels(const VoxelLevel& l, const std::array<int, 3>& d, int tx, int ty, int tz, std::vector<float>& value,
                 std::vector<float>& valid) {
  value.clear(), valid.clear();
  for (int z = -1; z <= d[2]; ++z)
    for (int y = -1; y <= d[1]; ++y)
      for (int x = -1; x <= d[0]; ++x) {
        const std::size_t at = l.at(std::clamp(tx * d[0] + x, 0, l.nx - 1), std::clamp(ty * d[1] + y, 0, l.ny - 1),
                                    std::clamp(tz * d[2] + z, 0, l.nz - 1));
        value.push_back(l.value[at]);
        valid.push_back(l.valid[at]);
      }
}

bool tile_has_water(const VoxelLevel& l, const std::array<int, 3>& d, int tx, int ty, int tz) {
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
        if (l.valid[l.at(tx * d[0] + x, ty * d[1] + y, tz * d[2] + z)] > 0) return true;
  return false;
}

std::string voxel_glb(const std::vector<float>& value, const std::vector<float>& valid, const std::array<int, 3>& d,
                      const json& schema, const Names& n) {
  std::string bin;
  json accessors = json::array(), views = json::array();
  for (const auto* a : {&value, &valid}) {
    const std::size_t start = bin.size();
    put(bin, a->data(), a->size() * sizeof(float));
    views.push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", a->size() * sizeof(float)}});
    const auto [lo, hi] = std::minmax_element(a->begin(), a->end());
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", 5126}, {"count", a->size()}, {"type", "SCALAR"},
                         {"min", {*lo}}, {"max", {*hi}}});
  }
  json voxels = {{"dimensions", {d[0], d[1], d[2]}}, {"padding", {{"before", {1, 1, 1}}, {"after", {1, 1, 1}}}}};
  json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "OceanCast ocast-tiles"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      // Mode 0x80000002: an ellipsoid voxel grid (EXT_primitive_voxels draft, longitude, latitude, height).
      {"meshes", {{{"primitives", {{{"mode", 2147483650u}, {"attributes", {{"_VALUE", 0}, {"_WATER", 1}}},
                                     {"extensions", {{"EXT_primitive_voxels", voxels}}}}}}}}},
      {"extensionsUsed", {"EXT_primitive_voxels", "EXT_structural_metadata"}},
      {"extensionsRequired", {"EXT_primitive_voxels", "EXT_structural_metadata"}},
      {"extensions",
       {{"EXT_structural_metadata",
         {{"schema", schema},
          {"propertyAttributes", {{{"class", "ocean"}, {"properties", {{n.value, {{"attribute", "_VALUE"}}}, {n.valid, {{"attribute", "_WATER"}}}}}}}}}}}},
      {"buffers", {{{"byteLength", bin.size()}}}},
      {"bufferViews", views},
      {"accessors", accessors},
  };
  return glb_container(gltf.dump(), std::move(bin));
}

// The binary subtree (3D Tiles 1.1 implicit tiling): "subt", version 1, JSON and binary chunk
// lengths as uint64, the JSON padded to 8 bytes with spaces, the bitstream padded to 8 with zeros.
std::string subtree_file(const std::vector<std::uint8_t>& bits, std::size_t available, std::size_t total) {
  json doc;
  std::string bin;
  if (available == total) {
    doc = {{"tileAvailability", {{"constant", 1}}}, {"contentAvailability", {{{"constant", 1}}}}, {"childSubtreeAvailability", {{"constant", 0}}}};
  } else {
    bin.assign(bits.begin(), bits.end());
    pad(bin, '\0', 8);
    doc = {{"buffers", {{{"byteLength", bin.size()}}}},
           {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bits.size()}}}},
           {"tileAvailability", {{"bitstream", 0}, {"availableCount", available}}},
           {"contentAvailability", {{{"bitstream", 0}, {"availableCount", available}}}},
           {"childSubtreeAvailability", {{"constant", 0}}}};
  }
  std::string js = doc.dump();
  pad(js, ' ', 8);
  std::string out;
  auto u32 = [&](std::uint32_t x) { put(out, &x, 4); };
  auto u64 = [&](std::uint64_t x) { put(out, &x, 8); };
  u32(0x74627573);  // "subt"
  u32(1);
  u64(js.size());
  u64(bin.size());
  return out + js + bin;
}

void write_file(const std::filesystem::path& file, const std::string& bytes) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream f(file, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (ec || !f.flush()) throw Error(Exit::output, file.string() + ": cannot be written");
}

json region_radians(double west, double south, double east, double north, double bottom, double top) {
  auto wrap = [](double lon) { return radians(std::remainder(lon, 360.0)); };
  double w = wrap(west), e = wrap(east);
  if (east - west >= 360 - 1e-9) w = -kPi, e = kPi;
  return {w, radians(south), e, radians(north), bottom, top};
}

// ocast-render's terrain colour of elevation e (shaders/surface.frag): land green to brown up
// to 2000 m, the seabed pale to dark blue-grey by the square root of the depth to 5000 m.
std::array<float, 3> terrain_colour(double e) {
  auto ramp = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    return std::array<float, 3>{static_cast<float>(a[0] + (b[0] - a[0]) * t), static_cast<float>(a[1] + (b[1] - a[1]) * t),
                                static_cast<float>(a[2] + (b[2] - a[2]) * t)};
  };
  return e >= 0 ? ramp({0.36, 0.52, 0.30}, {0.72, 0.64, 0.50}, e / 2000.0) : ramp({0.78, 0.80, 0.74}, {0.20, 0.26, 0.36}, std::sqrt(-e / 5000.0));
}

// The seabed and land as a mesh from the DEM over the data's extent, at most 256 x 256 vertices.
Mesh seabed_mesh(const Scene& s) {
  Mesh m;
  const Dem& d = *s.dem;
  const int n = 256;
  const int nx = std::clamp(static_cast<int>(std::ceil(s.data.width() / std::fabs(d.lon.step))) + 1, 2, n);
  const int ny = std::clamp(static_cast<int>(std::ceil((s.data.north - s.data.south) / std::fabs(d.lat.step))) + 1, 2, n);
  auto elevation = [&](double lon, double lat, bool& ok) {
    const double u = std::clamp(d.lon.index(lon), 0.0, d.lon.size() - 1.0), v = std::clamp(d.lat.index(lat), 0.0, d.lat.size() - 1.0);
    const int i = static_cast<int>(std::lround(u)), j = static_cast<int>(std::lround(v));
    ok = d.valid[static_cast<std::size_t>(j) * d.lon.count + i] != 0;
    return d.at(static_cast<std::size_t>(j), static_cast<std::size_t>(i));
  };
  std::vector<std::uint8_t> ok(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double lon = s.data.west + s.data.width() * i / (nx - 1), lat = s.data.south + (s.data.north - s.data.south) * j / (ny - 1);
      bool valid = false;
      const double e = elevation(lon, lat, valid);
      ok[static_cast<std::size_t>(j) * nx + i] = valid;
      m.lon.push_back(lon), m.lat.push_back(lat), m.depth.push_back(valid ? -e : 0.0);
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i, b = a + 1, c = a + nx, e = c + 1;
      if (!ok[a] || !ok[b] || !ok[c] || !ok[e]) continue;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, c});
      m.part.insert(m.part.end(), {kBottom, kBottom});
    }
  return m;
}

// A one-tile tileset surface/NAME.json of a mesh as a glTF tile on WGS84; returns its path.
// `g` brings the mesh's own glTF options (normals, colours); the placement is set here.
std::string write_surface(const Mesh& mesh, const char* name, const char* title, GlbPlacement g, const TilesOptions& o,
                          const std::filesystem::path& dir, const json& region, double error_m) {
  g.wgs84 = true, g.exaggeration = o.exaggeration, g.generator = "OceanCast ocast-tiles", g.name = title;
  const std::string glb = std::string(name) + ".glb";
  write_file(dir / "surface" / glb, encode_glb_on(mesh, g));
  const auto t = glb_tile_transform(mesh, g);
  json ts = {{"asset", {{"version", "1.1"}, {"generator", "OceanCast ocast-tiles"}}},
             {"geometricError", error_m},
             {"root", {{"boundingVolume", {{"region", region}}}, {"geometricError", 0.0}, {"refine", "ADD"}, {"content", {{"uri", glb}}},
                       {"transform", std::vector<double>(t.begin(), t.end())}}}};
  write_file(dir / "surface" / (std::string(name) + ".json"), dump_json(ts));
  return "surface/" + std::string(name) + ".json";
}

}  // namespace

VoxelGrid build_voxel_grid(const Scene& s, std::size_t variable, const TilesOptions& o) {
  RenderOptions ro;
  ro.var = s.variables.at(variable).name;
  const Reference ref(s, ro);
  VoxelGrid g;
  const int K = o.subdivide;
  g.data_nx = s.lon.size() * K, g.data_ny = s.lat.size() * K;
  const double depth = s.depth_max();
  g.data_nz = std::clamp(static_cast<int>(std::ceil(depth / s.min_interval() - 1e-9)), 1, o.max_heights);
  const double dz = depth / g.data_nz;
  const int per_axis = 1 << (o.levels - 1);
  const int n[3] = {g.data_nx, g.data_ny, g.data_nz};
  for (int a = 0; a < 3; ++a) {
    g.tile[a] = (n[a] + per_axis - 1) / per_axis;
    if (o.levels > 1 && g.tile[a] < 2)
      throw Error(Exit::usage, "--levels " + std::to_string(o.levels) + ": more tiles than the " + std::to_string(n[a]) +
                                   " cells along an axis; use fewer levels");
  }
  const double dlon = std::fabs(s.lon.step) / K, dlat = std::fabs(s.lat.step) / K;
  g.west = s.data.west, g.south = s.data.south;
  g.east = g.west + per_axis * g.tile[0] * dlon;
  g.north = g.south + per_axis * g.tile[1] * dlat;
  g.top_m = 0, g.bottom_m = -per_axis * g.tile[2] * dz;
  if (g.north > 90 + 1e-9)
    throw Error(Exit::usage, "--levels " + std::to_string(o.levels) + ": the tiles would reach " + num(g.north) +
                                 " N, past the pole; use fewer levels");
  if (g.east - g.west > 360 + 1e-9)
    throw Error(Exit::usage, "--levels " + std::to_string(o.levels) + ": the tiles would go round the Earth; use fewer levels");
  VoxelLevel fine;
  fine.nx = per_axis * g.tile[0], fine.ny = per_axis * g.tile[1], fine.nz = per_axis * g.tile[2];
  fine.value.assign(static_cast<std::size_t>(fine.nx) * fine.ny * fine.nz, kTilesNoData);
  fine.valid.assign(fine.value.size(), 0.0f);
  // Voxel centres: K x K per data cell, south to north; the cell centres themselves when K = 1.
  for (int z = 0; z < g.data_nz; ++z) {
    const double d = depth - (z + 0.5) * dz;  // z counts up from the data's bottom
    for (int y = 0; y < g.data_ny; ++y) {
      const double lat = g.south + (y + 0.5) * dlat;
      for (int x = 0; x < g.data_nx; ++x) {
        double v = 0;
        if (!ref.sample_at(g.west + (x + 0.5) * dlon, lat, d, v)) continue;
        const std::size_t at = fine.at(x, y, z + fine.nz - g.data_nz);
        fine.value[at] = static_cast<float>(v);
        fine.valid[at] = 1.0f;
      }
    }
  }
  g.levels.assign(static_cast<std::size_t>(o.levels), VoxelLevel{});
  g.levels.back() = std::move(fine);
  for (int l = o.levels - 2; l >= 0; --l) g.levels[l] = coarsen(g.levels[l + 1]);
  for (auto& l : g.levels) fill_next_to_water(l);
  return g;
}

namespace {

// What the voxel tiles written hold: availability bits (level l's tiles in Morton order, x the
// lowest bit, after the (8^l - 1) / 7 bits of the levels above, least significant bit first),
// the counts, and the range of the water's values.
struct TilesWritten {
  std::vector<std::uint8_t> bits;
  std::size_t available = 0, total = 0;
  std::vector<std::size_t> per_level;
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
};

TilesWritten write_voxel_tiles(const VoxelGrid& g, const json& schema, const Names& names, const std::filesystem::path& dir) {
  TilesWritten w;
  std::size_t bit = 0;
  std::vector<float> value, valid;
  for (int l = 0; l < static_cast<int>(g.levels.size()); ++l) {
    const VoxelLevel& lv = g.levels[l];
    const std::size_t count = std::size_t{1} << (3 * l);
    w.bits.resize((bit + count + 7) / 8, 0);
    std::size_t here = 0;
    for (std::size_t m = 0; m < count; ++m) {
      int x = 0, y = 0, z = 0;  // Morton index m back to (x, y, z)
      for (int b = 0; b < l; ++b) x |= (m >> (3 * b) & 1) << b, y |= (m >> (3 * b + 1) & 1) << b, z |= (m >> (3 * b + 2) & 1) << b;
      ++w.total;
      if (!tile_has_water(lv, g.tile, x, y, z)) continue;
      w.bits[(bit + m) / 8] |= static_cast<std::uint8_t>(1u << ((bit + m) % 8));
      ++w.available, ++here;
      tile_voxels(lv, g.tile, x, y, z, value, valid);
      for (std::size_t i = 0; i < value.size(); ++i)
        if (valid[i] > 0) w.lo = std::min(w.lo, value[i]), w.hi = std::max(w.hi, value[i]);
      write_file(dir / "tiles" / std::to_string(l) / std::to_string(x) / std::to_string(y) / (std::to_string(z) + ".glb"),
                 voxel_glb(value, valid, g.tile, schema, names));
    }
    bit += count;
    w.per_level.push_back(here);
  }
  return w;
}

json voxel_tileset(const VoxelGrid& g, const json& schema, const Names& names, const TilesWritten& w, const json& region, double error_m) {
  const int levels = static_cast<int>(g.levels.size());
  return {
      {"asset", {{"version", "1.1"}, {"generator", "OceanCast ocast-tiles"}}},
      {"schema", schema},
      {"statistics", {{"classes", {{"ocean", {{"count", w.available}, {"properties", {{names.value, {{"min", w.lo}, {"max", w.hi}}}, {names.valid, {{"min", 0.0}, {"max", 1.0}}}}}}}}}}},
      {"geometricError", error_m},
      {"root",
       {{"boundingVolume", {{"region", region}}},
        {"geometricError", error_m},
        {"refine", "REPLACE"},
        {"content",
         {{"uri", "tiles/{level}/{x}/{y}/{z}.glb"},
          {"extensions",
           {{"3DTILES_content_voxels",
             {{"dimensions", g.tile}, {"padding", {{"before", {1, 1, 1}}, {"after", {1, 1, 1}}}}, {"class", "ocean"}}}}}}},
        {"implicitTiling",
         {{"subdivisionScheme", "OCTREE"}, {"subtreeLevels", levels}, {"availableLevels", levels}, {"subtrees", {{"uri", "subtrees/{level}/{x}/{y}/{z}.subtree"}}}}}}},
      {"extensionsUsed", {"3DTILES_content_voxels"}},
      {"extensionsRequired", {"3DTILES_content_voxels"}},
  };
}

// ocast-tiles.json: the colouring ocast-render would use, for the web viewer.
json tiles_descriptor(const Scene& s, const Variable& var, const RenderOptions& ro, const TilesOptions& o, const VoxelGrid& g,
                      const Names& names, const TilesWritten& w, const json& proxy, const json& seabed) {
  RenderOptions view = ro;
  view.var = var.name;
  view.exaggeration = o.exaggeration;
  const Reference ref(s, view);
  const Colormap cmap = variable_colormap(var, view);
  json rgb = json::array();
  for (const auto& c : cmap) rgb.push_back({c[0], c[1], c[2]});
  json opacity = json::array();
  for (const auto& iv : effective_opacity(view)) opacity.push_back({{"from", iv.from}, {"to", iv.to}, {"alpha", iv.alpha}});
  const Camera cam = ro.camera ? *ro.camera : default_camera(s);
  json doc = document_head("ocast-tiles", "ocast-tiles");
  doc.update({{"scene", s.file.filename().string()},
              {"variable", {{"name", var.name}, {"property", names.value}, {"water_property", names.valid}, {"units", var.units}, {"long_name", var.long_name}}},
              {"range", {{"min", ref.range().min}, {"max", ref.range().max}}},
              {"nonlinear_L", ref.nonlinear_L()},
              {"colormap", {{"name", view.colormap == "auto" ? default_colormap(var.name, var.long_name) : view.colormap}, {"rgb", rgb}}},
              {"opacity", opacity},
              {"opacity_correction", view.opacity_correction},
              {"opacity_reference_m", ref.ds_ref()},
              {"exaggeration", o.exaggeration},
              {"no_data", kTilesNoData},
              {"background", {kBackground.x, kBackground.y, kBackground.z}},
              {"camera", {{"lon", cam.lon}, {"lat", cam.lat}, {"range_km", cam.range_m / 1000}, {"heading", cam.heading}, {"pitch", cam.pitch}, {"fov_y_deg", cam.fov_y_deg}}},
              {"grid", {{"region", region_json(Region{g.west, g.south, g.east, g.north})}, {"data_region", region_json(s.data)}, {"bottom_m", g.bottom_m}, {"top_m", g.top_m},
                        {"data_cells", {g.data_nx, g.data_ny, g.data_nz}}, {"tile_dimensions", g.tile}, {"padding", 1},
                        {"levels", o.levels}, {"tiles_per_level", w.per_level}}},
              {"time", scene_date(s)},
              {"files", {{"voxels", "tileset.json"}, {"proxy", proxy}, {"seabed", seabed}}}});
  return doc;
}

// A temporary folder beside `out`, removed unless renamed into place by commit(): the old
// folder (only an earlier ocast-tiles one) moved aside, the new one renamed in, the old removed.
class AtomicFolder {
 public:
  AtomicFolder(const std::filesystem::path& target, const std::string& shown) : shown_(shown) {
    out_ = std::filesystem::absolute(target).lexically_normal();
    if (out_.filename().empty()) throw Error(Exit::usage, "--out " + shown + ": not a folder name");
    std::error_code ec;
    const std::filesystem::path parent = out_.parent_path();
    if (!std::filesystem::is_directory(parent, ec)) throw Error(Exit::output, shown + ": " + parent.string() + " is not a folder");
    tmp_ = parent / ("." + out_.filename().string() + ".tmp-" + std::to_string(rng_() % 1000000000));
    if (!std::filesystem::create_directory(tmp_, ec) || ec) throw Error(Exit::output, shown + ": cannot create a folder in " + parent.string());
  }
  ~AtomicFolder() {
    std::error_code e;
    if (!tmp_.empty()) std::filesystem::remove_all(tmp_, e);
  }
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;
  const std::filesystem::path& temp() const { return tmp_; }
  const std::filesystem::path& target() const { return out_; }
  void commit() {
    std::error_code ec;
    const std::filesystem::path old = out_.parent_path() / ("." + out_.filename().string() + ".old-" + std::to_string(rng_() % 1000000000));
    const bool had = std::filesystem::exists(out_, ec);
    if (had) {
      if (!std::filesystem::is_directory(out_) || !std::filesystem::exists(out_ / "ocast-tiles.json"))
        throw Error(Exit::output, shown_ + ": exists and is not an ocast-tiles folder; not replaced");
      std::filesystem::rename(out_, old, ec);
      if (ec) throw Error(Exit::output, shown_ + ": cannot be replaced: " + ec.message());
    }
    std::filesystem::rename(tmp_, out_, ec);
    if (ec) throw Error(Exit::output, shown_ + ": cannot be written: " + ec.message());
    tmp_.clear();
    if (had) std::filesystem::remove_all(old, ec);
  }

 private:
  std::string shown_;
  std::filesystem::path out_, tmp_;
  std::mt19937_64 rng_{std::random_device{}()};
};

}  // namespace

void write_tileset(const Scene& s, std::size_t variable, const RenderOptions& ro, const TilesOptions& o) {
  const Variable& var = s.variables.at(variable);
  const VoxelGrid g = build_voxel_grid(s, variable, o);
  AtomicFolder folder(o.out, o.out.string());
  const std::filesystem::path& tmp = folder.temp();
  Names names;
  names.value = identifier(var.name);
  if (names.value == names.valid) names.valid += "_";
  const json schema = metadata_schema(var, names);
  const TilesWritten w = write_voxel_tiles(g, schema, names, tmp);
  if (w.available == 0) throw Error(Exit::selection, s.file.string() + ": variable " + var.name + " has no water to tile");
  write_file(tmp / "subtrees" / "0" / "0" / "0" / "0.subtree", subtree_file(w.bits, w.available, w.total));

  const double exag = o.exaggeration;
  const json region = region_radians(g.west, g.south, g.east, g.north, g.bottom_m * exag, g.top_m * exag);
  // Geometric error of the root: the horizontal size of one of its voxels, in metres.
  const double root_error = radians(g.east - g.west) / g.tile[0] * s.earth_radius_m * std::cos(radians((g.south + g.north) / 2));
  write_file(tmp / "tileset.json", dump_json(voxel_tileset(g, schema, names, w, region, root_error)));
  // The proxy and the seabed, each a one-tile tileset in the same frame (refine ADD).
  const json surface_region = region_radians(s.data.west, s.data.south, s.data.east_unwrapped(), s.data.north,
                                             std::min(-s.depth_max(), s.dem ? s.dem->min : 0.0) * exag,
                                             std::max(0.0, s.dem ? s.dem->max : 0.0) * exag);
  // Their tileset's geometric error is the region's width: CesiumJS skips a whole tileset whose
  // error projects to fewer pixels than its screen-space error, and these have one tile only.
  const double surface_error = radians(s.data.width()) * s.earth_radius_m;
  json proxy = nullptr, seabed = nullptr;
  if (s.proxy) proxy = write_surface(*s.proxy, "proxy", "proxy volume", GlbPlacement{}, o, tmp, surface_region, surface_error);
  if (s.dem) {
    const Mesh m = seabed_mesh(s);
    GlbPlacement look;
    look.normals = true;
    // glTF's COLOR_0 is linear; surface.frag's ramp is in display (sRGB) values.
    auto linear = [](float c) { return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4)); };
    for (double depth : m.depth) {
      const auto c = terrain_colour(-depth);
      look.colours.push_back({linear(c[0]), linear(c[1]), linear(c[2])});
    }
    if (m.triangles() > 0) seabed = write_surface(m, "seabed", "seabed and land", look, o, tmp, surface_region, surface_error);
  }
  const json doc = tiles_descriptor(s, var, ro, o, g, names, w, proxy, seabed);
  validate_document(doc, (folder.target() / "ocast-tiles.json").string(), "ocast-tiles");
  write_file(tmp / "ocast-tiles.json", dump_json(doc));
  folder.commit();
}

}  // namespace ocast::render
