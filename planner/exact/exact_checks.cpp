#include "planner/exact/exact_checks.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>

namespace stride {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;
using Point = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;

struct ExactHalfPlane {
  FT a, b, c;  // a x + b y <= c
};

std::vector<ExactHalfPlane> halfPlanes(const HPolytope& h) {
  std::vector<ExactHalfPlane> out;
  for (int f = 0; f < h.faces(); ++f) out.push_back({FT(h.P(f, 0)), FT(h.P(f, 1)), FT(h.b(f))});
  return out;
}

std::vector<Point> clip(const std::vector<Point>& poly, const ExactHalfPlane& hp) {
  std::vector<Point> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Point& p = poly[i];
    const Point& q = poly[(i + 1) % n];
    FT sp = hp.a * p.x() + hp.b * p.y() - hp.c;
    FT sq = hp.a * q.x() + hp.b * q.y() - hp.c;
    if (!CGAL::is_positive(sp)) out.push_back(p);
    if ((CGAL::is_negative(sp) && CGAL::is_positive(sq)) || (CGAL::is_positive(sp) && CGAL::is_negative(sq))) {
      FT t = sp / (sp - sq);
      out.push_back(Point(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y())));
    }
  }
  // Drop repeated consecutive points.
  std::vector<Point> clean;
  for (const auto& p : out)
    if (clean.empty() || p != clean.back()) clean.push_back(p);
  while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
  return clean;
}

std::vector<Point> exactPolygon(const std::vector<ExactHalfPlane>& hps, std::vector<Point> poly) {
  for (const auto& hp : hps) {
    poly = clip(poly, hp);
    if (poly.size() < 3) return {};
  }
  return poly;
}

std::vector<Point> bigBox() {
  const double e = 1e7;
  return {Point(-e, -e), Point(e, -e), Point(e, e), Point(-e, e)};
}

std::vector<Point> exactPoints(const ConvexPolygon& poly) {
  std::vector<Point> pts;
  for (const auto& v : poly.vertices) {
    Point p(v.x(), v.y());
    if (pts.empty() || p != pts.back()) pts.push_back(p);
  }
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  return pts;
}

FT area(const std::vector<Point>& poly) {
  if (poly.size() < 3) return FT(0);
  FT a(0);
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const Point& p = poly[i];
    const Point& q = poly[(i + 1) % n];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return a / 2;
}

}  // namespace

double exactOverlapArea(const HPolytope& h, const ConvexPolygon& poly, bool* positive) {
  FT a = area(exactPolygon(halfPlanes(h), exactPoints(poly)));
  if (positive) *positive = CGAL::is_positive(a);
  return CGAL::to_double(a);
}

double exactOverlapArea(const HPolytope& a, const HPolytope& b, bool* positive) {
  auto hps = halfPlanes(a);
  auto hb = halfPlanes(b);
  hps.insert(hps.end(), hb.begin(), hb.end());
  FT ar = area(exactPolygon(hps, bigBox()));
  if (positive) *positive = CGAL::is_positive(ar);
  return CGAL::to_double(ar);
}

bool exactContains(const HPolytope& h, const Vec2& y, bool strict) {
  const FT x(y.x()), yy(y.y());
  for (const auto& hp : halfPlanes(h)) {
    FT s = hp.c - hp.a * x - hp.b * yy;
    if (strict ? !CGAL::is_positive(s) : CGAL::is_negative(s)) return false;
  }
  return true;
}

bool containsMinkowskiSum(const ConvexPolygon& outer, const ConvexPolygon& raw, double r) {
  auto o = exactPoints(outer);
  auto w = exactPoints(raw);
  const FT r2 = FT(r) * FT(r);
  for (size_t i = 0, n = o.size(); i < n; ++i) {
    const Point& p = o[i];
    const Point& q = o[(i + 1) % n];
    const FT ex = q.x() - p.x(), ey = q.y() - p.y();
    const FT len2 = ex * ex + ey * ey;
    for (const auto& v : w) {
      // cross(e, v - p) >= 0 (inner side of a CCW edge) and its square >= r^2 |e|^2 (distance >= r).
      FT cr = ex * (v.y() - p.y()) - ey * (v.x() - p.x());
      if (CGAL::is_negative(cr) || cr * cr < r2 * len2) return false;
    }
  }
  return true;
}

double exactUnionArea(const std::vector<HPolytope>& polytopes) {
  CGAL::Polygon_set_2<K> set;
  for (const auto& h : polytopes) {
    auto pts = exactPolygon(halfPlanes(h), bigBox());
    if (pts.size() < 3) continue;
    Polygon poly(pts.begin(), pts.end());
    if (poly.orientation() == CGAL::CLOCKWISE) poly.reverse_orientation();
    set.join(poly);
  }
  std::vector<CGAL::Polygon_with_holes_2<K>> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  FT total(0);
  for (const auto& pwh : parts) {
    total += pwh.outer_boundary().area();
    for (auto hole = pwh.holes_begin(); hole != pwh.holes_end(); ++hole) total += hole->area();  // holes are CW
  }
  return CGAL::to_double(total);
}

CorridorCheck checkCorridorExact(const Corridor& c, const std::vector<ConvexPolygon>& obstacles, const Vec2& start) {
  CorridorCheck chk;
  auto note = [&chk](const std::string& s) {
    if (chk.first_problem.empty()) chk.first_problem = s;
  };
  std::vector<Box2> boxes;
  for (const auto& o : obstacles) boxes.push_back(boundingBox(o.vertices));
  // Boxes more than 1e-6 m apart (the vertices of h in doubles are within rounding of the exact ones): no overlap.
  auto apart = [](const Box2& a, const Box2& b) {
    return a.min.x() > b.max.x() + 1e-6 || b.min.x() > a.max.x() + 1e-6 || a.min.y() > b.max.y() + 1e-6 ||
           b.min.y() > a.max.y() + 1e-6;
  };
  for (int i = 0; i < c.size(); ++i) {
    const HPolytope& h = c.polytopes[i].polytope;
    const Box2 hb = boundingBox(vertices(h));
    for (size_t o = 0; o < obstacles.size(); ++o) {
      if (apart(hb, boxes[o])) continue;
      bool pos = false;
      double a = exactOverlapArea(h, obstacles[o], &pos);
      if (pos) {
        chk.obstacle_free = false;
        chk.worst_obstacle_overlap = std::max(chk.worst_obstacle_overlap, a);
        note("H_" + std::to_string(i) + " overlaps inflated obstacle " + std::to_string(o));
      }
    }
    if (!exactContains(h, c.polytopes[i].seed, true)) {
      chk.seeds_inside = false;
      note("seed of H_" + std::to_string(i) + " is not strictly inside it");
    }
    if (i + 1 < c.size()) {
      bool pos = false;
      exactOverlapArea(h, c.polytopes[i + 1].polytope, &pos);
      if (!pos) {
        chk.connected = false;
        note("H_" + std::to_string(i) + " and H_" + std::to_string(i + 1) + " do not overlap");
      }
      const Vec2& w = c.waypoints[i];
      if (!exactContains(h, w, true) || !exactContains(c.polytopes[i + 1].polytope, w, true)) {
        chk.waypoints_inside = false;
        note("waypoint w_" + std::to_string(i + 1) + " is not strictly inside H_" + std::to_string(i) + " and H_" +
             std::to_string(i + 1));
      }
    }
  }
  if (c.empty() || c.waypoints.size() != c.polytopes.size()) {
    chk.waypoints_inside = false;
    note("corridor is empty or has the wrong number of waypoints");
    return chk;
  }
  if (!exactContains(c.polytopes.back().polytope, c.waypoints.back(), true)) {
    chk.waypoints_inside = false;
    note("goal is not strictly inside the last polytope");
  }
  if (!exactContains(c.polytopes.front().polytope, start, true)) {
    chk.start_inside = false;
    note("start is not strictly inside H_0");
  }
  return chk;
}

}  // namespace stride
