#include "planner/corridor/iris.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "planner/corridor/trace.h"

namespace stride {
namespace {

struct Candidate {
  double dist2;   // squared distance to the origin in ellipse coordinates
  Vec2 closest;   // closest point in world coordinates
  int index;
};

bool cutOff(const ConvexPolygon& poly, const Box2& box, const Vec2& a, double b) {
  // Fast accept via the box corners, exact via the vertices.
  const Vec2 corners[4] = {box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}};
  bool all = true;
  for (const auto& c : corners) all = all && a.dot(c) >= b;
  if (all) return true;
  for (const auto& v : poly.vertices)
    if (a.dot(v) < b) return false;
  return true;
}

// (a) of IRIS: the separating hyperplanes of ellipse e. Returns false if an obstacle contains the ellipse centre.
bool separatingHyperplanes(const ObstacleSet& obs, const Ellipse& e, double face_margin, HPolytope& out,
                           std::vector<int>* order_used) {
  const Eigen::Matrix2d Cinv = e.C.inverse();
  std::vector<Candidate> cands;
  cands.reserve(obs.polygons.size());
  ConvexPolygon local;
  for (size_t i = 0; i < obs.polygons.size(); ++i) {
    const auto& v = obs.polygons[i].vertices;
    local.vertices.resize(v.size());
    for (size_t k = 0; k < v.size(); ++k) local.vertices[k] = Cinv * (v[k] - e.d);
    Vec2 u = closestPoint(local, Vec2::Zero());
    cands.push_back({u.squaredNorm(), e.C * u + e.d, static_cast<int>(i)});
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.dist2 < b.dist2; });
  std::vector<bool> excluded(obs.polygons.size(), false);
  const Eigen::Matrix2d CinvTCinv = Cinv.transpose() * Cinv;
  for (const auto& c : cands) {
    if (excluded[c.index]) continue;
    if (c.dist2 <= 0) return false;
    // Normal: gradient of |C^-1 (x - d)|^2 at x*, i.e. C^-T C^-1 (x* - d).
    Vec2 a = CinvTCinv * (c.closest - e.d);
    a.normalize();
    const double b = a.dot(c.closest) - face_margin;
    out.addFace(a, b);
    if (order_used) order_used->push_back(c.index);
    excluded[c.index] = true;
    for (const auto& other : cands)
      if (!excluded[other.index] &&
          cutOff(obs.polygons[other.index], obs.boxes[other.index], a, b + face_margin))
        excluded[other.index] = true;
  }
  return true;
}

}  // namespace

std::optional<IrisResult> generatePolytope(const ObstacleSet& obs, const Vec2& seed, const IrisOptions& opt,
                                           CorridorObserver* observer, std::string* error) {
  if (!obs.pointFree(seed) || !obs.bounds.contains(seed, opt.seed_margin)) {
    if (error) *error = "seed point is not in the free space";
    return std::nullopt;
  }
  const HPolytope bounds = boxPolytope(obs.bounds);
  Ellipse e;
  e.C = opt.initial_radius * Eigen::Matrix2d::Identity();
  e.d = seed;
  IrisResult best;
  bool have_best = false;
  double best_det = e.C.determinant();
  for (int iter = 0; iter < opt.max_iterations; ++iter) {
    HPolytope h;
    std::vector<int> used;
    if (!separatingHyperplanes(obs, e, opt.face_margin, h, observer ? &used : nullptr)) {
      if (error) *error = "an obstacle contains the ellipse centre";
      if (have_best) return best;
      return std::nullopt;
    }
    for (int f = 0; f < bounds.faces(); ++f) h.addFace(bounds.P.row(f).transpose(), bounds.b(f));
    h = withoutRedundantFaces(h);
    const bool contains_seed = h.margin(seed) > opt.seed_margin;
    if (!contains_seed && have_best) {
      best.stopped_for_containment = true;
      if (observer) observer->irisIteration(iter, e, h, std::nullopt, false);
      return best;
    }
    auto mvie = maximumVolumeInscribedEllipse(h, e, opt.mvie);
    if (observer) observer->irisIteration(iter, e, h, mvie ? std::optional<Ellipse>(mvie->ellipse) : std::nullopt,
                                          contains_seed);
    if (!mvie) {
      if (error) *error = "polytope has no interior";
      if (have_best) return best;
      return std::nullopt;
    }
    if (!contains_seed) {
      // The very first polytope lost the seed: the seed is within seed_margin of an obstacle.
      if (error) *error = "seed point is too close to an obstacle";
      return std::nullopt;
    }
    best.polytope = h;
    best.ellipse = mvie->ellipse;
    best.iterations = iter + 1;
    have_best = true;
    const double det = mvie->ellipse.C.determinant();
    const bool insufficient_progress = (det - best_det) / best_det < opt.termination_threshold;
    best_det = det;
    e = mvie->ellipse;
    if (insufficient_progress) break;
  }
  return best;
}

}  // namespace stride
