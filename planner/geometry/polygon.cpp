#include "planner/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>

namespace stride {
namespace {

double scaleOf(const std::vector<Vec2>& v) {
  double s = 1.0;
  for (const auto& p : v) s = std::max({s, std::abs(p.x()), std::abs(p.y())});
  return s;
}

// Proper or touching intersection of segments ab and cd.
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps) {
  double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  auto onSeg = [eps](const Vec2& p, const Vec2& q, const Vec2& r, double cr) {
    return std::abs(cr) <= eps && r.x() >= std::min(p.x(), q.x()) - eps && r.x() <= std::max(p.x(), q.x()) + eps &&
           r.y() >= std::min(p.y(), q.y()) - eps && r.y() <= std::max(p.y(), q.y()) + eps;
  };
  return onSeg(a, b, c, d1) || onSeg(a, b, d, d2) || onSeg(c, d, a, d3) || onSeg(c, d, b, d4);
}

}  // namespace

double signedArea(const std::vector<Vec2>& v) {
  double a = 0;
  for (size_t i = 0, n = v.size(); i < n; ++i) a += cross(v[i], v[(i + 1) % n]);
  return 0.5 * a;
}

// Repeatedly removes the first vertex (in order) collinear with its neighbours, until none is or three are left:
// a vertex's collinearity changes only when a neighbour goes, so the candidates are its neighbours, taken
// smallest position first (O(n log n); the first collinear vertex is always the smallest candidate).
ConvexPolygon simplified(const ConvexPolygon& poly) {
  const double s = scaleOf(poly.vertices);
  std::vector<Vec2> v;
  for (const auto& p : poly.vertices)
    if (v.empty() || (p - v.back()).norm() > 1e-12 * s) v.push_back(p);
  while (v.size() > 1 && (v.front() - v.back()).norm() <= 1e-12 * s) v.pop_back();
  const int n = static_cast<int>(v.size());
  if (n <= 3) return ConvexPolygon{v};
  std::vector<int> prev(n), next(n);
  std::vector<char> alive(n, 1);
  std::priority_queue<int, std::vector<int>, std::greater<int>> candidates;
  for (int i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n, candidates.push(i);
  int left = n;
  while (left > 3 && !candidates.empty()) {
    const int i = candidates.top();
    candidates.pop();
    if (!alive[i] || std::abs(cross(v[i] - v[prev[i]], v[next[i]] - v[i])) > 1e-12 * s * s) continue;
    alive[i] = 0, --left;
    next[prev[i]] = next[i], prev[next[i]] = prev[i];
    candidates.push(prev[i]), candidates.push(next[i]);
  }
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i)
    if (alive[i]) out.push_back(v[i]);
  return ConvexPolygon{out};
}

namespace {

constexpr size_t kPairwiseVertices = 64;   // up to this many vertices: every pair of edges is tested
constexpr size_t kDiagnoseVertices = 2048; // a larger polygon that fails the linear test is diagnosed by pairs too

// The pairwise test: O(n^2) in the vertices.
std::optional<std::string> pairwiseProblem(const std::vector<Vec2>& vertices) {
  const double s = scaleOf(vertices);
  const double eps = 1e-12 * s * s;
  // Distinct points, non-collinear.
  std::vector<Vec2> distinct;
  for (const auto& p : vertices) {
    bool seen = false;
    for (const auto& q : distinct) seen = seen || (p - q).norm() <= 1e-12 * s;
    if (!seen) distinct.push_back(p);
  }
  bool noncollinear = false;
  for (size_t i = 2; i < distinct.size() && !noncollinear; ++i)
    noncollinear = std::abs(cross(distinct[1] - distinct[0], distinct[i] - distinct[0])) > eps;
  if (distinct.size() < 3 || !noncollinear)
    return std::string("degenerate polygon: fewer than 3 distinct non-collinear points");

  // Consecutive repeats removed for the edge tests.
  std::vector<Vec2> v;
  for (const auto& p : vertices)
    if (v.empty() || (p - v.back()).norm() > 1e-12 * s) v.push_back(p);
  while (v.size() > 1 && (v.front() - v.back()).norm() <= 1e-12 * s) v.pop_back();
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segmentsIntersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n], eps))
        return std::string("self-intersecting polygon: edge ") + std::to_string(i) + " crosses edge " +
               std::to_string(j);
    }
  // Adjacent edges folding back onto each other also self-intersect.
  for (size_t i = 0; i < n; ++i) {
    Vec2 e0 = v[i] - v[(i + n - 1) % n], e1 = v[(i + 1) % n] - v[i];
    if (std::abs(cross(e0, e1)) <= eps && e0.dot(e1) < 0)
      return std::string("self-intersecting polygon: edges fold back at vertex ") + std::to_string(i);
  }
  if (signedArea(v) < 0) return std::string("clockwise polygon: vertices must be counter-clockwise");
  for (size_t i = 0; i < n; ++i) {
    Vec2 e0 = v[i] - v[(i + n - 1) % n], e1 = v[(i + 1) % n] - v[i];
    if (cross(e0, e1) < -eps) return std::string("non-convex polygon: reflex vertex ") + std::to_string(i);
  }
  return std::nullopt;
}

// The linear test: consecutive repeats removed, every turn to the left or straight (no fold-back), and the turns
// adding up to one full turn. A closed polyline with these turns is a convex polygon traversed once
// counter-clockwise (its tangent turns monotonically through 2 pi), so it cannot cross itself.
std::optional<std::string> linearProblem(const std::vector<Vec2>& vertices) {
  const double s = scaleOf(vertices);
  const double eps = 1e-12 * s * s;
  std::vector<Vec2> v;
  for (const auto& p : vertices)
    if (v.empty() || (p - v.back()).norm() > 1e-12 * s) v.push_back(p);
  while (v.size() > 1 && (v.front() - v.back()).norm() <= 1e-12 * s) v.pop_back();
  const size_t n = v.size();
  if (n < 3) return std::string("degenerate polygon: fewer than 3 distinct non-collinear points");
  if (signedArea(v) < 0) return std::string("clockwise polygon: vertices must be counter-clockwise");
  double turning = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e0 = v[i] - v[(i + n - 1) % n], e1 = v[(i + 1) % n] - v[i];
    const double c = cross(e0, e1);
    if (c < -eps) return std::string("non-convex polygon: reflex vertex ") + std::to_string(i);
    if (std::abs(c) <= eps && e0.dot(e1) < 0)
      return std::string("self-intersecting polygon: edges fold back at vertex ") + std::to_string(i);
    turning += std::atan2(c, e0.dot(e1));
  }
  const double turns = turning / (2 * M_PI);
  if (std::abs(turns - 1) > 1e-6) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "self-intersecting polygon: its edges turn %.3g times around", turns);
    return std::string(buf);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> polygonProblem(const std::vector<Vec2>& vertices) {
  if (vertices.size() <= kPairwiseVertices) return pairwiseProblem(vertices);
  auto problem = linearProblem(vertices);
  if (problem && vertices.size() <= kDiagnoseVertices) return pairwiseProblem(vertices);
  return problem;
}

std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

Box2 boundingBox(const std::vector<Vec2>& points) {
  Box2 b{points.front(), points.front()};
  for (const auto& p : points) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  return b;
}

bool contains(const ConvexPolygon& poly, const Vec2& p, double tol) {
  const auto& v = poly.vertices;
  for (size_t i = 0, n = v.size(); i < n; ++i) {
    Vec2 e = v[(i + 1) % n] - v[i];
    double len = e.norm();
    if (len == 0) continue;
    if (cross(e, p - v[i]) / len < -tol) return false;
  }
  return true;
}

Vec2 closestPoint(const ConvexPolygon& poly, const Vec2& p) {
  if (contains(poly, p)) return p;
  const auto& v = poly.vertices;
  Vec2 best = v[0];
  double bestd = (p - best).squaredNorm();
  for (size_t i = 0, n = v.size(); i < n; ++i) {
    Vec2 a = v[i], e = v[(i + 1) % n] - a;
    double l2 = e.squaredNorm();
    double t = l2 > 0 ? std::clamp((p - a).dot(e) / l2, 0.0, 1.0) : 0.0;
    Vec2 q = a + t * e;
    double d = (p - q).squaredNorm();
    if (d < bestd) bestd = d, best = q;
  }
  return best;
}

bool segmentIntersects(const ConvexPolygon& poly, const Box2& box, const Vec2& p, const Vec2& q) {
  if (std::max(p.x(), q.x()) < box.min.x() || std::min(p.x(), q.x()) > box.max.x() ||
      std::max(p.y(), q.y()) < box.min.y() || std::min(p.y(), q.y()) > box.max.y())
    return false;
  const auto& v = poly.vertices;
  const size_t n = v.size();
  // Polygon edge normals (outward for CCW): the segment lies entirely outside one edge -> disjoint.
  for (size_t i = 0; i < n; ++i) {
    Vec2 e = v[(i + 1) % n] - v[i];
    if (cross(e, p - v[i]) < 0 && cross(e, q - v[i]) < 0) return false;
  }
  // Segment normal: all polygon vertices strictly on one side -> disjoint.
  Vec2 d = q - p;
  bool pos = false, neg = false;
  for (const auto& w : v) {
    double c = cross(d, w - p);
    if (c >= 0) pos = true;
    if (c <= 0) neg = true;
  }
  return pos && neg;
}

std::vector<Vec2> clipByHalfPlane(const std::vector<Vec2>& poly, const Vec2& a, double b) {
  std::vector<Vec2> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    double sp = a.dot(p) - b, sq = a.dot(q) - b;
    if (sp <= 0) out.push_back(p);
    if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

}  // namespace stride
