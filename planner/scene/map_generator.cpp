#include "planner/scene/map_generator.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>
#include <stdexcept>
#include <cstdlib>
#include <cstdio>

#include "planner/geometry/inflate.h"

namespace stride {
namespace {

// Rasterizes convex polygons onto a grid of cell centres; marks[i] = true where covered.
struct Grid {
  double cell;
  int n;
  Box2 box;
  std::vector<unsigned char> marks;
  Grid(const Box2& b, double c) : cell(c), n(static_cast<int>(std::ceil(b.size().x() / c))), box(b),
                                  marks(static_cast<size_t>(n) * n, 0) {}
  Vec2 centre(int i, int j) const { return box.min + Vec2((i + 0.5) * cell, (j + 0.5) * cell); }
  void fill(const ConvexPolygon& poly) {
    Box2 bb = boundingBox(poly.vertices);
    int i0 = std::max(0, static_cast<int>(std::floor((bb.min.x() - box.min.x()) / cell)));
    int i1 = std::min(n - 1, static_cast<int>(std::ceil((bb.max.x() - box.min.x()) / cell)));
    int j0 = std::max(0, static_cast<int>(std::floor((bb.min.y() - box.min.y()) / cell)));
    int j1 = std::min(n - 1, static_cast<int>(std::ceil((bb.max.y() - box.min.y()) / cell)));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        if (contains(poly, centre(i, j))) marks[static_cast<size_t>(i) * n + j] = 1;
  }
};

ConvexPolygon clipToBox(const ConvexPolygon& p, const Box2& b) {
  std::vector<Vec2> v = p.vertices;
  v = clipByHalfPlane(v, Vec2(1, 0), b.max.x());
  v = clipByHalfPlane(v, Vec2(-1, 0), -b.min.x());
  v = clipByHalfPlane(v, Vec2(0, 1), b.max.y());
  v = clipByHalfPlane(v, Vec2(0, -1), -b.min.y());
  return ConvexPolygon{v};
}

// A shape of unit area around the origin, CCW.
std::vector<Vec2> unitShape(MapType type, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Vec2> v;
  if (type == MapType::Poly) {
    // 3..8 vertices on a random ellipse (always in convex position), at evenly spaced angles with jitter so
    // that no vertex angles cluster into slivers.
    int k = 3 + static_cast<int>(U(rng) * 6);
    double ax = 1.0, ay = 0.5 + 0.5 * U(rng), rot = U(rng) * 2 * M_PI, phase = U(rng) * 2 * M_PI;
    for (int i = 0; i < k; ++i) {
      double a = phase + 2 * M_PI * (i + 0.6 * (U(rng) - 0.5)) / k;
      Vec2 p(ax * std::cos(a), ay * std::sin(a));
      v.push_back(Vec2(std::cos(rot) * p.x() - std::sin(rot) * p.y(), std::sin(rot) * p.x() + std::cos(rot) * p.y()));
    }
  } else {
    double aspect = 0.3 + 0.7 * U(rng);
    double w = std::sqrt(aspect), h = 1.0 / w;
    if (U(rng) < 0.5) std::swap(w, h);
    v = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
    if (type == MapType::RotRect) {
      double rot = U(rng) * M_PI;
      for (auto& p : v)
        p = Vec2(std::cos(rot) * p.x() - std::sin(rot) * p.y(), std::sin(rot) * p.x() + std::cos(rot) * p.y());
    }
  }
  double a = std::abs(signedArea(v));
  if (a < 1e-9) return unitShape(type, rng);
  for (auto& p : v) p /= std::sqrt(a);
  return v;
}

struct Template {
  std::vector<Vec2> shape;  // unit area
  Vec2 centre;
  double area_factor;       // relative size
};

double distanceTo(const ConvexPolygon& p, const Vec2& x) { return (closestPoint(p, x) - x).norm(); }

std::vector<ConvexPolygon> realize(const std::vector<Template>& ts, double scale, const Box2& box,
                                   const MapGenOptions& opt) {
  std::vector<ConvexPolygon> out;
  for (const auto& t : ts) {
    const double s = std::sqrt(scale * t.area_factor);
    // An obstacle too close to start or goal is pushed radially away from it in 0.25 m steps.
    Vec2 centre = t.centre;
    ConvexPolygon p;
    for (int tries = 0; tries < 200; ++tries) {
      p.vertices.clear();
      for (const auto& q : t.shape) p.vertices.push_back(centre + s * q);
      p = simplified(clipToBox(p, box));
      if (p.vertices.size() < 3) break;
      const double ds = distanceTo(p, opt.start), dg = distanceTo(p, opt.goal);
      if (ds >= opt.keepout && dg >= opt.keepout) break;
      const Vec2& from = ds < opt.keepout ? opt.start : opt.goal;
      Vec2 dir = centre - from;
      centre += 0.25 * (dir.norm() > 1e-9 ? dir.normalized() : Vec2(1, 0).eval());
    }
    if (p.vertices.size() < 3 || distanceTo(p, opt.start) < opt.keepout || distanceTo(p, opt.goal) < opt.keepout)
      continue;
    for (auto& v : p.vertices) v = Vec2(std::round(v.x() * 1000) / 1000, std::round(v.y() * 1000) / 1000);
    p = simplified(p);
    if (p.vertices.size() >= 3 && !polygonProblem(p.vertices) && std::abs(signedArea(p.vertices)) > 0.05)
      out.push_back(p);
  }
  return out;
}

}  // namespace

const char* toString(MapType t) {
  switch (t) {
    case MapType::Rect: return "rect";
    case MapType::RotRect: return "rotrect";
    case MapType::Poly: return "poly";
  }
  return "rect";
}

double coverageFraction(const Scene& s, double cell) {
  Grid g(s.workspace, cell);
  for (const auto& o : s.static_obstacles) g.fill(o);
  size_t covered = std::count(g.marks.begin(), g.marks.end(), 1);
  return static_cast<double>(covered) / g.marks.size();
}

std::vector<Vec2> passageRoute(const Scene& s, double clearance, double cell) {
  Grid g(s.workspace, cell);
  for (const auto& o : s.static_obstacles) g.fill(inflate(o, clearance));
  auto idx = [&](const Vec2& p) {
    int i = std::clamp(static_cast<int>((p.x() - s.workspace.min.x()) / cell), 0, g.n - 1);
    int j = std::clamp(static_cast<int>((p.y() - s.workspace.min.y()) / cell), 0, g.n - 1);
    return std::make_pair(i, j);
  };
  auto free = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= g.n || j >= g.n) return false;
    if (g.marks[static_cast<size_t>(i) * g.n + j]) return false;
    return s.workspace.contains(g.centre(i, j), clearance);
  };
  auto [si, sj] = idx(s.start);
  auto [gi, gj] = idx(s.goal);
  if (!free(si, sj) || !free(gi, gj)) return {};
  const size_t none = g.marks.size(), source = static_cast<size_t>(si) * g.n + sj;
  std::vector<size_t> parent(g.marks.size(), none);  // breadth-first tree; the source is its own parent
  std::queue<std::pair<int, int>> q;
  q.push({si, sj});
  parent[source] = source;
  while (!q.empty()) {
    auto [i, j] = q.front();
    q.pop();
    if (i == gi && j == gj) {
      std::vector<Vec2> route{s.goal};
      for (size_t c = parent[static_cast<size_t>(i) * g.n + j]; c != source; c = parent[c])
        route.push_back(g.centre(static_cast<int>(c / g.n), static_cast<int>(c % g.n)));
      route.push_back(s.start);
      std::reverse(route.begin(), route.end());
      return route;
    }
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      int a = i + di[k], b = j + dj[k];
      if (!free(a, b) || parent[static_cast<size_t>(a) * g.n + b] != none) continue;
      parent[static_cast<size_t>(a) * g.n + b] = static_cast<size_t>(i) * g.n + j;
      q.push({a, b});
    }
  }
  return {};
}

bool passable(const Scene& s, double clearance, double cell) { return !passageRoute(s, clearance, cell).empty(); }

Scene generateMap(MapType type, int count, int index, unsigned seed, const MapGenOptions& opt) {
  std::seed_seq seq{seed, static_cast<unsigned>(type), static_cast<unsigned>(count), static_cast<unsigned>(index)};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> U(0, 1);
  const Box2 box{{0, 0}, {opt.size, opt.size}};
  Scene s;
  char name[64];
  std::snprintf(name, sizeof name, "%s-%d-%03d", toString(type), count, index);
  s.name = name;
  s.workspace = box;
  s.robot_radius = opt.robot_radius;
  s.start = opt.start;
  s.goal = opt.goal;
  for (int attempt = 0; attempt < opt.max_attempts; ++attempt) {
    std::vector<Template> ts;
    for (int i = 0; i < count; ++i) {
      Template t;
      t.shape = unitShape(type, rng);
      t.centre = Vec2(U(rng) * opt.size, U(rng) * opt.size);
      t.area_factor = 0.3 + 1.4 * U(rng);  // sizes vary by a factor of about 6
      ts.push_back(t);
    }
    // Bisection on the common area scale for the target coverage.
    double lo = 0.0, hi = 6.0 * opt.size * opt.size / count;
    double cov = 0;
    for (int it = 0; it < 30; ++it) {
      double mid = 0.5 * (lo + hi);
      s.static_obstacles = realize(ts, mid, box, opt);
      cov = coverageFraction(s, 0.2);
      if (std::abs(cov - opt.coverage) <= opt.coverage_tolerance / 2) break;
      (cov < opt.coverage ? lo : hi) = mid;
    }
    cov = coverageFraction(s);
    if (std::abs(cov - opt.coverage) > opt.coverage_tolerance) continue;
    if (static_cast<int>(s.static_obstacles.size()) != count) continue;
    if (!passable(s, opt.passage_clearance)) continue;
    return s;
  }
  throw std::runtime_error("gen-maps: no passable map " + s.name + " in " + std::to_string(opt.max_attempts) +
                           " attempts");
}

}  // namespace stride
