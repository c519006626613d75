#include "planner/corridor/seed_clearance.h"

#include <algorithm>
#include <cmath>

namespace stride {

double clearance(const ObstacleIndex& index, const Vec2& p) {
  const ObstacleSet& obs = index.obstacles();
  if (!index.pointFree(p)) return 0;
  double best = std::min({p.x() - obs.bounds.min.x(), obs.bounds.max.x() - p.x(), p.y() - obs.bounds.min.y(),
                          obs.bounds.max.y() - p.y()});
  for (NearestObstacles near(index, p); !near.done() && near.gap() < best;) {
    const int i = near.next();
    best = std::min(best, (closestPoint(obs.polygons[i], p) - p).norm());
  }
  return best;
}

namespace {

// Indices of the local maxima of c of at least `prominence` over the lowest value on each side (down to the ends
// or to the next higher value).
std::vector<size_t> prominentMaxima(const std::vector<double>& c, double prominence) {
  std::vector<size_t> out;
  for (size_t k = 1; k + 1 < c.size(); ++k) {
    if (!(c[k] > c[k - 1] && c[k] >= c[k + 1])) continue;
    double left = c[k], right = c[k];
    for (size_t l = k; l-- > 0 && c[l] <= c[k];) left = std::min(left, c[l]);
    for (size_t r = k + 1; r < c.size() && c[r] <= c[k]; ++r) right = std::min(right, c[r]);
    if (c[k] - left >= prominence && c[k] - right >= prominence) out.push_back(k);
  }
  return out;
}

}  // namespace

std::vector<Vec2> withClearanceMaxima(const std::vector<Vec2>& path, const ObstacleIndex& index,
                                      const ClearanceSeedOptions& opt) {
  if (path.size() < 2 || !opt.enabled) return path;
  std::vector<Vec2> out{path.front()};
  for (size_t s = 1; s < path.size(); ++s) {
    const Vec2 a = path[s - 1], b = path[s];
    const int n = std::max(2, static_cast<int>(std::ceil((b - a).norm() / opt.spacing)));
    std::vector<double> c(n + 1);
    for (int k = 0; k <= n; ++k) c[k] = clearance(index, a + (b - a) * (static_cast<double>(k) / n));
    for (size_t k : prominentMaxima(c, opt.prominence)) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
    out.push_back(b);
  }
  return out;
}

}  // namespace stride
