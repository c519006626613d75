#include "planner/corridor/iris.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/corridor/trace.h"

namespace stride {
namespace {

// An obstacle waiting in the queue of (a): its key is a lower bound on its squared distance to the ellipse
// centre in ellipse coordinates until it is exact (closest >= 0), then the exact value.
struct Entry {
  double key;
  int index;
  int planes_checked;  // hyperplanes this obstacle is known not to be cut off by
  int closest;         // exact entries: their world closest point's index in `closest_points`, else -1
  bool operator>(const Entry& o) const { return key > o.key; }
};

bool cutOff(const ObstacleSet& obs, int i, const Vec2& a, double b) {
  if (a.dot(obs.circle_centers[i]) - obs.circle_radii[i] >= b) return true;
  for (const auto& v : obs.polygons[i].vertices)
    if (a.dot(v) < b) return false;
  return true;
}

// The obstacles of (a) not yet in the queue: none without an index (all are queued at the start), else those of
// the index in order of distance. `bound` is a lower bound on their keys.
struct Unqueued {
  std::optional<NearestObstacles> nearest;
  double sigma_max;
  double bound() const {
    if (!nearest || nearest->done()) return std::numeric_limits<double>::infinity();
    const double gap = nearest->gap() * (1 - 1e-9) / sigma_max;  // shrunk: rounding must not raise the bound
    return gap * gap;
  }
};

// When to stop queueing: every obstacle whose key exceeds stopKey() can only add a face that misses the polytope
// Q of the bounding box and the faces found so far, and so changes nothing after withoutRedundantFaces. A face
// from an obstacle at ellipse distance k is tangent to the ellipse scaled by k, {C u + d : |u| <= k}, and moved
// face_margin inwards; Q lies in the ellipse scaled by k_Q (the largest of its vertices' ellipse distances), and
// the two tangent lines are (k - k_Q) sigma_min >= (k - k_Q) |C^T a| apart, so k > k_Q + (face_margin + kGap) /
// sigma_min keeps that face at least kGap from Q.
struct StopRule {
  static constexpr double kGap = 1e-6;
  std::vector<Vec2> q;  // Q's vertices
  size_t planes_in_q = 0;
  double key = -1;

  double stopKey(const std::vector<std::pair<Vec2, double>>& planes, const Ellipse& e, const Eigen::Matrix2d& Cinv,
                 double sigma_min, double face_margin) {
    if (key >= 0 && planes_in_q == planes.size()) return key;
    for (; planes_in_q < planes.size(); ++planes_in_q)
      q = clipByHalfPlane(q, planes[planes_in_q].first, planes[planes_in_q].second - face_margin);
    double kq2 = 0;
    for (const Vec2& v : q) kq2 = std::max(kq2, (Cinv * (v - e.d)).squaredNorm());
    const double k = std::sqrt(kq2) + (face_margin + kGap) / sigma_min;
    return key = k * k;
  }
};

enum class Step { Done, CentreInObstacle, Tie };

// (a) of IRIS: the separating hyperplanes of ellipse e, obstacles taken in the order of their distance in
// ellipse coordinates. Exact distances are computed lazily: an obstacle whose lower bound (from its bounding
// circle and the largest semi-axis) already puts it behind a hyperplane is never transformed. With an index only
// the obstacles near the ellipse are queued (StopRule); the faces that survive withoutRedundantFaces are the same
// as without, in the same order, unless two obstacles are exactly as far: the queue over all obstacles orders
// them by its layout, which the index does not reproduce, so that case is reported (Tie) and redone without.
Step separatingHyperplanes(const ObstacleSet& obs, const ObstacleIndex* index, const Box2& bounds, const Ellipse& e,
                           double face_margin, std::vector<std::pair<Vec2, double>>& out) {
  const Eigen::Matrix2d Cinv = e.C.inverse();
  const Eigen::Matrix2d CinvTCinv = Cinv.transpose() * Cinv;
  const double half_trace = 0.5 * e.C.trace();
  const double sigma_max = half_trace + std::sqrt(std::max(0.0, half_trace * half_trace - e.C.determinant()));
  const double sigma_min = e.C.determinant() / sigma_max;
  std::vector<Entry> heap;
  auto entry = [&](int i) {
    double gap = std::max(0.0, (obs.circle_centers[i] - e.d).norm() - obs.circle_radii[i]) / sigma_max;
    return Entry{gap * gap, i, 0, -1};
  };
  Unqueued rest{std::nullopt, sigma_max};
  if (index) {
    rest.nearest.emplace(*index, e.d);
  } else {
    for (size_t i = 0; i < obs.polygons.size(); ++i) heap.push_back(entry(static_cast<int>(i)));
    std::make_heap(heap.begin(), heap.end(), std::greater<Entry>());
  }
  StopRule stop;
  stop.q = {bounds.min, Vec2(bounds.max.x(), bounds.min.y()), bounds.max, Vec2(bounds.min.x(), bounds.max.y())};
  std::vector<std::pair<Vec2, double>> planes;  // a.x >= b cuts an obstacle off (b without the margin)
  std::vector<Vec2> closest_points;
  ConvexPolygon local;
  while (true) {
    const double rest_bound = rest.bound();
    if (heap.empty() || heap.front().key >= rest_bound) {
      if (rest_bound == std::numeric_limits<double>::infinity()) break;  // nothing left
      const double lowest = heap.empty() ? rest_bound : std::min(heap.front().key, rest_bound);
      if (lowest > stop.stopKey(planes, e, Cinv, sigma_min, face_margin)) break;
      heap.push_back(entry(rest.nearest->next()));
      std::push_heap(heap.begin(), heap.end(), std::greater<Entry>());
      continue;
    }
    std::pop_heap(heap.begin(), heap.end(), std::greater<Entry>());
    Entry en = heap.back();
    heap.pop_back();
    bool excluded = false;
    for (size_t k = en.planes_checked; k < planes.size() && !excluded; ++k)
      excluded = cutOff(obs, en.index, planes[k].first, planes[k].second);
    if (excluded) continue;
    en.planes_checked = static_cast<int>(planes.size());
    if (en.closest < 0) {
      const auto& v = obs.polygons[en.index].vertices;
      local.vertices.resize(v.size());
      for (size_t k = 0; k < v.size(); ++k) local.vertices[k] = Cinv * (v[k] - e.d);
      const Vec2 u = closestPoint(local, Vec2::Zero());
      en.key = u.squaredNorm();
      en.closest = static_cast<int>(closest_points.size());
      closest_points.push_back(e.C * u + e.d);
      heap.push_back(en);
      std::push_heap(heap.begin(), heap.end(), std::greater<Entry>());
      continue;
    }
    if (en.key <= 0) return Step::CentreInObstacle;
    if (index && !heap.empty() && heap.front().key <= en.key) return Step::Tie;
    // Normal: gradient of |C^-1 (x - d)|^2 at the closest point x*, i.e. C^-T C^-1 (x* - d).
    const Vec2& x = closest_points[en.closest];
    const Vec2 a = (CinvTCinv * (x - e.d)).normalized();
    const double b = a.dot(x);
    out.push_back({a, b - face_margin});
    planes.push_back({a, b});
  }
  return Step::Done;
}

}  // namespace

std::optional<IrisResult> generatePolytope(const ObstacleSet& obs, const Vec2& seed, const IrisOptions& opt,
                                           CorridorObserver* observer, std::string* error,
                                           const ObstacleIndex* index) {
  const bool free = index ? index->pointFree(seed) : obs.pointFree(seed);
  if (!free || !obs.bounds.contains(seed, opt.seed_margin)) {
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
  std::vector<std::pair<Vec2, double>> faces;  // of one alternation, before redundant ones are removed
  for (int iter = 0; iter < opt.max_iterations; ++iter) {
    faces.clear();
    Step step = separatingHyperplanes(obs, index, obs.bounds, e, opt.face_margin, faces);
    if (step == Step::Tie) {
      faces.clear();
      step = separatingHyperplanes(obs, nullptr, obs.bounds, e, opt.face_margin, faces);
    }
    if (step == Step::CentreInObstacle) {
      if (error) *error = "an obstacle contains the ellipse centre";
      if (have_best) return best;
      return std::nullopt;
    }
    for (int f = 0; f < bounds.faces(); ++f) faces.push_back({bounds.P.row(f).transpose(), bounds.b(f)});
    HPolytope h;
    h.addFaces(faces);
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
