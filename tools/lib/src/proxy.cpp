// SPDX-License-Identifier: MIT
// ocast-proxy: the paper's coastline-clipped minimal proxy volume. The footprint (region minus
// land, intersected with the data's valid top layer) is computed with CGAL's exact Boolean set
// operations, triangulated by constrained Delaunay refinement until no top triangle departs from
// the sphere by more than the tolerance, and closed with a bottom that follows the seabed and
// walls along the footprint boundary.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_criteria_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/assertions.h>
#include <gdal_priv.h>
#include <geos_c.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <deque>
#include <map>
#include <memory>

#include "ocast/proxy.hpp"

#include "ocast/atlas.hpp"
#include "ocast/dem_texture.hpp"
#include "ocast/descriptor.hpp"
#include "ocast/earth.hpp"
#include "ocast/error.hpp"
#include "ocast/memory.hpp"
#include "ocast/proxy_mesh.hpp"

namespace ocast {
namespace {

constexpr double kDeg = kPi / 180.0;

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using EPolygon = CGAL::Polygon_2<EK>;
using EPolygonWithHoles = CGAL::Polygon_with_holes_2<EK>;
using EPolygonSet = CGAL::Polygon_set_2<EK>;

// The mesher's kernel: exact predicates, constructions in doubles (exact constructions made the
// mesher over a thousand times slower). Its input is snap-rounded first (snap_round).
using MK = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<MK>;
using Fb = CGAL::Delaunay_mesh_face_base_2<MK>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<MK, Tds, CGAL::Exact_predicates_tag>;
using MPoint = MK::Point_2;

// A mesh vertex in doubles (degrees).
struct IPoint {
  double lon, lat;
  double x() const { return lon; }
  double y() const { return lat; }
};
IPoint to_ipoint(const MPoint& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

// Unit vector of (lon, lat) in degrees.
struct V3 {
  double x, y, z;
};
V3 unit(double lon, double lat) {
  return {std::cos(lat * kDeg) * std::cos(lon * kDeg), std::cos(lat * kDeg) * std::sin(lon * kDeg), std::sin(lat * kDeg)};
}
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }

// How far the flat triangle through three sphere points (radius r) lies inside the sphere:
// r - sqrt(r^2 - rho^2), rho the radius of its smallest enclosing circle: the circumradius when
// the triangle is acute, else half its longest edge (the deepest point is then that edge's
// midpoint). The circumradius alone made triangles with two corners at the pole (one point on the
// sphere, two in lon/lat) bad for ever, and the mesher refined the Arctic without end.
double sagitta(const IPoint& a, const IPoint& b, const IPoint& c, double r) {
  V3 A = unit(a.x(), a.y()), B = unit(b.x(), b.y()), C = unit(c.x(), c.y());
  const double la = norm(sub(B, C)), lb = norm(sub(C, A)), lc = norm(sub(A, B));
  const double longest = std::max({la, lb, lc});
  double rho = longest / 2;
  if (2 * longest * longest < la * la + lb * lb + lc * lc) {  // acute: the circumcircle is the smallest
    const double area2 = norm(cross(sub(B, A), sub(C, A)));  // twice the area (unit sphere)
    rho = std::min(1.0, la * lb * lc / (2 * area2));
  }
  return r * (1 - std::sqrt(1 - std::min(1.0, rho * rho)));
}

// Mesh criteria: a face is bad while its sagitta bound exceeds the tolerance.
class SagittaCriteria : public CGAL::Delaunay_mesh_criteria_2<CDT> {
 public:
  using Base = CGAL::Delaunay_mesh_criteria_2<CDT>;
  struct Quality {
    double sine = 0, ratio = 0;  // ratio = sagitta / tolerance
    bool operator<(const Quality& q) const { return ratio > q.ratio; }
  };
  SagittaCriteria(double tolerance, double radius) : Base(0.0), tol_(tolerance), radius_(radius) {}
  class Is_bad {
   public:
    Is_bad(double tol, double radius) : tol_(tol), radius_(radius) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
      return q.ratio > 1 ? CGAL::Mesh_2::IMPERATIVELY_BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const CDT::Face_handle& f, Quality& q) const {
      q.ratio = sagitta(to_ipoint(f->vertex(0)->point()), to_ipoint(f->vertex(1)->point()), to_ipoint(f->vertex(2)->point()), radius_) / tol_;
      return operator()(q);
    }

   private:
    double tol_, radius_;
  };
  Is_bad is_bad_object() const { return Is_bad(tol_, radius_); }

 private:
  double tol_, radius_;
};

// The data file a descriptor names must be the one it was written with.
void check_hash(const json& d, const std::string& desc_file) {
  const std::string png = (std::filesystem::path(desc_file).parent_path() / d["texture"]["path"].get<std::string>()).string();
  if (sha256_file(png) != d["texture"]["sha256"])
    throw Error(Exit::descriptor, desc_file + ": texture.sha256: " + png + " does not match its descriptor");
}

json load_descriptor(const std::string& desc_file, const std::string& kind) {
  json d = read_json_file(desc_file);
  validate_document(d, desc_file, kind);
  check_hash(d, desc_file);
  return d;
}

// Longitude shift (a multiple of 360) that brings a grid's first column into the frame.
// The nearest: a DEM's first column may lie up to 1.5 pixels west of the region's west edge.
double frame_shift(double lon, const Region& r) { return 360.0 * std::round((r.west - lon) / 360.0); }

// Boundary loops (CCW around valid cells) of a binary mask, in corner coordinates with y north.
std::vector<std::vector<std::pair<long, long>>> trace_mask(const std::vector<bool>& valid, long nx, long ny) {
  auto at = [&](long i, long y) { return i >= 0 && i < nx && y >= 0 && y < ny && valid[static_cast<std::size_t>((ny - 1 - y) * nx + i)]; };
  std::multimap<std::pair<long, long>, std::pair<long, long>> next;  // edge start -> end
  for (long y = 0; y < ny; ++y)
    for (long i = 0; i < nx; ++i) {
      if (!at(i, y)) continue;
      if (!at(i, y - 1)) next.insert({{i, y}, {i + 1, y}});
      if (!at(i + 1, y)) next.insert({{i + 1, y}, {i + 1, y + 1}});
      if (!at(i, y + 1)) next.insert({{i + 1, y + 1}, {i, y + 1}});
      if (!at(i - 1, y)) next.insert({{i, y + 1}, {i, y}});
    }
  std::vector<std::vector<std::pair<long, long>>> loops;
  while (!next.empty()) {
    auto it = next.begin();
    std::vector<std::pair<long, long>> loop{it->first};
    auto prev = it->first, cur = it->second;
    next.erase(it);
    while (cur != loop.front()) {
      auto [b, e] = next.equal_range(cur);
      if (b == e) throw Error(Exit::internal, "mask boundary is not closed");
      auto pick = b;
      if (std::next(b) != e) {  // a corner shared by two diagonal cells: turn left
        long dx = cur.first - prev.first, dy = cur.second - prev.second;
        for (auto c = b; c != e; ++c) {
          long ex = c->second.first - cur.first, ey = c->second.second - cur.second;
          if (dx * ey - dy * ex > 0) pick = c;
        }
      }
      loop.push_back(cur);
      prev = cur;
      cur = pick->second;
      next.erase(pick);
    }
    std::vector<std::pair<long, long>> merged;  // drop collinear corners
    for (std::size_t k = 0; k < loop.size(); ++k) {
      auto p = loop[(k + loop.size() - 1) % loop.size()], q = loop[k], r = loop[(k + 1) % loop.size()];
      if ((q.first - p.first) * (r.second - q.second) - (q.second - p.second) * (r.first - q.first) != 0)
        merged.push_back(q);
    }
    loops.push_back(merged);
  }
  return loops;
}

EPolygon to_cgal_ring(const OGRLinearRing& ring, bool want_ccw, const std::string& what) {
  std::vector<EK::Point_2> pts;
  const int n = ring.getNumPoints();
  for (int k = 0; k < n; ++k) {
    EK::Point_2 p(ring.getX(k), ring.getY(k));
    if (pts.empty() || pts.back() != p) pts.push_back(p);
  }
  if (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  EPolygon poly(pts.begin(), pts.end());
  if (pts.size() < 3 || poly.area() == 0) return EPolygon();
  if (!poly.is_simple()) throw Error(Exit::geometry, what + ": ring is not simple after repair");
  if ((poly.orientation() == CGAL::COUNTERCLOCKWISE) != want_ccw) poly.reverse_orientation();
  return poly;
}

// Land polygons in the region's longitude frame, repaired, clipped to the region, joined.
struct Land {
  EPolygonSet set;
  std::vector<EPolygonWithHoles> pieces;  // joined at once: one aggregated sweep, not one per polygon
  std::vector<std::unique_ptr<OGRGeometry>> parts;  // the same pieces for GEOS (erode_land)
  std::size_t features = 0, polygons = 0, repaired = 0, usable = 0;
  std::size_t antimeridian_rings = 0;     // rings unwrapped across the antimeridian (unwrap_ring)
  std::vector<std::string> dropped;       // zero-area polygons near the region, by name
  std::size_t closed_lines = 0;           // closed LineStrings used as rings
  std::vector<std::string> open_lines;    // open LineStrings skipped, by name
  std::size_t edge_closed_lines = 0;      // open LineStrings closed along the region's edge
  std::size_t joined_lines = 0;           // open LineStrings joined end to start into longer ones
  bool land_right = false;                // open lines: land on their right (--land-side right)
  std::vector<std::pair<std::unique_ptr<OGRLineString>, std::string>> pending;  // open ones, to close
  double open_lines_area_deg2 = 0;        // the land they would bound in the region, closed
  double simplify = 0;                    // Douglas-Peucker tolerance (degrees), 0: none
  std::size_t vertices_in = 0, vertices_kept = 0;  // in the region, before and after simplifying
};

std::size_t ring_points(const OGRGeometry& g) {
  std::size_t n = 0;
  const auto t = wkbFlatten(g.getGeometryType());
  if (t == wkbPolygon)
    for (const OGRLinearRing* r : *g.toPolygon()) n += static_cast<std::size_t>(r->getNumPoints());
  else if (t == wkbMultiPolygon || t == wkbGeometryCollection)
    for (const OGRGeometry* c : *g.toGeometryCollection()) n += ring_points(*c);
  return n;
}

// The clipped land simplified to land.simplify degrees, topology kept; unchanged when GEOS cannot
// give a valid result.
std::unique_ptr<OGRGeometry> simplify(Land& land, std::unique_ptr<OGRGeometry> g) {
  land.vertices_in += ring_points(*g);
  if (land.simplify > 0) {
    std::unique_ptr<OGRGeometry> s(g->SimplifyPreserveTopology(land.simplify));
    if (s && !s->IsValid()) s.reset(s->MakeValid());
    if (s && s->IsValid()) g = std::move(s);
  }
  land.vertices_kept += ring_points(*g);
  return g;
}

// The geometry shifted by `shift` degrees of longitude.
std::unique_ptr<OGRGeometry> shifted(const OGRGeometry& g, double shift) {
  std::unique_ptr<OGRGeometry> c(g.clone());
  if (shift == 0) return c;
  OGRPolygon* p = c->toPolygon();
  for (int r = -1; r < p->getNumInteriorRings(); ++r) {
    OGRLinearRing* ring = r < 0 ? p->getExteriorRing() : p->getInteriorRing(r);
    for (int k = 0; k < ring->getNumPoints(); ++k) ring->setPoint(k, ring->getX(k) + shift, ring->getY(k));
  }
  return c;
}

// Lines and rings across the antimeridian. A line whose consecutive vertices lie more than 180
// degrees of longitude apart crosses it the short way (TopoJSON stitches Natural Earth's cuts at
// 180: world-atlas's Wrangel Island and Chukotka; GMT writes GSHHG at -180..180). Read as a plane
// polygon, that edge runs the long way round and the ring becomes a band of false land (or sea)
// round the whole globe at its latitudes. Such lines are unwrapped to continuous longitudes (the
// region's 360-degree shifts then place them); a ring that then goes once round a pole is closed
// along the pole. Edges along a pole (Antarctica's -180..180 at -90) are kept as they are.

// Whole turns of 360 degrees to add after vertex a so that the edge to vertex b runs the short way.
double turns_between(const OGRLineString& l, int a, int b) {
  const double d = l.getX(b) - l.getX(a);
  const bool pole_edge = std::fabs(l.getY(a)) == 90 && l.getY(a) == l.getY(b);
  return std::fabs(d) > 180 && !pole_edge ? -std::round(d / 360) : 0.0;
}

// Continuous longitudes along the line (each vertex its stored longitude plus whole turns, so a
// closed line stays exactly closed unless it goes round a pole). Returns whether it changed.
bool unwrap_line(OGRLineString& line) {
  const OGRLineString stored(line);
  double turns = 0;
  bool changed = false;
  for (int k = 1; k < stored.getNumPoints(); ++k) {
    const double t = turns_between(stored, k - 1, k);
    changed |= t != 0;
    turns += t;
    if (turns != 0) line.setPoint(k, stored.getX(k) + 360 * turns, stored.getY(k));
  }
  return changed;
}

// An unwrapped line whose ends meet (at most whole turns apart) closed as a ring: directly, or
// along the pole when it went once round it.
void close_unwrapped(OGRLinearRing& ring) {
  const int n = ring.getNumPoints();
  const double turns = std::round((ring.getX(n - 1) - ring.getX(0)) / 360);
  ring.setPoint(n - 1, ring.getX(0) + 360 * turns, ring.getY(0));
  if (turns != 0) {
    const double pole = ring.getY(0) > 0 ? 90 : -90;
    ring.addPoint(ring.getX(n - 1), pole);
    ring.addPoint(ring.getX(0), pole);
    ring.addPoint(ring.getX(0), ring.getY(0));
  }
}

// A closed ring unwrapped: its vertices from the first crossing on, closed as above.
bool unwrap_ring(OGRLinearRing& ring) {
  const int n = ring.getNumPoints();
  int first = 1;
  while (first < n && turns_between(ring, first - 1, first) == 0) ++first;
  if (n < 4 || first == n) return false;
  OGRLinearRing out;
  for (int k = 0; k < n; ++k) {  // the n - 1 distinct vertices, from the first crossing, and it again
    const int i = (first - 1 + k) % (n - 1) + 1;
    out.addPoint(ring.getX(i == n - 1 ? 0 : i), ring.getY(i == n - 1 ? 0 : i));
  }
  unwrap_line(out);
  close_unwrapped(out);
  ring = out;
  return true;
}

// Longitude shifts (-360, 0, 360) under which the envelope env meets the frame's.
std::vector<double> frame_shifts(const OGREnvelope& env, const OGRPolygon& frame) {
  OGREnvelope f;
  frame.getEnvelope(&f);
  std::vector<double> out;
  for (double shift : {-360.0, 0.0, 360.0})
    if (!(env.MaxX + shift < f.MinX || env.MinX + shift > f.MaxX || env.MaxY < f.MinY || env.MinY > f.MaxY)) out.push_back(shift);
  return out;
}

// The polygons of g (through multi-geometries and collections) as CGAL pieces of the land, and
// as GEOS parts for erode_land; returns how many.
std::size_t add_pieces(Land& land, const OGRGeometry& g, const std::string& what) {
  std::vector<const OGRPolygon*> polys;
  std::function<void(const OGRGeometry*)> collect = [&](const OGRGeometry* x) {
    auto t = wkbFlatten(x->getGeometryType());
    if (t == wkbPolygon) polys.push_back(x->toPolygon());
    else if (t == wkbMultiPolygon || t == wkbGeometryCollection)
      for (const OGRGeometry* c : *x->toGeometryCollection()) collect(c);
  };
  collect(&g);
  std::size_t n = 0;
  for (const OGRPolygon* p : polys) {
    if (p->IsEmpty() || !p->getExteriorRing()) continue;  // clipping can leave empty parts
    EPolygon outer = to_cgal_ring(*p->getExteriorRing(), true, what);
    if (outer.is_empty()) continue;
    std::vector<EPolygon> holes;
    for (int r = 0; r < p->getNumInteriorRings(); ++r) {
      EPolygon h = to_cgal_ring(*p->getInteriorRing(r), false, what);
      if (!h.is_empty()) holes.push_back(h);
    }
    land.pieces.emplace_back(outer, holes.begin(), holes.end());
    land.parts.emplace_back(p->clone());
    ++n;
  }
  return n;
}

void add_polygon(Land& land, const OGRPolygon& given, const OGRPolygon& frame, const std::string& what) {
  if (!given.getExteriorRing() || given.getExteriorRing()->getNumPoints() == 0) return;
  OGRPolygon poly(given);
  for (int r = -1; r < poly.getNumInteriorRings(); ++r)
    if (unwrap_ring(*(r < 0 ? poly.getExteriorRing() : poly.getInteriorRing(r)))) ++land.antimeridian_rings;
  const OGRLinearRing* ext = poly.getExteriorRing();
  OGREnvelope env;
  poly.getEnvelope(&env);
  const std::vector<double> shifts = frame_shifts(env, frame);
  if (shifts.empty()) ++land.usable;  // elsewhere on the globe: valid land, not this region's
  for (double shift : shifts) {
    for (int r = -1; r < poly.getNumInteriorRings(); ++r) {
      const OGRLinearRing* ring = r < 0 ? ext : poly.getInteriorRing(r);
      if (ring->getNumPoints() < 4 || !ring->get_IsClosed())
        throw Error(Exit::geometry, what + ": " + (r < 0 ? std::string("exterior ring") : "interior ring " + std::to_string(r)) + " is not closed (" +
                                        std::to_string(ring->getNumPoints()) + " points)");
    }
    std::unique_ptr<OGRGeometry> g = shifted(poly, shift);
    if (!g->IsValid()) {
      std::unique_ptr<OGRGeometry> fixed(g->MakeValid());
      if (!fixed) throw Error(Exit::geometry, what + ": invalid polygon that GEOS cannot repair");
      g = std::move(fixed);
      ++land.repaired;
    }
    if (OGR_G_Area(OGRGeometry::ToHandle(g.get())) == 0) {  // a degenerate islet or sliver holds no land
      land.dropped.push_back(what);
      return;
    }
    ++land.usable;
    std::unique_ptr<OGRGeometry> clipped(g->Intersection(&frame));
    if (!clipped) throw Error(Exit::geometry, what + ": clipping to the region failed");
    clipped = simplify(land, std::move(clipped));
    land.polygons += add_pieces(land, *clipped, what);
  }
}

// The polygons and line strings of a feature's geometry (through multi-geometries and collections).
void collect_parts(const OGRGeometry* g, std::vector<const OGRPolygon*>& polys, std::vector<const OGRLineString*>& lines) {
  const auto t = wkbFlatten(g->getGeometryType());
  if (t == wkbPolygon) polys.push_back(g->toPolygon());
  else if (t == wkbLineString) lines.push_back(g->toLineString());
  else if (t == wkbMultiPolygon || t == wkbMultiLineString || t == wkbGeometryCollection)
    for (const OGRGeometry* c : *g->toGeometryCollection()) collect_parts(c, polys, lines);
}

// The land an open line would bound in the region if it were closed (square degrees).
double area_if_closed(const OGRLineString& line, const OGRPolygon& frame) {
  // The shoelace area of the closed line clipped to the frame (Sutherland-Hodgman), with no
  // repair: a rough measure for the warning, bounded in time whatever the line (GEOS MakeValid on
  // a line crossing itself thousands of times ran for minutes, found by fuzz_proxy).
  OGREnvelope f;
  frame.getEnvelope(&f);
  OGREnvelope env;
  line.getEnvelope(&env);
  using Pt = std::pair<double, double>;
  double area = 0;
  for (double shift : frame_shifts(env, frame)) {
    std::vector<Pt> poly;
    for (int k = 0; k < line.getNumPoints(); ++k) poly.emplace_back(line.getX(k) + shift, line.getY(k));
    auto clip = [&](auto inside, auto cross) {
      std::vector<Pt> out;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const Pt& p = poly[k];
        const Pt& q = poly[(k + 1) % poly.size()];
        if (inside(p)) out.push_back(p);
        if (inside(p) != inside(q)) out.push_back(cross(p, q));
      }
      poly = std::move(out);
    };
    auto at_x = [](double x) { return [x](const Pt& p, const Pt& q) { return Pt{x, p.second + (q.second - p.second) * (x - p.first) / (q.first - p.first)}; }; };
    auto at_y = [](double y) { return [y](const Pt& p, const Pt& q) { return Pt{p.first + (q.first - p.first) * (y - p.second) / (q.second - p.second), y}; }; };
    clip([&](const Pt& p) { return p.first >= f.MinX; }, at_x(f.MinX));
    clip([&](const Pt& p) { return p.first <= f.MaxX; }, at_x(f.MaxX));
    clip([&](const Pt& p) { return p.second >= f.MinY; }, at_y(f.MinY));
    clip([&](const Pt& p) { return p.second <= f.MaxY; }, at_y(f.MaxY));
    double twice = 0;
    for (std::size_t k = 0; k < poly.size(); ++k)
      twice += poly[k].first * poly[(k + 1) % poly.size()].second - poly[(k + 1) % poly.size()].first * poly[k].second;
    area += std::fabs(twice) / 2;
  }
  return area;
}

// Closed line strings (GMT's -M output, coastlines stored as lines) become land rings, each of
// them land: a ring inside another (a lake, an island in it, an enclave) is land too, since the
// ocean volume has no water there. Open ones wait for close_along_edge.
void add_line_rings(Land& land, const std::vector<const OGRLineString*>& lines, const std::string& what, const OGRPolygon& frame) {
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const OGRLineString* line = lines[k];
    const std::string name = what + (lines.size() > 1 ? " line " + std::to_string(k) : "");
    if (line->getNumPoints() >= 4 && line->get_IsClosed()) {
      ++land.closed_lines;
      OGRPolygon poly;
      OGRLinearRing ring;
      ring.addSubLineString(line);
      poly.addRing(&ring);
      add_polygon(land, poly, frame, name);
    } else if (line->getNumPoints() > 1) {
      land.pending.emplace_back(std::unique_ptr<OGRLineString>(line->clone()), name);
    }
  }
}

// Open lines that continue one another (GSHHG's shorelines come cut at GMT's bins) are joined
// end to start, direction kept; a chain that comes back to its start is a land ring.
void join_open_lines(Land& land, const OGRPolygon& frame) {
  using Key = std::pair<long long, long long>;
  auto key = [](const OGRLineString& l, bool end) {  // the longitude taken modulo 360
    const int k = end ? l.getNumPoints() - 1 : 0;
    const long long x = std::llround(std::remainder(l.getX(k), 360.0) * 1e6);
    return Key{x == -180000000 ? 180000000 : x, std::llround(l.getY(k) * 1e6)};
  };
  for (auto& [line, name] : land.pending)
    if (unwrap_line(*line)) ++land.antimeridian_rings;
  const std::size_t n = land.pending.size();
  std::multimap<Key, std::size_t> by_start, by_end;
  for (std::size_t i = 0; i < n; ++i) {
    by_start.emplace(key(*land.pending[i].first, false), i);
    by_end.emplace(key(*land.pending[i].first, true), i);
  }
  std::vector<bool> used(n, false);
  auto take = [&](std::multimap<Key, std::size_t>& map, const Key& k) {
    for (auto [b, e] = map.equal_range(k); b != e; ++b)
      if (!used[b->second]) return b->second;
    return n;
  };
  std::vector<std::pair<std::unique_ptr<OGRLineString>, std::string>> chains;
  for (std::size_t i = 0; i < n; ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::deque<std::size_t> chain{i};
    for (std::size_t j; (j = take(by_start, key(*land.pending[chain.back()].first, true))) != n;) used[j] = true, chain.push_back(j);
    for (std::size_t j; (j = take(by_end, key(*land.pending[chain.front()].first, false))) != n;) used[j] = true, chain.push_front(j);
    auto line = std::make_unique<OGRLineString>();
    for (std::size_t j : chain) {  // each piece shifted by whole turns to continue the last
      OGRLineString* piece = land.pending[j].first.get();
      if (line->getNumPoints()) {
        const double turns = std::round((line->getX(line->getNumPoints() - 1) - piece->getX(0)) / 360);
        if (turns != 0)
          for (int k = 0; k < piece->getNumPoints(); ++k) piece->setPoint(k, piece->getX(k) + 360 * turns, piece->getY(k));
      }
      line->addSubLineString(piece, line->getNumPoints() ? 1 : 0);
    }
    std::string name = land.pending[chain.front()].second + (chain.size() > 1 ? " and " + std::to_string(chain.size() - 1) + " joined to it" : "");
    if (chain.size() > 1 && key(*line, false) == key(*line, true)) {
      OGRLinearRing ring;
      ring.addSubLineString(line.get());
      close_unwrapped(ring);
      line = std::make_unique<OGRLineString>();
      line->addSubLineString(&ring);
      land.joined_lines += chain.size();
      std::vector<const OGRLineString*> one{line.get()};
      add_line_rings(land, one, name, frame);
      continue;
    }
    if (chain.size() > 1) land.joined_lines += chain.size();
    chains.emplace_back(std::move(line), std::move(name));
  }
  land.pending = std::move(chains);
}

// Open coastlines that GMT (gmt coast -M -W) or a clipping tool cut at the region's edge: a line
// whose two ends lie on the edge is joined, along the edge, to the next such line, as osmcoastline
// assembles OpenStreetMap's coastline. Land lies left of the lines (GSHHG's and OSM's
// convention, at every GSHHG level: a lake's shore runs clockwise, water on its right), or right
// with --land-side right. (Guessing the side from the closed rings' orientation failed where
// lakes outnumber islands: Alaska's shores gave the land as sea.) Lines with an end
// inside the region stay open: counted, named, and the land they would bound measured.
void close_along_edge(Land& land, const Region& rg, const OGRPolygon& frame) {
  const double x0 = rg.west, x1 = rg.east_unwrapped(), y0 = rg.south, y1 = rg.north;
  const double W = x1 - x0, H = y1 - y0, P = 2 * (W + H), eps = 1e-6;
  // Position along the edge, counterclockwise from the south-west corner; < 0: not on the edge.
  auto edge_t = [&](double x, double y) {
    if (std::fabs(y - y0) <= eps && x >= x0 - eps && x <= x1 + eps) return std::clamp(x - x0, 0.0, W);
    if (std::fabs(x - x1) <= eps && y >= y0 - eps && y <= y1 + eps) return W + std::clamp(y - y0, 0.0, H);
    if (std::fabs(y - y1) <= eps && x >= x0 - eps && x <= x1 + eps) return W + H + std::clamp(x1 - x, 0.0, W);
    if (std::fabs(x - x0) <= eps && y >= y0 - eps && y <= y1 + eps) return 2 * W + H + std::clamp(y1 - y, 0.0, H);
    return -1.0;
  };
  const std::array<std::pair<double, std::pair<double, double>>, 4> corners = {
      {{W, {x1, y0}}, {W + H, {x1, y1}}, {2 * W + H, {x0, y1}}, {P, {x0, y0}}}};
  struct Piece {
    OGRLineString* line;
    const std::string* name;
    double t_start, t_end;
  };
  join_open_lines(land, frame);
  std::vector<Piece> pieces;
  for (auto& [line, name] : land.pending) {
    if (land.land_right) line->reversePoints();
    bool placed = false;
    for (double shift : {0.0, -360.0, 360.0}) {  // the line in the region's longitude frame
      const double ts = edge_t(line->getX(0) + shift, line->getY(0));
      const double te = edge_t(line->getX(line->getNumPoints() - 1) + shift, line->getY(line->getNumPoints() - 1));
      if (ts < 0 || te < 0) continue;
      if (shift != 0)
        for (int k = 0; k < line->getNumPoints(); ++k) line->setPoint(k, line->getX(k) + shift, line->getY(k));
      pieces.push_back({line.get(), &name, ts, te});
      placed = true;
      break;
    }
    if (!placed) {
      land.open_lines.push_back(name);
      land.open_lines_area_deg2 += area_if_closed(*line, frame);
    }
  }
  std::vector<bool> used(pieces.size(), false);
  // The piece whose start comes first counterclockwise after position t (strictly after, unless
  // it is the piece itself closing on its own start).
  auto next_start = [&](double t) {
    std::size_t best = pieces.size();
    double best_d = 2 * P;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      double d = pieces[i].t_start - t;
      if (d < 0) d += P;
      if (d < best_d) best_d = d, best = i;
    }
    return best;
  };
  for (std::size_t first = 0; first < pieces.size(); ++first) {
    if (used[first]) continue;
    OGRLinearRing ring;
    std::size_t cur = first;
    std::size_t steps = 0;
    while (true) {
      used[cur] = true;
      ring.addSubLineString(pieces[cur].line);
      const double t = pieces[cur].t_end;
      const std::size_t nxt = next_start(t);
      double d = pieces[nxt].t_start - t;
      if (d < 0) d += P;
      for (int lap = 0; lap < 2; ++lap)  // the corners passed on the way, in order
        for (const auto& [tc, xy] : corners) {
          double dc = tc + lap * P - t;
          if (dc > 0 && dc <= d) ring.addPoint(xy.first, xy.second);
        }
      ++land.edge_closed_lines;
      if (nxt == first || used[nxt] || ++steps > pieces.size()) break;
      cur = nxt;
    }
    ring.closeRings();
    if (ring.getNumPoints() < 4) continue;
    OGRPolygon poly;
    poly.addRing(&ring);
    add_polygon(land, poly, frame, *pieces[first].name + " (closed along the region's edge)");
  }
  land.pending.clear();
}

// The land pulled back from the sea by margin degrees: the coast file and the DEM draw the coast
// apart (Natural Earth 10m against ETOPO5 in Norway's fjords and on Svalbard), and where the
// file says land but the DEM water with data, the renderer and ocast-reference draw water that
// a proxy cut at the file's coast left out. Eroded, the footprint holds that water; on land the
// seabed rule draws nothing, so the margin costs samples, not accuracy. GEOS buffers the union
// of the pieces, with the world outside the frame counted as land so the frame's edge is kept.
void erode_land(Land& land, const OGRPolygon& frame, double margin) {
  if (margin <= 0 || land.parts.empty()) return;
  OGREnvelope f;
  frame.getEnvelope(&f);
  const double m = 4 * margin;
  OGRPolygon outside;  // a band round the frame, m wide
  OGRLinearRing outer, inner;
  for (auto [x, y] : {std::pair{f.MinX - m, f.MinY - m}, {f.MaxX + m, f.MinY - m}, {f.MaxX + m, f.MaxY + m}, {f.MinX - m, f.MaxY + m}}) outer.addPoint(x, y);
  outer.closeRings();
  for (int k = 0; k < frame.getExteriorRing()->getNumPoints(); ++k) inner.addPoint(frame.getExteriorRing()->getX(k), frame.getExteriorRing()->getY(k));
  outside.addRing(&outer);
  outside.addRing(&inner);
  OGRMultiPolygon all;
  for (const auto& p : land.parts) all.addGeometry(p.get());
  all.addGeometry(&outside);
  std::unique_ptr<OGRGeometry> joined(all.UnionCascaded());
  if (!joined) throw Error(Exit::geometry, "joining the land to erode it by the coast margin failed");
  std::unique_ptr<OGRGeometry> eroded(joined->Buffer(-margin, 4));
  if (!eroded) throw Error(Exit::geometry, "eroding the land by the coast margin failed");
  std::unique_ptr<OGRGeometry> clipped(eroded->Intersection(&frame));
  if (!clipped) throw Error(Exit::geometry, "clipping the eroded land to the region failed");
  land.pieces.clear();
  land.parts.clear();
  add_pieces(land, *clipped, "the land eroded by the coast margin");
}

std::string names(const std::vector<std::string>& list, std::size_t shown = 3) {
  std::string s;
  for (std::size_t i = 0; i < std::min(shown, list.size()); ++i) s += (i ? "; " : "") + list[i];
  if (list.size() > shown) s += "; and " + std::to_string(list.size() - shown) + " more";
  return s;
}

// At most the first 20 names, for the descriptor (the count is beside it).
json first_names(const std::vector<std::string>& list) {
  return json(std::vector<std::string>(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(20, list.size()))));
}

Land load_land(const std::string& file, const Region& rg, const OGRPolygon& frame, double simplify_deg, bool land_right) {
  GDALAllRegister();
  CPLSetErrorHandler(CPLQuietErrorHandler);
  if (!std::filesystem::exists(file)) throw Error(Exit::input, file + ": cannot open file (does it exist?)");
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  if (!ds) {
    std::string why = CPLGetLastErrorMsg();
    throw Error(Exit::input, file + ": GDAL cannot read it as a vector source" + (why.empty() ? "" : " (" + why + ")"));
  }
  Land land;
  land.simplify = simplify_deg;
  land.land_right = land_right;
  std::size_t polygon_features = 0;
  for (OGRLayer* layer : ds->GetLayers()) {
    layer->ResetReading();
    for (auto& feature : *layer) {
      ++land.features;
      const OGRGeometry* g = feature->GetGeometryRef();
      if (!g || g->IsEmpty()) continue;
      const std::string what = file + ": layer '" + layer->GetName() + "' feature " + std::to_string(feature->GetFID());
      std::vector<const OGRPolygon*> polys;
      std::vector<const OGRLineString*> feature_lines;
      collect_parts(g, polys, feature_lines);
      if (!polys.empty()) ++polygon_features;
      for (std::size_t k = 0; k < polys.size(); ++k) add_polygon(land, *polys[k], frame, what + (polys.size() > 1 ? " part " + std::to_string(k) : ""));
      add_line_rings(land, feature_lines, what, frame);
    }
  }
  close_along_edge(land, rg, frame);
  if (land.features == 0) throw Error(Exit::input, file + ": no features (empty vector file)");
  if (polygon_features == 0 && land.closed_lines == 0 && land.edge_closed_lines == 0)
    throw Error(Exit::input, file + ": no polygon features (land must be polygons or closed LineStrings" +
                                 (land.open_lines.empty() ? std::string(")") : "; " + std::to_string(land.open_lines.size()) + " open LineString(s))"));
  if (land.usable == 0)
    throw Error(Exit::geometry, file + ": no polygon with an area (" + std::to_string(land.dropped.size()) + " zero-area: " + names(land.dropped) + ")");
  if (!land.open_lines.empty()) {
    char area[64];
    std::snprintf(area, sizeof area, "%.4g", land.open_lines_area_deg2);
    std::cerr << "ocast-proxy: warning: " << land.open_lines.size() << " open LineString(s) skipped (" << names(land.open_lines)
              << "): about " << area << " square degrees of land in the region if they were closed; close them (e.g. ogr2ogr -nlt POLYGON) or use polygons\n";
  }
  return land;
}

// Marks faces inside the constrained boundary (odd nesting level), as in CGAL's examples.
void mark_domains(CDT& cdt) {
  for (auto f : cdt.all_face_handles()) f->set_in_domain(false);
  std::map<CDT::Face_handle, int> level;
  std::vector<CDT::Face_handle> border{cdt.infinite_face()};
  int nesting = 0;
  while (!border.empty()) {
    std::vector<CDT::Face_handle> next_border;
    std::vector<CDT::Face_handle> queue = border;
    while (!queue.empty()) {
      CDT::Face_handle f = queue.back();
      queue.pop_back();
      if (level.count(f)) continue;
      level[f] = nesting;
      f->set_in_domain(nesting % 2 == 1);
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (level.count(n)) continue;
        (cdt.is_constrained(CDT::Edge(f, i)) ? next_border : queue).push_back(n);
      }
    }
    border = next_border;
    ++nesting;
  }
}


// The pack's grid as the proxy needs it: which top-layer cells hold data, and how deep each
// cell's water reaches (-1: none): its deepest valid layer where a DEM's seabed ends the water,
// else the layer below that one, where the renderer's and the reference's interpolation between
// a valid layer and an empty one ends.
struct DataGrid {
  RegularAxis lon, lat;
  std::vector<bool> valid_top;
  std::vector<double> water_end;  // m
};

constexpr double kBytesPerPackCell = 10;  // the atlas image, values and validity (memory model below)

// Reads the pack (exit 6 first when its atlas cannot fit in limit); sets depth_max to its
// deepest layer when unset (< 0); seabed: a DEM ends the water (DataGrid::water_end). With several
// time steps, a cell holds data when it does in any step (the union of the steps' footprints),
// read one step at a time.
DataGrid read_data_grid(const std::string& pack_file, double& depth_max, std::size_t limit, bool seabed) {
  const json d = load_descriptor(pack_file, "ocast-pack");
  check_memory(kBytesPerPackCell * d["texture"]["width"].get<double>() * d["texture"]["height"].get<double>(), limit,
               pack_file + ": reading the pack's atlas");
  const std::size_t steps = d.contains("time") ? d["time"]["steps"].size() : 1;
  DataGrid g;
  for (std::size_t t = 0; t < steps; ++t) {
    const PackVolume v = read_pack_volume(d, std::filesystem::path(pack_file).parent_path(), pack_file, 0.0f, t);
    const std::size_t plane = v.lon.count * v.lat.count;
    if (t == 0) {
      g = DataGrid{v.lon, v.lat, std::vector<bool>(plane, false), std::vector<double>(plane, -1)};
      if (depth_max < 0) depth_max = v.depths_m.back();
    }
    for (std::size_t k = 0; k < v.depths_m.size(); ++k) {
      if (v.depths_m[k] > depth_max + 1e-9) break;
      for (std::size_t c = 0; c < plane; ++c) {
        if (!v.valid[k * plane + c]) continue;
        if (k == 0) g.valid_top[c] = true;
        g.water_end[c] = std::max(g.water_end[c], v.depths_m[seabed ? k : std::min(k + 1, v.depths_m.size() - 1)]);
      }
    }
  }
  return g;
}

// The footprint's bounds in the region's longitude frame: with a pack, the edges of the cells
// whose centres lie in the region.
struct Bounds { double x0, x1, y0, y1; };

Bounds footprint_bounds(const Region& rg, const std::optional<DataGrid>& pack) {
  const double mx = pack ? std::fabs(pack->lon.step) / 2 : 0, my = pack ? std::fabs(pack->lat.step) / 2 : 0;
  return {rg.west - mx, rg.east_unwrapped() + mx, std::max(-90.0, rg.south - my), std::min(90.0, rg.north + my)};
}

OGRPolygon frame_polygon(const Bounds& b) {
  OGRPolygon frame;
  OGRLinearRing ring;
  ring.addPoint(b.x0, b.y0);
  ring.addPoint(b.x1, b.y0);
  ring.addPoint(b.x1, b.y1);
  ring.addPoint(b.x0, b.y1);
  ring.addPoint(b.x0, b.y0);
  frame.addRing(&ring);
  return frame;
}

// The outline of the pack's valid top-layer cells as an exact polygon set.
// Where the top layer's interpolation reaches: a point takes a value when any of the four cell
// centres around it is valid (the renderer's and ocast-reference's bilinear rule), so the reach
// of a valid cell is its square grown by half a cell on every side, within the grid's edge
// (half a cell beyond the outer centres, where both clamp). Traced on a grid of half cells: the
// valid mask at twice the resolution, dilated by one half cell (diagonals included). The cell
// squares alone (as before) left a band half a cell wide along every coast and island of the
// data outside the proxy, where the reference draws: 35.7 dB against it on Levitus's 1-degree
// Barents scene, 50.3 dB with the shell.
EPolygonSet data_outline(const DataGrid& g, const Region& rg) {
  const std::size_t nx = g.lon.count, ny = g.lat.count, nx2 = 2 * nx, ny2 = 2 * ny;
  std::vector<bool> reach(nx2 * ny2, false);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      if (!g.valid_top[j * nx + i]) continue;
      // Its half cells are 2i, 2i + 1 (and 2j, 2j + 1); one more on each side.
      for (std::size_t b = j ? 2 * j - 1 : 0; b <= std::min(2 * j + 2, ny2 - 1); ++b)
        for (std::size_t a = i ? 2 * i - 1 : 0; a <= std::min(2 * i + 2, nx2 - 1); ++a) reach[b * nx2 + a] = true;
    }
  const double west_edge = g.lon.first + frame_shift(g.lon.first, rg) - g.lon.step / 2;
  const double south_edge = g.lat.last() + g.lat.step / 2;  // lat.step < 0
  EPolygonSet data;
  for (auto& loop : trace_mask(reach, static_cast<long>(nx2), static_cast<long>(ny2))) {
    std::vector<EK::Point_2> pts;
    for (auto [i, y] : loop)
      pts.emplace_back(west_edge + static_cast<double>(i) * g.lon.step / 2, south_edge - static_cast<double>(y) * g.lat.step / 2);
    EPolygon p(pts.begin(), pts.end());
    if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
    data.symmetric_difference(p);
  }
  return data;
}

// The footprint's rings snap-rounded to a grid of 1e-6 degrees (about 11 cm) by GEOS: every
// vertex on the grid and no edge passing through another vertex's grid cell. Rounding each vertex
// alone (as before) could leave a vertex a few ulps from another ring's edge, where the inexact
// mesher split encroached edges without end or stars a hole that is not star-shaped (SIGSEGV in
// Triangulation_data_structure_2::star_hole on a 2400 x 2400 pack's outline cut by the coast).
using Ring = std::vector<std::pair<double, double>>;

std::vector<Ring> snap_round(const EPolygonSet& footprint, double grid) {
  std::vector<EPolygonWithHoles> pwhs;
  footprint.polygons_with_holes(std::back_inserter(pwhs));
  GEOSContextHandle_t ctx = GEOS_init_r();
  std::unique_ptr<GEOSContextHandle_HS, void (*)(GEOSContextHandle_t)> guard(ctx, GEOS_finish_r);
  auto ring = [&](const EPolygon& r) {
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(ctx, static_cast<unsigned>(r.size() + 1), 2);
    unsigned k = 0;
    for (auto it = r.vertices_begin(); it != r.vertices_end(); ++it, ++k)
      GEOSCoordSeq_setXY_r(ctx, seq, k, CGAL::to_double(it->x()), CGAL::to_double(it->y()));
    GEOSCoordSeq_setXY_r(ctx, seq, k, CGAL::to_double(r.vertices_begin()->x()), CGAL::to_double(r.vertices_begin()->y()));
    return GEOSGeom_createLinearRing_r(ctx, seq);
  };
  std::vector<GEOSGeometry*> polys;
  for (const auto& p : pwhs) {
    std::vector<GEOSGeometry*> holes;
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) holes.push_back(ring(*h));
    polys.push_back(GEOSGeom_createPolygon_r(ctx, ring(p.outer_boundary()), holes.data(), static_cast<unsigned>(holes.size())));
  }
  std::unique_ptr<GEOSGeometry, std::function<void(GEOSGeometry*)>> all(
      GEOSGeom_createCollection_r(ctx, GEOS_MULTIPOLYGON, polys.data(), static_cast<unsigned>(polys.size())),
      [ctx](GEOSGeometry* g) { GEOSGeom_destroy_r(ctx, g); });
  std::unique_ptr<GEOSGeometry, std::function<void(GEOSGeometry*)>> rounded(
      GEOSGeom_setPrecision_r(ctx, all.get(), grid, 0), [ctx](GEOSGeometry* g) { if (g) GEOSGeom_destroy_r(ctx, g); });
  if (!rounded) throw Error(Exit::geometry, "snap-rounding the footprint to " + num(grid) + " degrees failed (GEOS)");
  std::vector<Ring> rings;
  auto take = [&](const GEOSGeometry* r) {
    const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(ctx, r);
    unsigned n = 0;
    GEOSCoordSeq_getSize_r(ctx, seq, &n);
    Ring out;
    for (unsigned k = 0; k + 1 < n; ++k) {  // the closing point repeats the first
      double x = 0, y = 0;
      GEOSCoordSeq_getXY_r(ctx, seq, k, &x, &y);
      out.emplace_back(x, y);
    }
    if (out.size() >= 3) rings.push_back(std::move(out));
  };
  const int parts = GEOSGetNumGeometries_r(ctx, rounded.get());
  for (int i = 0; i < parts; ++i) {
    const GEOSGeometry* p = GEOSGetGeometryN_r(ctx, rounded.get(), i);
    if (GEOSGeomTypeId_r(ctx, p) != GEOS_POLYGON || GEOSisEmpty_r(ctx, p)) continue;
    take(GEOSGetExteriorRing_r(ctx, p));
    for (int h = 0; h < GEOSGetNumInteriorRings_r(ctx, p); ++h) take(GEOSGetInteriorRingN_r(ctx, p, h));
  }
  return rings;
}

// An edge along a parallel is a small circle, but the mesh joins its ends by a straight chord,
// which bows toward the pole by R sin(lat) cos(lat) dlon^2 / 8 at its middle: a wall on an
// equatorward edge of the footprint (the region's or the data's) then lies inside the data, and
// rays that pass just inside the data miss the volume (on the ROMS bench scene a 0.47-degree
// edge at 31.9N ran 21 m inside the parallel, and a pixel 5 m outside the wall came out as
// background where ocast-reference draws the warm pool). Edges along a parallel are split until
// that bow is at most 1/50 of the tolerance (2 m at the default 100). Land edges need nothing:
// the coast margin keeps the coast file's coast a DEM pixel or a data cell inside the proxy.
void add_parallel_points(Ring& out, double x0, double y0, double x1, double tolerance) {
  const double phi = y0 * kDeg, bow_per_rad2 = kEarthRadius * std::fabs(std::sin(phi) * std::cos(phi)) / 8;
  const double pieces = std::ceil(std::fabs(x1 - x0) * kDeg * std::sqrt(bow_per_rad2 / (tolerance / 50)));
  const int n = static_cast<int>(std::min(pieces, 1e5));
  for (int i = 1; i < n; ++i) out.emplace_back(x0 + (x1 - x0) * i / n, y0);
}

// Constrained Delaunay refinement of the footprint until every triangle's sagitta is within tolerance.
void triangulate(CDT& cdt, const EPolygonSet& footprint, double tolerance) {
  for (const Ring& snapped : snap_round(footprint, 1e-6)) {
    Ring ring;
    for (std::size_t k = 0; k < snapped.size(); ++k) {
      const auto [x0, y0] = snapped[k];
      const auto [x1, y1] = snapped[(k + 1) % snapped.size()];
      ring.emplace_back(x0, y0);
      if (y0 == y1) add_parallel_points(ring, x0, y0, x1, tolerance);
    }
    std::vector<CDT::Vertex_handle> vs;
    for (auto [x, y] : ring) vs.push_back(cdt.insert(MPoint(x, y)));
    for (std::size_t k = 0; k < vs.size(); ++k)
      if (vs[k] != vs[(k + 1) % vs.size()]) cdt.insert_constraint(vs[k], vs[(k + 1) % vs.size()]);
  }
  mark_domains(cdt);
  CGAL::Delaunay_mesher_2<CDT, SagittaCriteria> mesher(cdt, SagittaCriteria(tolerance, kEarthRadius));
  mesher.init(true);
  mesher.refine_mesh();
}

// The top surface: vertices, triangles (in domain), boundary edges (interior on the left of
// a -> b) and the largest sagitta reached.
struct Top {
  std::vector<IPoint> pts;
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary;
  double reached = 0;
};

// A vertex where the footprint pinches (two boundary loops touching) gets one copy per fan of
// triangles around it, so the closed mesh stays 2-manifold: corners of faces that share a
// non-boundary edge belong to the same fan.
Top build_top(const CDT& cdt) {
  std::vector<CDT::Face_handle> in_domain;
  std::map<CDT::Face_handle, std::size_t> face_id;
  for (auto f : cdt.finite_face_handles())
    if (f->is_in_domain()) {
      face_id[f] = in_domain.size();
      in_domain.push_back(f);
    }
  std::vector<std::size_t> parent(3 * in_domain.size());
  for (std::size_t c = 0; c < parent.size(); ++c) parent[c] = c;
  std::function<std::size_t(std::size_t)> find = [&](std::size_t c) { return parent[c] == c ? c : parent[c] = find(parent[c]); };
  auto outside = [&](CDT::Face_handle n) { return cdt.is_infinite(n) || !n->is_in_domain(); };
  for (std::size_t id = 0; id < in_domain.size(); ++id) {
    CDT::Face_handle f = in_domain[id];
    for (int i = 0; i < 3; ++i) {
      CDT::Face_handle n = f->neighbor(i);
      if (outside(n)) continue;
      const std::size_t nid = face_id.at(n);
      for (int end : {CDT::ccw(i), CDT::cw(i)})
        parent[find(3 * id + static_cast<std::size_t>(end))] = find(3 * nid + static_cast<std::size_t>(n->index(f->vertex(end))));
    }
  }
  Top top;
  std::map<std::size_t, std::uint32_t> fan_index;  // corner root -> vertex index
  auto corner_index = [&](std::size_t id, int i) {
    auto [it, fresh] = fan_index.emplace(find(3 * id + static_cast<std::size_t>(i)), static_cast<std::uint32_t>(top.pts.size()));
    if (fresh) top.pts.push_back(to_ipoint(in_domain[id]->vertex(i)->point()));
    return it->second;
  };
  for (std::size_t id = 0; id < in_domain.size(); ++id) {
    std::array<std::uint32_t, 3> t{corner_index(id, 0), corner_index(id, 1), corner_index(id, 2)};
    top.reached = std::max(top.reached, sagitta(top.pts[t[0]], top.pts[t[1]], top.pts[t[2]], kEarthRadius));
    top.tris.push_back(t);
  }
  for (std::size_t id = 0; id < in_domain.size(); ++id)
    for (int i = 0; i < 3; ++i)
      if (outside(in_domain[id]->neighbor(i))) top.boundary.emplace_back(top.tris[id][CDT::ccw(i)], top.tris[id][CDT::cw(i)]);
  return top;
}

// The deepest value depth_of(j, i) over the grid cells (pixels) meeting the triangle's bounding box.
template <class DepthOf>
double deepest_under(const RegularAxis& lon, const RegularAxis& lat, const Region& rg, const Top& top,
                     const std::array<std::uint32_t, 3>& t, DepthOf depth_of) {
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  for (auto v : t) {
    lo_x = std::min(lo_x, top.pts[v].x());
    hi_x = std::max(hi_x, top.pts[v].x());
    lo_y = std::min(lo_y, top.pts[v].y());
    hi_y = std::max(hi_y, top.pts[v].y());
  }
  const double shift = frame_shift(lon.first, rg);
  auto col = [&](double x) { return (x - lon.first - shift) / lon.step; };
  auto row = [&](double y) { return (y - lat.first) / lat.step; };
  long i0 = std::max(0L, static_cast<long>(std::floor(col(lo_x) - 0.5))), i1 = std::min(static_cast<long>(lon.count) - 1, static_cast<long>(std::ceil(col(hi_x) + 0.5)));
  long j0 = std::max(0L, static_cast<long>(std::floor(row(hi_y) - 0.5))), j1 = std::min(static_cast<long>(lat.count) - 1, static_cast<long>(std::ceil(row(lo_y) + 0.5)));
  double best = 0;
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) best = std::max(best, depth_of(static_cast<std::size_t>(j), static_cast<std::size_t>(i)));
  return best;
}

// Depth of each top vertex's bottom: the deepest seabed or data under its triangles, in [1, depth_max].
// Without a DEM the data's water reaches the layer below its deepest valid one (a bottom at that
// layer cut the last interval off every column: the Levitus globe through Natural Earth 110m at
// 160x90 against ocast-reference, 57.5 dB, 62.1 with the reach); with one, the seabed ends it.
std::vector<double> bottom_depths(const Top& top, const std::optional<DataGrid>& pack, const std::optional<Dem>& dem,
                                  const Region& rg, double depth_max) {
  std::vector<double> bottom(top.pts.size(), dem || pack ? 0.0 : depth_max);
  if (dem || pack)
    for (const auto& t : top.tris) {
      double d = 0;
      if (dem)
        d = std::max(d, deepest_under(dem->lon, dem->lat, rg, top, t, [&](std::size_t j, std::size_t i) {
              return dem->valid[j * dem->lon.count + i] ? -dem->at(j, i) : 0.0;
            }));
      if (pack)
        d = std::max(d, deepest_under(pack->lon, pack->lat, rg, top, t,
                                      [&](std::size_t j, std::size_t i) { return pack->water_end[j * pack->lon.count + i]; }));
      for (auto v : t) bottom[v] = std::max(bottom[v], d);
    }
  for (double& b : bottom) b = std::clamp(b, 1.0, depth_max);
  return bottom;
}

// The closed mesh: top vertices lifted by `lift` above the surface, then their bottom copies;
// top, bottom and wall triangles.
Mesh assemble_mesh(const Top& top, const std::vector<double>& bottom, double lift) {
  Mesh m;
  const auto N = static_cast<std::uint32_t>(top.pts.size());
  for (std::uint32_t v = 0; v < 2 * N; ++v) {
    const IPoint& p = top.pts[v < N ? v : v - N];
    m.lon.push_back(p.x());
    m.lat.push_back(p.y());
    m.depth.push_back(v < N ? -lift : bottom[v - N]);
  }
  m.lift_m = lift;
  auto face = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, MeshPart part) {
    m.indices.insert(m.indices.end(), {a, b, c});
    m.part.push_back(part);
  };
  for (const auto& t : top.tris) face(t[0], t[1], t[2], kTop);
  for (const auto& t : top.tris) face(t[0] + N, t[2] + N, t[1] + N, kBottom);
  for (auto [a, b] : top.boundary) {
    face(a, a + N, b + N, kWall);
    face(a, b + N, b, kWall);
  }
  return m;
}

// Enclosed volume (local origin, double), footprint area (spherical excess), the double shell's
// volume, and the mean top-down ray length through each.
struct Measures {
  double volume = 0, area = 0, shell_volume = 0, mean_ray = 0;
};

Measures measure(const Mesh& m, const Top& top, const std::vector<double>& bottom, const Region& rg, double depth_max) {
  const double R = kEarthRadius, lift = m.lift_m;
  const double x0 = rg.west, x1 = rg.east_unwrapped();
  const V3 origin = unit(0.5 * (x0 + x1), 0.5 * (rg.south + rg.north));
  auto ecef = [&](std::uint32_t v) {
    V3 u = unit(m.lon[v], m.lat[v]);
    const double r = R - m.depth[v];
    return V3{r * u.x - R * origin.x, r * u.y - R * origin.y, r * u.z - R * origin.z};
  };
  Measures out;
  for (std::size_t f = 0; f < m.triangles(); ++f)
    out.volume += dot(ecef(m.indices[3 * f]), cross(ecef(m.indices[3 * f + 1]), ecef(m.indices[3 * f + 2]))) / 6.0;
  double ray_integral = 0;
  for (const auto& t : top.tris) {
    V3 a = unit(top.pts[t[0]].x(), top.pts[t[0]].y()), b = unit(top.pts[t[1]].x(), top.pts[t[1]].y()),
       c = unit(top.pts[t[2]].x(), top.pts[t[2]].y());
    double excess = 2 * std::atan2(std::fabs(dot(a, cross(b, c))), 1 + dot(a, b) + dot(b, c) + dot(c, a));
    double A = excess * R * R;
    out.area += A;
    ray_integral += A * (lift + (bottom[t[0]] + bottom[t[1]] + bottom[t[2]]) / 3.0);
  }
  const double dlon = (x1 - x0) * kDeg, band = std::sin(rg.north * kDeg) - std::sin(rg.south * kDeg);
  out.mean_ray = ray_integral / (R * R * dlon * band);
  // The double shell built to the same tolerance needs the same lift of its top.
  out.shell_volume = (std::pow(R + lift, 3) - std::pow(R - depth_max, 3)) / 3.0 * dlon * band;
  return out;
}

// The proxy's memory, estimated before each large step from what it will hold (bytes per item,
// fitted to peak resident sizes measured on Natural Earth land and a 2400 x 2400 pack, and checked
// on the corpus: docs/corpus.md).
constexpr double kBytesPerTopoJsonByte = 70;   // GDAL's parse of TopoJSON (land-10m: 3 MB, 207 MB peak)
constexpr double kBytesPerSourceByte = 10;     // of other vector files (DCW Asia as GeoJSON: 64 MB, 491 MB)
constexpr double kBytesPerLandVertex = 2500;   // GEOS parts, exact polygons and their arrangement
constexpr double kBytesPerTriangle = 400;      // triangulation, mesher queues, mesh and its encoding

// The top triangles to expect: the frame's area over rho^2, rho the circumradius whose sagitta
// meets the tolerance, over 0.5 (refined sea triangles measured 0.7 rho^2 on average), plus a fan at every
// boundary vertex.
double triangles_bound(const Bounds& b, double tolerance, std::size_t boundary_vertices) {
  const double rho = std::sqrt(2 * tolerance / kEarthRadius);  // circumradius on the unit sphere
  const double area = (b.x1 - b.x0) * kDeg * (std::sin(b.y1 * kDeg) - std::sin(b.y0 * kDeg));
  return area / (0.5 * rho * rho) + 2.0 * static_cast<double>(boundary_vertices);
}

std::size_t footprint_vertices(const EPolygonSet& footprint) {
  std::vector<EPolygonWithHoles> pwhs;
  footprint.polygons_with_holes(std::back_inserter(pwhs));
  std::size_t n = 0;
  for (const auto& p : pwhs) {
    n += p.outer_boundary().size();
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) n += h->size();
  }
  return n;
}

// CGAL reports a failed precondition or assertion by an exception: one line and exit 9.
template <class F>
void with_cgal(const std::string& what, F f) {
  try {
    f();
  } catch (const CGAL::Failure_exception& e) {
    throw Error(Exit::geometry, what + ": CGAL failed (" + e.expression() + (e.message().empty() ? "" : ": " + e.message()) + ")");
  }
}

// --coast-margin's default: one DEM pixel, plus the simplification (it moves the coast too).
// Without a DEM the data's cells decide: a cell across the file's coast holds data with its
// centre up to half a cell inland, and the renderer draws water a cell beyond a valid centre, so
// 1.5 cells (one cell cut the South Indian Ocean's Levitus water through Natural Earth 10m, 63.76
// dB against ocast-reference where the shell gives 65.88; 66.41 with 1.5, the same volume).
double default_coast_margin(const std::optional<DataGrid>& pack, const std::optional<Dem>& dem, double simplify_deg) {
  if (dem) return std::max(std::fabs(dem->lon.step), std::fabs(dem->lat.step)) + simplify_deg;
  if (pack) return 1.5 * std::max(std::fabs(pack->lon.step), std::fabs(pack->lat.step)) + simplify_deg;
  return 0;
}

}  // namespace

json run_proxy(const ProxyOptions& o) {
  if (!(o.tolerance > 0)) throw Error(Exit::usage, "--tolerance must be positive");
  const std::string ext = std::filesystem::path(o.out).extension().string();
  if (ext != ".ply" && ext != ".glb")
    throw Error(Exit::usage, "--out " + o.out + ": name a .ply (the scene's proxy) or a .glb (glTF 2.0 binary for other viewers) file");
  const bool glb = ext == ".glb";
  const Region& rg = o.region;
  json sources = {{"land", source_json(o.land)}};
  double depth_max = o.depth_max.value_or(-1);
  const std::size_t limit = o.memory_limit ? o.memory_limit : default_memory_limit();
  std::optional<DataGrid> pack;
  if (!o.pack.empty()) pack = read_data_grid(o.pack, depth_max, limit, !o.dem.empty());
  std::optional<Dem> dem;
  if (!o.dem.empty()) {
    dem = read_dem(load_descriptor(o.dem, "ocast-dem"), std::filesystem::path(o.dem).parent_path(), o.dem);
    sources["dem"] = source_json(o.dem);
  }
  double simplify_deg = 0;
  if (o.simplify_deg) simplify_deg = *o.simplify_deg;
  else if (pack) simplify_deg = 0.25 * std::min(std::fabs(pack->lon.step), std::fabs(pack->lat.step));
  else if (dem) simplify_deg = 0.25 * std::min(std::fabs(dem->lon.step), std::fabs(dem->lat.step));
  if (!(simplify_deg >= 0)) throw Error(Exit::usage, "--simplify must be zero or positive");
  const Bounds b = footprint_bounds(rg, pack);
  std::error_code size_error;
  const auto source_bytes = std::filesystem::is_regular_file(o.land, size_error) ? std::filesystem::file_size(o.land, size_error) : 0;
  std::string head(256, '\0');
  std::ifstream(o.land, std::ios::binary).read(head.data(), static_cast<std::streamsize>(head.size()));
  const double per_byte = head.find("\"Topology\"") != std::string::npos ? kBytesPerTopoJsonByte : kBytesPerSourceByte;
  check_memory(per_byte * static_cast<double>(size_error ? 0 : source_bytes), limit, o.land + ": reading the land");
  const OGRPolygon frame = frame_polygon(b);
  Land land = load_land(o.land, rg, frame, simplify_deg, o.land_side == "right");
  const double coast_margin = o.coast_margin_deg ? *o.coast_margin_deg : default_coast_margin(pack, dem, simplify_deg);
  erode_land(land, frame, coast_margin);
  check_memory(kBytesPerLandVertex * static_cast<double>(land.vertices_kept), limit,
               o.land + ": joining " + std::to_string(land.vertices_kept) + " land vertices in region " + rg.str() +
                   " (simplify more with --simplify DEG)");

  // Footprint = region - land (exact), intersected with the data's valid top layer.
  EPolygonSet footprint;
  with_cgal(o.land + ": building the footprint", [&] {
    land.set.join(land.pieces.begin(), land.pieces.end());
    std::vector<EK::Point_2> rect = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
    footprint.insert(EPolygon(rect.begin(), rect.end()));
    footprint.difference(land.set);
    if (pack) footprint.intersection(data_outline(*pack, rg));
  });
  if (pack) sources["pack"] = source_json(o.pack);
  if (depth_max < 0) {
    if (!dem) throw Error(Exit::usage, "give --depth-max, or --pack or --dem to take it from");
    depth_max = std::max(1.0, -dem->min);
  }
  if (footprint.is_empty())
    throw Error(Exit::selection, o.land + ": region " + rg.str() + " is all land" + (pack ? " or has no data" : "") +
                                     ": the proxy footprint is empty");
  const std::size_t boundary = footprint_vertices(footprint);
  const double triangles = triangles_bound(b, o.tolerance, boundary);
  check_memory(kBytesPerTriangle * triangles + kBytesPerLandVertex * static_cast<double>(boundary), limit,
               "meshing region " + rg.str() + " at --tolerance " + num(o.tolerance) + " m (up to " +
                   std::to_string(static_cast<long long>(triangles)) + " triangles; a larger --tolerance needs fewer)");
  CDT cdt;
  with_cgal(o.land + ": meshing the footprint", [&] { triangulate(cdt, footprint, o.tolerance); });
  const Top top = build_top(cdt);
  const std::vector<double> bottom = bottom_depths(top, pack, dem, rg, depth_max);
  // The top is pushed out by the largest sagitta: flat triangles stay above the surface.
  const Mesh mesh = assemble_mesh(top, bottom, top.reached);
  const Measures m = measure(mesh, top, bottom, rg, depth_max);

  std::filesystem::path out(o.out);
  AtomicFile file(out);
  file.write(glb ? encode_glb(mesh, kEarthRadius) : encode_ply(mesh));
  json d = document_head("ocast-proxy", "ocast-proxy");
  d.update({
      {"sources", sources},
      {"region", region_json(rg)},
      {"mesh",
       {{"path", out.filename().string()},
        {"sha256", sha256_file(file.temp_path().string())},
        {"format", glb ? "gltf-binary" : "ply-binary-little-endian"},
        {"vertices", mesh.vertices()},
        {"triangles", mesh.triangles()},
        {"top_triangles", top.tris.size()},
        {"bottom_triangles", top.tris.size()},
        {"wall_triangles", 2 * top.boundary.size()}}},
      {"earth_radius_m", kEarthRadius},
      {"depth_max_m", depth_max},
      {"tolerance_m", {{"requested", o.tolerance}, {"reached", top.reached}}},
      {"lift_m", mesh.lift_m},
      {"footprint_area_km2", m.area / 1e6},
      {"volume_m3", m.volume},
      {"shell_volume_m3", m.shell_volume},
      {"volume_ratio", m.volume / m.shell_volume},
      {"mean_ray_length_m", {{"proxy", m.mean_ray}, {"shell", depth_max + mesh.lift_m}}},
      {"land",
       {{"features", land.features},
        {"polygons", land.polygons},
        {"repaired", land.repaired},
        {"antimeridian_rings", land.antimeridian_rings},
        {"dropped_zero_area", land.dropped.size()},
        {"dropped_zero_area_names", first_names(land.dropped)},
        {"closed_lines", land.closed_lines},
        {"edge_closed_lines", land.edge_closed_lines},
        {"land_side", o.land_side},
        {"coast_margin_deg", coast_margin},
        {"joined_lines", land.joined_lines},
        {"simplify_deg", simplify_deg},
        {"vertices_in_region", land.vertices_in},
        {"vertices_kept", land.vertices_kept},
        {"open_lines", {{"count", land.open_lines.size()}, {"names", first_names(land.open_lines)}, {"area_deg2_if_closed", land.open_lines_area_deg2}}}}},
  });
  commit_with_descriptor(file, d, "ocast-proxy");
  std::cerr << "ocast-proxy: wrote " << o.out << " (" << mesh.triangles() << " triangles, " << mesh.vertices()
            << " vertices; footprint " << m.area / 1e6 << " km2; volume " << m.volume / m.shell_volume
            << " of the double shell; " << land.repaired << " polygon(s) repaired, " << land.dropped.size()
            << " zero-area polygon(s) dropped" << (land.dropped.empty() ? "" : " (" + names(land.dropped) + ")") << ", "
            << land.closed_lines << " closed LineString(s) used as rings, " << land.edge_closed_lines << " closed along the region's edge, " << land.open_lines.size() << " open LineString(s) skipped)\n";
  return d;
}

}  // namespace ocast
