#include "planner/geometry/hpolytope.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry/polygon.h"

namespace stride {

void HPolytope::addFace(const Vec2& a, double c) {
  const double n = a.norm();
  addUnitFace(a / n, c / n);
}

void HPolytope::addFaces(const std::vector<std::pair<Vec2, double>>& faces) {
  const int l = this->faces();
  P.conservativeResize(l + static_cast<int>(faces.size()), 2);
  b.conservativeResize(l + static_cast<int>(faces.size()));
  for (size_t k = 0; k < faces.size(); ++k) {
    const double n = faces[k].first.norm();
    P.row(l + k) = (faces[k].first / n).transpose();
    b(l + k) = faces[k].second / n;
  }
}

void HPolytope::addUnitFace(const Vec2& a, double c) {
  const int l = faces();
  P.conservativeResize(l + 1, 2);
  b.conservativeResize(l + 1);
  P.row(l) = a.transpose();
  b(l) = c;
}

double HPolytope::margin(const Vec2& y) const {
  if (faces() == 0) return std::numeric_limits<double>::infinity();
  return (b - P * y).minCoeff();
}

HPolytope boxPolytope(const Box2& box) {
  HPolytope h;
  h.addFace(Vec2(1, 0), box.max.x());
  h.addFace(Vec2(-1, 0), -box.min.x());
  h.addFace(Vec2(0, 1), box.max.y());
  h.addFace(Vec2(0, -1), -box.min.y());
  return h;
}

namespace {

// Clips the big box by every face, remembering which face made each edge (-1: the box).
struct TaggedPolygon {
  std::vector<Vec2> v;
  std::vector<int> edge_face;  // edge i runs v[i] -> v[i+1]
};

TaggedPolygon clipAll(const HPolytope& h, double extent) {
  TaggedPolygon poly;
  poly.v = {Vec2(-extent, -extent), Vec2(extent, -extent), Vec2(extent, extent), Vec2(-extent, extent)};
  poly.edge_face = {-1, -1, -1, -1};
  TaggedPolygon out;  // reused: one allocation per vector, not per face
  for (int f = 0; f < h.faces() && !poly.v.empty(); ++f) {
    const Vec2 a = h.P.row(f).transpose();
    const double c = h.b(f);
    out.v.clear();
    out.edge_face.clear();
    const size_t n = poly.v.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& p = poly.v[i];
      const Vec2& q = poly.v[(i + 1) % n];
      double sp = a.dot(p) - c, sq = a.dot(q) - c;
      if (sp <= 0) {
        out.v.push_back(p);
        // p exactly on the line and q beyond it: the edge leaving p now runs along face f.
        out.edge_face.push_back(sp == 0 && sq > 0 ? f : poly.edge_face[i]);
      }
      if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) {
        out.v.push_back(p + (sp / (sp - sq)) * (q - p));
        // Leaving (sp<0, sq>0): the next edge runs along face f. Entering: continues the old edge.
        out.edge_face.push_back(sp < 0 ? f : poly.edge_face[i]);
      }
    }
    std::swap(poly, out);
    if (poly.v.size() < 3) poly.v.clear(), poly.edge_face.clear();
  }
  // The clipped points carry errors of order eps * extent (they are interpolated along edges of the big box);
  // recompute each vertex between two faces as the intersection of their lines, accurate to eps * |vertex|.
  for (size_t i = 0, n = poly.v.size(); i < n; ++i) {
    const int f1 = poly.edge_face[(i + n - 1) % n], f2 = poly.edge_face[i];
    if (f1 < 0 || f2 < 0 || f1 == f2) continue;
    const Vec2 a1 = h.P.row(f1).transpose(), a2 = h.P.row(f2).transpose();
    const double det = cross(a1, a2);
    if (std::abs(det) < 1e-9) continue;  // nearly parallel: keep the clipped point
    poly.v[i] = Vec2(h.b(f1) * a2.y() - h.b(f2) * a1.y(), a1.x() * h.b(f2) - a2.x() * h.b(f1)) / det;
  }
  return poly;
}

}  // namespace

std::vector<Vec2> vertices(const HPolytope& h, double extent) {
  auto poly = clipAll(h, extent);
  if (polygonArea(poly.v) <= 0) return {};
  return poly.v;
}

HPolytope withoutRedundantFaces(const HPolytope& h, double extent) {
  auto poly = clipAll(h, extent);
  std::vector<bool> keep(h.faces(), false);
  double scale = 1.0;
  for (const auto& p : poly.v) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  for (size_t i = 0, n = poly.v.size(); i < n; ++i) {
    int f = poly.edge_face[i];
    if (f >= 0 && (poly.v[(i + 1) % n] - poly.v[i]).norm() > 1e-12 * scale) keep[f] = true;
  }
  std::vector<std::pair<Vec2, double>> kept;
  for (int f = 0; f < h.faces(); ++f)
    if (keep[f]) kept.push_back({h.P.row(f).transpose(), h.b(f)});
  HPolytope out;
  out.addFaces(kept);
  return out;
}

double polygonArea(const std::vector<Vec2>& v) { return v.size() < 3 ? 0.0 : signedArea(v); }

double exitParameter(const HPolytope& h, const Vec2& p1, const Vec2& p2) {
  const Vec2 d = p2 - p1;
  double s = 1.0;
  for (int f = 0; f < h.faces(); ++f) {
    double rate = h.P.row(f).dot(d);
    if (rate <= 0) continue;
    double slack = h.b(f) - h.P.row(f).dot(p1);
    s = std::min(s, std::max(0.0, slack / rate));
  }
  return s;
}

}  // namespace stride
