// SPDX-License-Identifier: MIT
// ocast-test-proxy PROXY.ply.json LAND [PACK.png.json]: checks an ocast-proxy mesh with tools
// other than the ones that built it. CGAL's Surface_mesh and Polygon_mesh_processing: every edge
// shared by exactly two faces in opposite directions, closed, outward, volume as reported. GEOS
// (through OGR) on the source land: no top-triangle centroid on land farther than the tolerance
// from the coast; without a pack, the footprint area within 1% of (region - land) on the sphere.
// With a pack: every valid top-layer cell centre in the sea, at depth 0 and at its deepest valid
// layer (without a DEM, a metre above the layer below it, where its water ends), lies inside the
// mesh (CGAL Side_of_triangle_mesh). It reads the PLY and the pack's
// PNG itself, not through ocast_format, so that a bug in those readers cannot hide here.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <OpenImageIO/imageio.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

using json = nlohmann::json;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
constexpr double kDeg = 3.14159265358979323846 / 180;

struct Ply {
  std::vector<double> v;  // lon, lat, depth
  std::vector<std::array<std::uint32_t, 3>> f;
  std::vector<std::uint8_t> part;
};

static Ply read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t nv = 0, nf = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string a, b;
    s >> a >> b;
    if (a == "element" && b == "vertex") s >> nv;
    if (a == "element" && b == "face") s >> nf;
  }
  Ply p;
  p.v.resize(nv * 3);
  in.read(reinterpret_cast<char*>(p.v.data()), static_cast<std::streamsize>(nv * 3 * sizeof(double)));
  for (std::size_t i = 0; i < nf; ++i) {
    unsigned char n, part;
    std::array<std::uint32_t, 3> t;
    in.read(reinterpret_cast<char*>(&n), 1);
    in.read(reinterpret_cast<char*>(t.data()), 12);
    in.read(reinterpret_cast<char*>(&part), 1);
    p.f.push_back(t);
    p.part.push_back(part);
  }
  if (!in) {
    std::fprintf(stderr, "%s: truncated PLY\n", path.c_str());
    std::exit(2);
  }
  return p;
}

static double ring_area(const OGRLinearRing* r, double R) {  // lon/lat straight edges, on the sphere
  double s = 0;
  for (int k = 0; k + 1 < r->getNumPoints(); ++k) {
    double l1 = r->getX(k) * kDeg, p1 = r->getY(k) * kDeg, l2 = r->getX(k + 1) * kDeg, p2 = r->getY(k + 1) * kDeg;
    s += std::fabs(p2 - p1) < 1e-12 ? (l2 - l1) * std::sin(p1) : (l2 - l1) / (p2 - p1) * (std::cos(p1) - std::cos(p2));
  }
  return std::fabs(s) * R * R;
}

static double geometry_area(const OGRGeometry* g, double R) {
  auto t = wkbFlatten(g->getGeometryType());
  if (t == wkbPolygon) {
    const OGRPolygon* p = g->toPolygon();
    double a = ring_area(p->getExteriorRing(), R);
    for (int i = 0; i < p->getNumInteriorRings(); ++i) a -= ring_area(p->getInteriorRing(i), R);
    return a;
  }
  double a = 0;
  if (t == wkbMultiPolygon || t == wkbGeometryCollection)
    for (const OGRGeometry* c : *g->toGeometryCollection()) a += geometry_area(c, R);
  return a;
}

// The proxy under test: its descriptor, its PLY, and the frame its vertices are checked in.
struct Proxy {
  json d;
  Ply ply;
  double R = 0, W = 0, S = 0, E = 0, N = 0;
  K::Vector_3 origin;
  K::Point_3 ecef(double lon, double lat, double depth) const {
    double r = R - depth;
    return K::Point_3(r * std::cos(lat * kDeg) * std::cos(lon * kDeg) - origin.x(),
                      r * std::cos(lat * kDeg) * std::sin(lon * kDeg) - origin.y(), r * std::sin(lat * kDeg) - origin.z());
  }
};

Proxy load_proxy(const std::string& desc_path) {
  Proxy p;
  p.d = json::parse(std::ifstream(desc_path));
  const auto dir = std::filesystem::path(desc_path).parent_path();
  p.ply = read_ply((dir / p.d["mesh"]["path"].get<std::string>()).string());
  p.R = p.d["earth_radius_m"];
  p.W = p.d["region"]["west"];
  p.S = p.d["region"]["south"];
  p.N = p.d["region"]["north"];
  p.E = p.d["region"]["east"];
  if (p.E <= p.W) p.E += 360;
  const double olon = 0.5 * (p.W + p.E) * kDeg, olat = 0.5 * (p.S + p.N) * kDeg;
  p.origin = K::Vector_3(p.R * std::cos(olat) * std::cos(olon), p.R * std::cos(olat) * std::sin(olon), p.R * std::sin(olat));
  return p;
}

int failures = 0;
void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  failures += !ok;
}

// Topology from the raw indices (each directed edge once, its reverse once), then CGAL's
// closed, outward, volume checks. Returns the Surface_mesh for the inside tests.
Mesh check_mesh(const Proxy& p) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : p.ply.f)
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  std::size_t bad_edges = 0;
  for (auto& [e, n] : directed)
    if (n != 1 || directed.count({e.second, e.first}) == 0 || directed[{e.second, e.first}] != 1) ++bad_edges;
  check(bad_edges == 0, std::to_string(directed.size() / 2) + " edges, each shared by exactly two faces in opposite directions (" +
                            std::to_string(bad_edges) + " bad)");
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vi;
  const auto& v = p.ply.v;
  for (std::size_t i = 0; i < v.size() / 3; ++i) vi.push_back(mesh.add_vertex(p.ecef(v[3 * i], v[3 * i + 1], v[3 * i + 2])));
  std::size_t rejected = 0;
  for (const auto& t : p.ply.f) rejected += mesh.add_face(vi[t[0]], vi[t[1]], vi[t[2]]) == Mesh::null_face();
  check(rejected == 0 && CGAL::is_closed(mesh), "closed 2-manifold Surface_mesh (" + std::to_string(mesh.number_of_faces()) + " faces)");
  const double vol = PMP::volume(mesh);
  check(PMP::is_outward_oriented(mesh) && vol > 0, "outward oriented");
  check(std::fabs(vol - p.d["volume_m3"].get<double>()) <= 1e-6 * vol, "volume " + std::to_string(vol) + " m3 as reported");
  return mesh;
}

// Edges run the short way round: a ring with an edge longer than 180 degrees of longitude
// (TopoJSON's stitched crossings of 180) gets each vertex's longitude nearest its predecessor's.
// (The test regions have no ring round a pole, which would not close this way.)
void short_way_round(OGRPolygon& p) {
  for (int r = -1; r < p.getNumInteriorRings(); ++r) {
    OGRLinearRing* lr = r < 0 ? p.getExteriorRing() : p.getInteriorRing(r);
    for (int k = 1; k < lr->getNumPoints(); ++k)
      lr->setPoint(k, lr->getX(k) - 360 * std::round((lr->getX(k) - lr->getX(k - 1)) / 360), lr->getY(k));
  }
}

// Adds polygon p of the source, shifted by whole turns into the region, repaired and clipped.
void add_clipped(const OGRGeometry* p, const OGRPolygon& region, const Proxy& px, OGRMultiPolygon& parts) {
  for (double shift : {-360.0, 0.0, 360.0}) {
    std::unique_ptr<OGRGeometry> q(p->clone());
    short_way_round(*q->toPolygon());
    OGREnvelope env;
    q->getEnvelope(&env);
    if (env.MaxX + shift < px.W || env.MinX + shift > px.E || env.MaxY < px.S || env.MinY > px.N) continue;
    if (shift != 0) {
      OGRPolygon* qp = q->toPolygon();
      for (int r = -1; r < qp->getNumInteriorRings(); ++r) {
        OGRLinearRing* lr = r < 0 ? qp->getExteriorRing() : qp->getInteriorRing(r);
        for (int k = 0; k < lr->getNumPoints(); ++k) lr->setPoint(k, lr->getX(k) + shift, lr->getY(k));
      }
    }
    if (!q->IsValid()) q.reset(q->MakeValid());
    std::unique_ptr<OGRGeometry> c(q->Intersection(&region));
    if (!c || c->IsEmpty()) continue;
    if (wkbFlatten(c->getGeometryType()) == wkbPolygon) parts.addGeometry(c.get());
    else if (wkbFlatten(c->getGeometryType()) == wkbMultiPolygon || wkbFlatten(c->getGeometryType()) == wkbGeometryCollection)
      for (const OGRGeometry* x : *c->toGeometryCollection())
        if (wkbFlatten(x->getGeometryType()) == wkbPolygon) parts.addGeometry(x);
  }
}

// Land, independently: every polygon of the source, repaired and clipped by GEOS, and united.
struct Land {
  OGRPolygon region;
  std::unique_ptr<OGRGeometry> land, coast;
  OGRPreparedGeometryH prepared = nullptr;
  bool on(double lon, double lat) const {
    OGRPoint p(lon, lat);
    return !land->IsEmpty() && OGRPreparedGeometryContains(prepared, OGRGeometry::ToHandle(&p));
  }
  ~Land() { if (prepared) OGRDestroyPreparedGeometry(prepared); }
};

std::unique_ptr<Land> load_land(const char* file, const Proxy& px) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(file, GDAL_OF_VECTOR));
  if (!ds) return nullptr;
  auto L = std::make_unique<Land>();
  OGRLinearRing ring;
  for (auto [x, y] : std::vector<std::pair<double, double>>{{px.W, px.S}, {px.E, px.S}, {px.E, px.N}, {px.W, px.N}, {px.W, px.S}})
    ring.addPoint(x, y);
  L->region.addRing(&ring);
  OGRMultiPolygon parts;
  for (OGRLayer* layer : ds->GetLayers())
    for (auto& feature : *layer) {
      const OGRGeometry* g = feature->GetGeometryRef();
      if (!g) continue;
      if (wkbFlatten(g->getGeometryType()) == wkbPolygon) add_clipped(g, L->region, px, parts);
      else if (wkbFlatten(g->getGeometryType()) == wkbMultiPolygon)
        for (const OGRGeometry* c : *g->toMultiPolygon()) add_clipped(c, L->region, px, parts);
    }
  L->land.reset(parts.IsEmpty() ? new OGRMultiPolygon() : parts.UnionCascaded());
  L->prepared = OGRCreatePreparedGeometry(OGRGeometry::ToHandle(L->land.get()));
  if (!L->land->IsEmpty()) L->coast.reset(L->land->Boundary());
  return L;
}

// No top-triangle centroid on land farther than the tolerance plus the coast's simplification
// and its margin (the descriptor's land.simplify_deg and coast_margin_deg) from the coast.
void check_top_on_land(const Proxy& p, const Land& land) {
  const double simplify = p.d["land"].value("simplify_deg", 0.0) + p.d["land"].value("coast_margin_deg", 0.0);
  const double tol_deg = p.d["tolerance_m"]["requested"].get<double>() / (p.R * kDeg) + simplify;
  std::size_t top = 0, inland = 0;
  double worst = 0;
  for (std::size_t i = 0; i < p.ply.f.size(); ++i) {
    if (p.ply.part[i] != 0) continue;
    ++top;
    double lon = 0, lat = 0;
    for (auto v : p.ply.f[i]) {
      lon += p.ply.v[3 * v] / 3;
      lat += p.ply.v[3 * v + 1] / 3;
    }
    if (!land.on(lon, lat)) continue;
    OGRPoint pt(lon, lat);
    double dist = pt.Distance(land.coast.get());
    worst = std::max(worst, dist);
    inland += dist > tol_deg;
  }
  check(inland == 0, std::to_string(top) + " top centroids: " + std::to_string(inland) +
                         " on land farther than the tolerance + simplification + margin (" + std::to_string(tol_deg) +
                         " deg) from the coast (farthest on land: " + std::to_string(worst / tol_deg) + " of that)");
}

// Every valid top-layer cell centre in the sea, at 0 m and at its deepest valid layer, inside the
// mesh; without a DEM at the bottom of its water instead: the renderer and ocast-reference carry
// a valid layer's water down to the empty layer below it (a proxy cut at the deepest valid layer
// lost that interval: Levitus over the North Atlantic without a DEM, 44.94 dB against 66.03).
void check_pack_inside(const Proxy& p, const Land& land, const Mesh& mesh, const char* pack_file) {
  json pk = json::parse(std::ifstream(pack_file));
  auto in = OIIO::ImageInput::open((std::filesystem::path(pack_file).parent_path() / pk["texture"]["path"].get<std::string>()).string());
  const int w = in->spec().width, h = in->spec().height;
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * h * 4);
  in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data());
  const std::size_t nx = pk["grid"]["lon"]["count"], ny = pk["grid"]["lat"]["count"], cols = pk["texture"]["columns"];
  const double lon0 = pk["grid"]["lon"]["first"], dlon = pk["grid"]["lon"]["step"];
  const double lat0 = pk["grid"]["lat"]["first"], dlat = pk["grid"]["lat"]["step"];
  auto depths = pk["grid"]["depths_m"].get<std::vector<double>>();
  const double dmax = p.d["depth_max_m"];
  const bool seabed = p.d["sources"].contains("dem");
  CGAL::Side_of_triangle_mesh<Mesh, K> inside(mesh);
  std::size_t tested = 0, outside = 0, skipped_land = 0;
  double shift = std::remainder(lon0 - p.W, 360.0) + p.W - lon0;
  if (lon0 + shift < p.W - 1e-9) shift += 360;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      long last = -1;  // the deepest valid layer
      for (std::size_t k = 0; k < depths.size() && depths[k] <= dmax + 1e-9; ++k) {
        std::size_t x = (k % cols) * nx + i, y = (k / cols) * ny + j;
        if (px[(y * static_cast<std::size_t>(w) + x) * 4 + 3] == 255) last = static_cast<long>(k);
        else if (k == 0) break;
      }
      if (last < 0) continue;
      const std::size_t kd = static_cast<std::size_t>(last);
      const double deepest = seabed || kd + 1 == depths.size() ? depths[kd] : std::min(depths[kd + 1] - 1.0, dmax);
      const double lon = lon0 + shift + static_cast<double>(i) * dlon, lat = lat0 + static_cast<double>(j) * dlat;
      if (land.on(lon, lat)) {
        ++skipped_land;
        continue;
      }
      for (double z : {0.0, deepest}) {
        ++tested;
        if (inside(p.ecef(lon, lat, z)) != CGAL::ON_UNBOUNDED_SIDE) continue;
        if (++outside <= 5) std::printf("  outside: lon %.4f lat %.4f depth %g m\n", lon, lat, z);
      }
    }
  check(outside == 0 && tested > 0, std::to_string(tested) + " data points (valid cells in the sea, at 0 m and at their deepest layer" +
                                        (seabed ? "" : "'s water") + "): " +
                                        std::to_string(outside) + " outside the mesh (" + std::to_string(skipped_land) +
                                        " valid cells on land skipped)");
}

// Without a pack: the footprint area within 1% of (region - land) on the sphere.
void check_footprint_area(const Proxy& p, const Land& land) {
  std::unique_ptr<OGRGeometry> sea(land.land->IsEmpty() ? land.region.clone() : land.region.Difference(land.land.get()));
  const double ours = p.d["footprint_area_km2"], theirs = geometry_area(sea.get(), p.R) / 1e6;
  check(std::fabs(ours - theirs) <= 0.01 * theirs,
        "footprint " + std::to_string(ours) + " km2 vs GEOS region - land on the sphere " + std::to_string(theirs) + " km2 (" +
            std::to_string(100 * (ours - theirs) / theirs) + "%)");
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: ocast-test-proxy PROXY.ply.json LAND [PACK.png.json]\n");
    return 2;
  }
  const Proxy p = load_proxy(argv[1]);
  const Mesh mesh = check_mesh(p);
  const auto land = load_land(argv[2], p);
  if (!land) return 2;
  check_top_on_land(p, *land);
  if (argc > 3) check_pack_inside(p, *land, mesh, argv[3]);
  else check_footprint_area(p, *land);
  return failures ? 1 : 0;
}
