// SPDX-License-Identifier: MIT
// libFuzzer target: random and perturbed land polygons through the whole proxy (OGR reading,
// GEOS repair and clipping, CGAL's exact Boolean operations, snap rounding, meshing). Bytes are
// read as rings: pairs of signed bytes are vertices on a 1/8 degree lattice around the region
// 0,0,10,10 (some outside it, some repeated, some collinear), a 0x80 byte starts a new ring, and
// the rings become one GeoJSON MultiPolygon (each ring closed) or, when the first byte is odd,
// LineStrings left as written. The proxy must write a mesh or refuse with an ocast::Error other
// than internal; a crash, a hang, a sanitizer report or any other exception is a finding.
#include <unistd.h>

#include <cstdint>
#include <exception>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_expect.hpp"
#include "ocast/error.hpp"
#include "ocast/proxy.hpp"

// At most this many points a ring: GEOS 3.11's MakeValid is superlinear in a ring's
// self-crossings (146 s for one ring of 1,488 random lattice points crossing itself everywhere),
// a limit of GEOS that the harness does not rediscover on every run (README, "The proxy volume").
constexpr std::size_t kMaxRingPoints = 128;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 4096) return 0;
  const std::string dir = "/tmp/ocast-fuzz-proxy-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const bool lines = data[0] & 1;
  std::vector<std::vector<std::pair<double, double>>> rings(1);
  for (std::size_t i = 1; i + 1 < size; i += 2) {
    if (data[i] == 0x80) {
      rings.emplace_back();
      --i;
      continue;
    }
    if (rings.back().size() < kMaxRingPoints)
      rings.back().emplace_back(5.0 + static_cast<std::int8_t>(data[i]) / 8.0, 5.0 + static_cast<std::int8_t>(data[i + 1]) / 8.0);
  }
  std::ostringstream g;
  g.precision(17);
  g << "{\"type\":\"FeatureCollection\",\"features\":[";
  bool first = true;
  for (const auto& ring : rings) {
    if (ring.size() < 2) continue;
    g << (first ? "" : ",") << "{\"type\":\"Feature\",\"properties\":{},\"geometry\":{\"type\":\"" << (lines ? "LineString" : "Polygon")
      << "\",\"coordinates\":" << (lines ? "[" : "[[");
    for (std::size_t k = 0; k < ring.size(); ++k) g << (k ? "," : "") << "[" << ring[k].first << "," << ring[k].second << "]";
    if (!lines) g << ",[" << ring[0].first << "," << ring[0].second << "]";
    g << (lines ? "]" : "]]") << "}}";
    first = false;
  }
  g << "]}";
  std::ofstream(dir + "/land.geojson", std::ios::trunc) << g.str();
  ocast::ProxyOptions o;
  o.land = dir + "/land.geojson";
  o.out = dir + "/proxy.ply";
  o.region = ocast::Region::parse("0,0,10,10");
  o.depth_max = 100;
  o.tolerance = 2000;  // metres: a few hundred triangles, fast runs
  o.memory_limit = std::size_t{512} << 20;
  expect_success_or_refusal([&] { (void)ocast::run_proxy(o); }, true);
  return 0;
}
