#include "planner/corridor/poly_fs_gen.h"

#include <optional>

#include "planner/corridor/trace.h"
#include "planner/geometry/chebyshev.h"

namespace stride {
namespace {

struct Builder {
  const ObstacleSet& obs;
  const ObstacleIndex* index;
  const CorridorOptions& opt;
  CorridorObserver* observer;
  CorridorResult res;
  int next_id = 0;

  struct Generated {
    CorridorPolytope poly;
    int id;
  };

  bool generate(const Vec2& seed, const std::string& why, Generated& out) {
    if (next_id >= opt.max_polytopes) {
      res.reason = "corridor needs more than max_polytopes = " + std::to_string(opt.max_polytopes) + " polytopes";
      return false;
    }
    if (observer) observer->seedChosen(seed, why);
    std::string err;
    auto iris = generatePolytope(obs, seed, opt.iris, observer, &err, index);
    ++res.iris_calls;
    if (!iris) {
      char buf[96];
      std::snprintf(buf, sizeof buf, " (seed [%.4f, %.4f])", seed.x(), seed.y());
      res.reason = "Generate_Polytopes failed: " + err + buf;
      return false;
    }
    out.poly = CorridorPolytope{iris->polytope, iris->ellipse, seed};
    out.id = next_id++;
    if (observer) observer->polytopeGenerated(out.id, seed, out.poly.polytope, out.poly.ellipse);
    return true;
  }

  std::optional<ChebyshevBall> chebyshev(const Generated& a, const Generated& b) {
    auto ball = chebyshevBall(a.poly.polytope, b.poly.polytope);
    if (observer) observer->chebyshevCenter(a.id, b.id, ball);
    return ball;
  }

  bool overlaps(const std::optional<ChebyshevBall>& ball) const {
    return ball && ball->radius >= opt.min_overlap_radius;
  }

  Generated last;  // the chain's last polytope

  // Appends g after `last`. A thin entry (radius in (0, min_overlap_radius)) first gets one more IRIS region
  // between them, seeded at the thin overlap's Chebyshev centre (free: it is inside both), when that region
  // overlaps both more widely than the thin overlap (beyond the paper); else the thin overlap stays, reported in
  // CorridorResult::thin_overlaps.
  void append(const Generated& g, std::optional<ChebyshevBall> entry) {
    if (entry && entry->radius < opt.min_overlap_radius && opt.widen_thin_overlaps) {
      const std::string reason = res.reason;
      Generated mid;
      if (generate(entry->center, "thin overlap of radius " + std::to_string(entry->radius) + ": one more region",
                   mid)) {
        const auto a = chebyshev(last, mid), b = chebyshev(mid, g);
        if (a && b && std::min(a->radius, b->radius) > entry->radius) {
          if (a->radius < opt.min_overlap_radius) res.thin_overlaps.push_back(res.corridor.size() - 1);
          appendOne(mid, a);
          entry = b;
        }
      }
      res.reason = reason;
    }
    if (entry && entry->radius < opt.min_overlap_radius) res.thin_overlaps.push_back(res.corridor.size() - 1);
    appendOne(g, entry);
  }

  void appendOne(const Generated& g, const std::optional<ChebyshevBall>& entry) {
    last = g;
    Corridor& c = res.corridor;
    if (entry) {
      c.waypoints.push_back(entry->center);
      c.overlap_radius.push_back(entry->radius);
    }
    c.polytopes.push_back(g.poly);
    if (observer)
      observer->chainAppended(c.size() - 1, g.id, entry ? std::optional<Vec2>(entry->center) : std::nullopt);
  }

  // Intersecting_Polytopes(H_i1, p_j1, H_i2, p_j2) (Alg. 1 lines 19-35); appends the returned pairs.
  bool intersecting(const Generated& h1, const Vec2& p1, const Generated& h2, const Vec2& p2) {
    auto w_new = chebyshev(h1, h2);  // line 20
    if (overlaps(w_new)) {            // line 31
      append(h2, w_new);
      return true;
    }
    Generated hl = h1;  // line 22: H^0 = H_i1, p^0 = p_j1
    Vec2 pl = p1;
    for (int l = 0; l < opt.max_bridge_polytopes; ++l) {  // line 23
      const double s = exitParameter(hl.poly.polytope, pl, p2);
      if (s >= 1.0) {
        // p_j2 already lies in H^l: accept the (thin) overlap with H_i2 rather than loop.
        if (!w_new || !(w_new->radius > 0)) {
          res.reason = "Intersecting_Polytopes: polytopes meet without overlap";
          return false;
        }
        break;
      }
      const Vec2 q = pl + s * (p2 - pl);  // line 24: Poly_Line_Intersect(H^l, p^l, p_j2)
      if (observer) observer->lineIntersect(hl.id, pl, p2, q);
      if (l > 0 && (q - pl).norm() < 1e-9) {
        res.reason = "Intersecting_Polytopes stalled: the seed segment makes no progress";
        return false;
      }
      Generated next;
      if (!generate(q, "Poly_Line_Intersect point p^" + std::to_string(l + 1) + " (Alg. 1 line 25)", next))
        return false;
      auto w = chebyshev(hl, next);  // line 26
      if (!w || !(w->radius > 0)) {
        res.reason = "Intersecting_Polytopes: bridging polytope does not overlap its predecessor";
        return false;
      }
      append(next, w);
      w_new = chebyshev(next, h2);  // line 27
      hl = next;
      pl = q;
      if (overlaps(w_new)) break;
      if (l + 1 == opt.max_bridge_polytopes) {
        res.reason = "Intersecting_Polytopes needed more than max_bridge_polytopes = " +
                     std::to_string(opt.max_bridge_polytopes);
        return false;
      }
    }
    if (!w_new || !(w_new->radius > 0)) {
      res.reason = "Intersecting_Polytopes: no overlap with the next polytope";
      return false;
    }
    append(h2, w_new);  // line 30
    return true;
  }

  bool run(const std::vector<Vec2>& path) {
    if (path.size() < 2) {
      res.reason = "seed path needs at least the start and the goal";
      return false;
    }
    res.corridor.seed_path = path;
    if (observer) observer->seedPath(path);
    Generated cur;
    if (!generate(path[0], "H_0 = Generate_Polytopes(W^s, y0) (Alg. 1 line 2)", cur)) return false;
    append(cur, std::nullopt);  // line 3
    const double inside = opt.iris.seed_margin;
    for (size_t j = 1; j < path.size(); ++j) {  // line 5-16, p_{K+1} = w_g
      if (cur.poly.polytope.margin(path[j]) > inside) continue;  // line 7
      Generated hnew;
      if (!generate(path[j], "seed path point p_" + std::to_string(j) + " not in H_i (Alg. 1 line 10)", hnew))
        return false;
      if (!intersecting(cur, path[j - 1], hnew, path[j])) return false;  // lines 11-12
      cur = hnew;                                                        // line 14
    }
    res.corridor.waypoints.push_back(path.back());  // w_M = w_g
    return true;
  }
};

}  // namespace

CorridorResult polyFsGen(const ObstacleSet& obstacles, const std::vector<Vec2>& seed_path,
                         const CorridorOptions& options, CorridorObserver* observer) {
  std::optional<ObstacleIndex> index;
  if (static_cast<int>(obstacles.polygons.size()) >= options.index_min_obstacles) index.emplace(obstacles);
  Builder b{obstacles, index ? &*index : nullptr, options, observer, {}, 0};
  b.res.ok = b.run(seed_path);
  if (observer) observer->finished(b.res.ok, b.res.ok ? "corridor of " + std::to_string(b.res.corridor.size()) +
                                                             " polytopes"
                                                       : b.res.reason);
  return std::move(b.res);
}

}  // namespace stride
