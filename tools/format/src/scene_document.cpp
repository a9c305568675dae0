// SPDX-License-Identifier: MIT
// The scene manifest's writer: scene_document assembles and checks ocast-manifest's descriptors.
#include <cmath>
#include <cstring>
#include <fstream>

#include "ocast/error.hpp"
#include "ocast/scene.hpp"

namespace ocast {
namespace fs = std::filesystem;

namespace {

bool close(double a, double b, double tol) { return std::fabs(a - b) <= tol; }

std::string axis_str(const json& a) {
  return std::to_string(a["count"].get<std::size_t>()) + " cells from " + std::to_string(a["first"].get<double>()) +
         " step " + std::to_string(a["step"].get<double>());
}

bool same_axis(const json& a, const json& b) {
  double step = std::fabs(a["step"].get<double>());
  return a["count"] == b["count"] && close(a["step"], b["step"], 1e-9 * step + 1e-12) &&
         close(std::remainder(a["first"].get<double>() - b["first"].get<double>(), 360.0), 0, 1e-6 * step + 1e-9);
}

bool same_depths(const json& a, const json& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!close(a[k], b[k], 1e-6)) return false;
  return true;
}

std::string depth_str(const json& d) {
  return std::to_string(d.size()) + " layers (" + std::to_string(d.front().get<double>()) + ".." +
         std::to_string(d.back().get<double>()) + " m)";
}

// The width and height a PNG's header (IHDR) gives; Error(input) when the file is no PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const fs::path& data, const std::string& desc_file) {
  std::ifstream in(data, std::ios::binary);
  unsigned char h[24] = {0};
  in.read(reinterpret_cast<char*>(h), 24);
  auto be32 = [&](int at) { return (std::uint32_t{h[at]} << 24) | (std::uint32_t{h[at + 1]} << 16) | (std::uint32_t{h[at + 2]} << 8) | h[at + 3]; };
  if (!in || std::memcmp(h, "\x89PNG\r\n\x1a\n", 8) != 0)
    throw Error(Exit::input, desc_file + ": texture.path: " + data.string() + " is not a PNG file");
  return {be32(16), be32(20)};
}

// Checks the data file a descriptor names (texture or mesh) exists and matches its hash, and
// rewrites its path relative to the manifest's folder.
void relink(json& texture, const std::string& desc_file, const fs::path& manifest_dir, const FileHasher& sha256) {
  fs::path data = fs::path(desc_file).parent_path() / texture["path"].get<std::string>();
  const std::string key = texture.contains("format") ? "mesh" : "texture";
  if (!fs::exists(data)) throw Error(Exit::input, desc_file + ": " + key + ".path: " + data.string() + " does not exist");
  if (key == "texture") {  // the PNG's own header must agree with the descriptor's size
    const auto [w, hgt] = png_size(data, desc_file);
    if (w != texture["width"].get<std::uint32_t>() || hgt != texture["height"].get<std::uint32_t>())
      throw Error(Exit::descriptor, desc_file + ": texture.width: the PNG is " + std::to_string(w) + " x " +
                                        std::to_string(hgt) + ", the descriptor says " +
                                        std::to_string(texture["width"].get<std::uint32_t>()) + " x " +
                                        std::to_string(texture["height"].get<std::uint32_t>()));
  }
  if (sha256(data) != texture["sha256"])
    throw Error(Exit::descriptor, desc_file + ": " + key + ".sha256: " + data.string() +
                                      " does not match its descriptor (file changed since it was written?)");
  texture["path"] = relative_path(data, manifest_dir);
}

struct Sorted {
  std::vector<DescriptorFile> packs, stats, depthids, dems, proxies;
};

Sorted sort_by_kind(std::vector<DescriptorFile> descriptors) {
  Sorted s;
  for (DescriptorFile& d : descriptors) {
    const std::string kind = d.doc["kind"];
    if (kind == "ocast-pack") s.packs.push_back(std::move(d));
    else if (kind == "ocast-stats") s.stats.push_back(std::move(d));
    else if (kind == "ocast-depthid") s.depthids.push_back(std::move(d));
    else if (kind == "ocast-dem") s.dems.push_back(std::move(d));
    else if (kind == "ocast-proxy") s.proxies.push_back(std::move(d));
    else throw Error(Exit::descriptor, d.file + ": kind: '" + kind + "' cannot be part of a scene");
  }
  if (s.packs.empty()) throw Error(Exit::descriptor, "no ocast-pack descriptor given: a scene needs at least one variable");
  if (s.depthids.size() != 1)
    throw Error(Exit::descriptor, "a scene needs exactly one ocast-depthid descriptor (" +
                                      std::to_string(s.depthids.size()) + " given)");
  if (s.dems.size() > 1) throw Error(Exit::descriptor, "at most one ocast-dem descriptor (" + std::to_string(s.dems.size()) + " given)");
  if (s.proxies.size() > 1)
    throw Error(Exit::descriptor, "at most one ocast-proxy descriptor (" + std::to_string(s.proxies.size()) + " given)");
  return s;
}

// Every pack and the depth-id texture share the first pack's grid and depths.
void check_grids(const Sorted& s) {
  const DescriptorFile& ref = s.packs.front();
  const json& grid = ref.doc["grid"];
  for (const DescriptorFile& p : s.packs) {
    for (const char* ax : {"lon", "lat"})
      if (!same_axis(p.doc["grid"][ax], grid[ax]))
        throw Error(Exit::descriptor, p.file + ": grid." + ax + ": " + axis_str(p.doc["grid"][ax]) + " disagrees with " +
                                          ref.file + " (" + axis_str(grid[ax]) + ")");
    if (!same_depths(p.doc["grid"]["depths_m"], grid["depths_m"]))
      throw Error(Exit::descriptor, p.file + ": grid.depths_m: " + depth_str(p.doc["grid"]["depths_m"]) +
                                        " disagree with " + ref.file + " (" + depth_str(grid["depths_m"]) + ")");
  }
  const DescriptorFile& did = s.depthids.front();
  if (!same_depths(did.doc["depths_m"], grid["depths_m"]))
    throw Error(Exit::descriptor, did.file + ": depths_m: " + depth_str(did.doc["depths_m"]) + " disagree with " +
                                      ref.file + " (" + depth_str(grid["depths_m"]) +
                                      "); give both tools the same --depth-max");
}

// The DEM must cover every data cell centre (to within half a DEM pixel).
void check_dem_coverage(const DescriptorFile& dem, const DescriptorFile& ref) {
  const json &grid = ref.doc["grid"], &dg = dem.doc["grid"];
  auto span = [](const json& g) {
    double f = g["first"], s = g["step"];
    double l = f + s * (g["count"].get<double>() - 1);
    return std::pair{std::min(f, l), std::max(f, l)};
  };
  for (const char* ax : {"lon", "lat"}) {
    const json &a = grid[ax], &b = dg[ax];
    auto [a0, a1] = span(a);
    auto [b0, b1] = span(b);
    double half = std::fabs(b["step"].get<double>()) / 2 + 1e-9;
    if (std::string(ax) == "lon") {
      double shift = std::remainder(b0 - a0, 360.0) - (b0 - a0);
      b0 += shift;
      b1 += shift;
    }
    if (a0 < b0 - half || a1 > b1 + half)
      throw Error(Exit::descriptor, dem.file + ": grid." + ax + ": DEM covers " + std::to_string(b0) + ".." +
                                        std::to_string(b1) + " but " + ref.file + " needs " + std::to_string(a0) + ".." +
                                        std::to_string(a1));
  }
}

// The proxy's region must hold every data cell centre (the first and last of each axis).
void check_proxy_region(const DescriptorFile& proxy, const DescriptorFile& ref) {
  const Region region = region_from_json(proxy.doc["region"]);
  const RegularAxis lon = axis_from_json(ref.doc["grid"]["lon"]), lat = axis_from_json(ref.doc["grid"]["lat"]);
  const bool lon_ok = region.width() >= 360 || (region.contains_lon(lon.first) && region.contains_lon(lon.last()) &&
                                               region.offset(lon.first) <= region.offset(lon.last()));
  if (!lon_ok || !region.contains_lat(lat.first) || !region.contains_lat(lat.last()))
    throw Error(Exit::descriptor, proxy.file + ": region: the proxy's region " + region.str() +
                                      " does not hold the data cells of " + ref.file);
}

// The steps of a pack's time axis as "index iso" text (empty without one), for comparing packs.
std::string steps_key(const json& pack) {
  std::string k;
  if (pack.contains("time"))
    for (const json& st : pack["time"]["steps"]) k += std::to_string(st["index"].get<std::size_t>()) + " " + st.value("iso", "") + ";";
  return k;
}

// Relinks a pack's atlas and, with a time axis, every step's atlas (the first is the texture itself).
void relink_pack(DescriptorFile& p, const fs::path& manifest_dir, const FileHasher& sha256) {
  if (p.doc.contains("time")) {
    json& steps = p.doc["time"]["steps"];
    for (std::size_t i = 0; i < steps.size(); ++i) {
      json tex = p.doc["texture"];
      tex["path"] = steps[i]["path"];
      tex["sha256"] = steps[i]["sha256"];
      relink(tex, p.file, manifest_dir, sha256);
      steps[i]["path"] = tex["path"];
    }
  }
  relink(p.doc["texture"], p.file, manifest_dir, sha256);
}

// The variables array: each pack with the statistics of the same variable from the same file.
json variables_json(Sorted& s, const fs::path& manifest_dir, const FileHasher& sha256) {
  json variables = json::array();
  const std::string steps = steps_key(s.packs.front().doc);
  for (DescriptorFile& p : s.packs) {
    if (steps_key(p.doc) != steps)
      throw Error(Exit::descriptor, p.file + ": time.steps: the packed time steps differ from " + s.packs.front().file +
                                        "'s; pack every variable with the same --time");
    relink_pack(p, manifest_dir, sha256);
    json v = {{"pack", p.doc}};
    for (const DescriptorFile& st : s.stats) {
      if (st.doc["variable"]["name"] != p.doc["variable"]["name"]) continue;
      if (st.doc["source"]["sha256"] != p.doc["source"]["sha256"])
        throw Error(Exit::descriptor, st.file + ": source.sha256: statistics come from another file than " + p.file);
      v["stats"] = st.doc;
    }
    for (const json& other : variables)
      if (other["pack"]["variable"]["name"] == p.doc["variable"]["name"])
        throw Error(Exit::descriptor, p.file + ": variable.name: '" + p.doc["variable"]["name"].get<std::string>() +
                                          "' appears twice in the scene");
    variables.push_back(v);
  }
  for (const DescriptorFile& st : s.stats) {
    bool used = false;
    for (const json& v : variables) used = used || v["pack"]["variable"]["name"] == st.doc["variable"]["name"];
    if (!used)
      throw Error(Exit::descriptor, st.file + ": variable.name: no packed variable '" +
                                        st.doc["variable"]["name"].get<std::string>() + "' in the scene");
  }
  return variables;
}

// A descriptor with its data file relinked; `key` is the data file's object (texture or mesh).
json relinked(DescriptorFile d, const char* key, const fs::path& manifest_dir, const FileHasher& sha256) {
  relink(d.doc[key], d.file, manifest_dir, sha256);
  return d.doc;
}

}  // namespace

json scene_document(std::vector<DescriptorFile> descriptors, const fs::path& manifest_dir, const FileHasher& sha256) {
  Sorted s = sort_by_kind(std::move(descriptors));
  check_grids(s);
  if (!s.dems.empty()) check_dem_coverage(s.dems.front(), s.packs.front());
  const json region = s.packs.front().doc["region"], grid = s.packs.front().doc["grid"];
  json scene = document_head("ocast-scene", "ocast-manifest");
  scene["region"] = region;
  scene["grid"] = grid;
  scene["variables"] = variables_json(s, manifest_dir, sha256);
  scene["depthid"] = relinked(s.depthids.front(), "texture", manifest_dir, sha256);
  if (!s.dems.empty()) scene["dem"] = relinked(s.dems.front(), "texture", manifest_dir, sha256);
  if (!s.proxies.empty()) {
    const DescriptorFile& proxy = s.proxies.front();
    if (proxy.doc["mesh"]["format"] != "ply-binary-little-endian")
      throw Error(Exit::descriptor, proxy.file + ": mesh.format: " + proxy.doc["mesh"]["format"].get<std::string>() +
                                        " is for other viewers; a scene takes the PLY proxy (ocast-proxy --out NAME.ply)");
    check_proxy_region(s.proxies.front(), s.packs.front());
    scene["proxy"] = relinked(s.proxies.front(), "mesh", manifest_dir, sha256);
  }
  return scene;
}

}  // namespace ocast
