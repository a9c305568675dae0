// SPDX-License-Identifier: MIT
// ocast-manifest: the scene manifest the renderer reads, assembled from descriptors.
#include <cmath>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <iostream>

#include "ocast/error.hpp"
#include "ocast/tools.hpp"

namespace fs = std::filesystem;

namespace ocast {
namespace {

struct Doc {
  std::string file;
  json doc;
};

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

// Checks the data file a descriptor names (texture or mesh) exists and matches its hash, and
// rewrites its path relative to the manifest's folder.
void relink(json& texture, const std::string& desc_file, const fs::path& manifest_dir) {
  fs::path data = fs::path(desc_file).parent_path() / texture["path"].get<std::string>();
  const std::string key = texture.contains("format") ? "mesh" : "texture";
  if (!fs::exists(data)) throw Error(Exit::input, desc_file + ": " + key + ".path: " + data.string() + " does not exist");
  if (key == "texture") {  // the PNG's own header (IHDR) must agree with the descriptor's size
    std::ifstream in(data, std::ios::binary);
    unsigned char h[24] = {0};
    in.read(reinterpret_cast<char*>(h), 24);
    auto be32 = [&](int at) { return (std::uint32_t{h[at]} << 24) | (std::uint32_t{h[at + 1]} << 16) | (std::uint32_t{h[at + 2]} << 8) | h[at + 3]; };
    if (!in || std::memcmp(h, "\x89PNG\r\n\x1a\n", 8) != 0)
      throw Error(Exit::input, desc_file + ": texture.path: " + data.string() + " is not a PNG file");
    const std::uint32_t w = be32(16), hgt = be32(20);
    if (w != texture["width"].get<std::uint32_t>() || hgt != texture["height"].get<std::uint32_t>())
      throw Error(Exit::descriptor, desc_file + ": texture.width: the PNG is " + std::to_string(w) + " x " +
                                        std::to_string(hgt) + ", the descriptor says " +
                                        std::to_string(texture["width"].get<std::uint32_t>()) + " x " +
                                        std::to_string(texture["height"].get<std::uint32_t>()));
  }
  std::string hash = sha256_file(data.string());
  if (hash != texture["sha256"])
    throw Error(Exit::descriptor, desc_file + ": " + key + ".sha256: " + data.string() +
                                      " does not match its descriptor (file changed since it was written?)");
  texture["path"] = relative_path(data, manifest_dir);
}

}  // namespace

json run_manifest(const ManifestOptions& o) {
  std::vector<Doc> packs, stats, depthids, dems, proxies;
  for (const std::string& f : o.descriptors) {
    json d = read_json_file(f);
    validate_document(d, f);
    const std::string kind = d["kind"];
    if (kind == "ocast-pack") packs.push_back({f, d});
    else if (kind == "ocast-stats") stats.push_back({f, d});
    else if (kind == "ocast-depthid") depthids.push_back({f, d});
    else if (kind == "ocast-dem") dems.push_back({f, d});
    else if (kind == "ocast-proxy") proxies.push_back({f, d});
    else throw Error(Exit::descriptor, f + ": kind: '" + kind + "' cannot be part of a scene");
  }
  if (packs.empty()) throw Error(Exit::descriptor, "no ocast-pack descriptor given: a scene needs at least one variable");
  if (depthids.size() != 1)
    throw Error(Exit::descriptor, "a scene needs exactly one ocast-depthid descriptor (" +
                                      std::to_string(depthids.size()) + " given)");
  if (dems.size() > 1) throw Error(Exit::descriptor, "at most one ocast-dem descriptor (" + std::to_string(dems.size()) + " given)");
  if (proxies.size() > 1)
    throw Error(Exit::descriptor, "at most one ocast-proxy descriptor (" + std::to_string(proxies.size()) + " given)");

  const Doc& ref = packs.front();
  const json& grid = ref.doc["grid"];
  for (const Doc& p : packs) {
    for (const char* ax : {"lon", "lat"})
      if (!same_axis(p.doc["grid"][ax], grid[ax]))
        throw Error(Exit::descriptor, p.file + ": grid." + ax + ": " + axis_str(p.doc["grid"][ax]) + " disagrees with " +
                                          ref.file + " (" + axis_str(grid[ax]) + ")");
    if (!same_depths(p.doc["grid"]["depths_m"], grid["depths_m"]))
      throw Error(Exit::descriptor, p.file + ": grid.depths_m: " + depth_str(p.doc["grid"]["depths_m"]) +
                                        " disagree with " + ref.file + " (" + depth_str(grid["depths_m"]) + ")");
  }
  const Doc& did = depthids.front();
  if (!same_depths(did.doc["depths_m"], grid["depths_m"]))
    throw Error(Exit::descriptor, did.file + ": depths_m: " + depth_str(did.doc["depths_m"]) + " disagree with " +
                                      ref.file + " (" + depth_str(grid["depths_m"]) +
                                      "); give both tools the same --depth-max");
  if (!dems.empty()) {
    // The DEM must cover every data cell centre (to within half a DEM pixel).
    const json& dg = dems.front().doc["grid"];
    for (const char* ax : {"lon", "lat"}) {
      const json &a = grid[ax], &b = dg[ax];
      auto span = [](const json& g) {
        double f = g["first"], s = g["step"];
        double l = f + s * (g["count"].get<double>() - 1);
        return std::pair{std::min(f, l), std::max(f, l)};
      };
      auto [a0, a1] = span(a);
      auto [b0, b1] = span(b);
      double half = std::fabs(b["step"].get<double>()) / 2 + 1e-9;
      if (std::string(ax) == "lon") {
        double shift = std::remainder(b0 - a0, 360.0) - (b0 - a0);
        b0 += shift;
        b1 += shift;
      }
      if (a0 < b0 - half || a1 > b1 + half)
        throw Error(Exit::descriptor, dems.front().file + ": grid." + ax + ": DEM covers " + std::to_string(b0) + ".." +
                                          std::to_string(b1) + " but " + ref.file + " needs " + std::to_string(a0) +
                                          ".." + std::to_string(a1));
    }
  }
  const fs::path mdir = fs::path(o.out).parent_path();
  json variables = json::array();
  for (Doc& p : packs) {
    relink(p.doc["texture"], p.file, mdir);
    json v = {{"pack", p.doc}};
    for (const Doc& s : stats) {
      if (s.doc["variable"]["name"] != p.doc["variable"]["name"]) continue;
      if (s.doc["source"]["sha256"] != p.doc["source"]["sha256"])
        throw Error(Exit::descriptor, s.file + ": source.sha256: statistics come from another file than " + p.file);
      v["stats"] = s.doc;
    }
    for (const json& other : variables)
      if (other["pack"]["variable"]["name"] == p.doc["variable"]["name"])
        throw Error(Exit::descriptor, p.file + ": variable.name: '" + p.doc["variable"]["name"].get<std::string>() +
                                          "' appears twice in the scene");
    variables.push_back(v);
  }
  for (const Doc& s : stats) {
    bool used = false;
    for (const json& v : variables) used = used || v["pack"]["variable"]["name"] == s.doc["variable"]["name"];
    if (!used)
      throw Error(Exit::descriptor, s.file + ": variable.name: no packed variable '" +
                                        s.doc["variable"]["name"].get<std::string>() + "' in the scene");
  }
  json scene = {
      {"kind", "ocast-scene"},
      {"format_version", kFormatVersion},
      {"tool", tool_json("ocast-manifest")},
      {"region", ref.doc["region"]},
      {"grid", grid},
      {"variables", variables},
  };
  json depthid = did.doc;
  relink(depthid["texture"], did.file, mdir);
  scene["depthid"] = depthid;
  if (!dems.empty()) {
    json dem = dems.front().doc;
    relink(dem["texture"], dems.front().file, mdir);
    scene["dem"] = dem;
  }
  if (!proxies.empty()) {
    json proxy = proxies.front().doc;
    // The proxy's region must hold every data cell centre (the first and last of each axis).
    const json& pr = proxy["region"];
    Region region{pr["west"], pr["south"], pr["east"], pr["north"]};
    auto last = [](const json& a) { return a["first"].get<double>() + a["step"].get<double>() * (a["count"].get<double>() - 1); };
    const json &lon = grid["lon"], &lat = grid["lat"];
    const bool lon_ok = region.width() >= 360 || (region.contains_lon(lon["first"]) && region.contains_lon(last(lon)) &&
                                                 region.offset(lon["first"]) <= region.offset(last(lon)));
    if (!lon_ok || !region.contains_lat(lat["first"]) || !region.contains_lat(last(lat)))
      throw Error(Exit::descriptor, proxies.front().file + ": region: the proxy's region " + region.str() +
                                        " does not hold the data cells of " + ref.file);
    relink(proxy["mesh"], proxies.front().file, mdir);
    scene["proxy"] = proxy;
  }
  validate_document(scene, o.out, "ocast-scene");
  AtomicFile out(o.out);
  out.write(dump_json(scene));
  out.commit();
  std::cerr << "ocast-manifest: wrote " << o.out << " (" << variables.size() << " variable(s)"
            << (dems.empty() ? ", no DEM" : ", DEM") << (proxies.empty() ? ", no proxy" : ", proxy") << ")\n";
  return scene;
}

}  // namespace ocast
