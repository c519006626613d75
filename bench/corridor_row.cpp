#include "bench/corridor_row.h"

#include <algorithm>
#include <chrono>

#include "planner/core/stats.h"
#include "planner/exact/exact_checks.h"
#include "planner/scene/scene_io.h"

namespace stride::bench {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Liu et al. on the seed path and obstacles of `res`: cloud sampled once (timed separately), decomposition timed
// `repeat` times (median), union area and leaks into the true inflated obstacles exactly (CGAL).
void runLiu(CorridorRow& r, const CorridorPipelineResult& res, const LiuOptions& lopt, int repeat, bool exact) {
  r.liu_run = true;
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<Vec2> cloud = liuPointCloud(res.obstacles, lopt);
  r.liu_cloud_ms = msSince(t0);
  r.liu_cloud_points = static_cast<int>(cloud.size());
  std::vector<double> times;
  CorridorResult liu;
  for (int k = 0; k < repeat; ++k) {
    t0 = std::chrono::steady_clock::now();
    liu = liuCorridor(cloud, res.obstacles.bounds, res.seed_path.path, lopt);
    times.push_back(msSince(t0));
  }
  r.liu_ms = quantile(times, 0.5);
  r.liu_ok = liu.ok;
  r.liu_reason = liu.reason;
  if (!liu.ok) return;
  const Corridor& c = liu.corridor;
  r.liu_polytopes = c.size();
  r.liu_min_overlap =
      c.overlap_radius.empty() ? 0 : *std::min_element(c.overlap_radius.begin(), c.overlap_radius.end());
  if (!exact) return;
  std::vector<HPolytope> hs;
  for (const auto& p : c.polytopes) hs.push_back(p.polytope);
  r.liu_union_area = exactUnionArea(hs);
  for (const HPolytope& h : hs) {
    const Box2 hb = boundingBox(vertices(h));
    for (size_t k = 0; k < res.obstacles.polygons.size(); ++k) {
      const Box2& ob = res.obstacles.boxes[k];
      if (ob.min.x() > hb.max.x() + 1e-6 || ob.max.x() < hb.min.x() - 1e-6 || ob.min.y() > hb.max.y() + 1e-6 ||
          ob.max.y() < hb.min.y() - 1e-6)
        continue;  // bounding boxes apart: no overlap
      bool positive = false;
      const double area = exactOverlapArea(h, res.obstacles.polygons[k], &positive);
      if (!positive) continue;
      ++r.liu_leak_pairs;
      r.liu_leak_area = std::max(r.liu_leak_area, area);
      const double depth = penetrationDepth(h, res.obstacles.polygons[k]);
      r.liu_pair_depths.push_back(depth);
      r.liu_leak_depth = std::max(r.liu_leak_depth, depth);
    }
  }
}

}  // namespace

CorridorRow measureCorridor(const std::string& path, const CorridorPipelineOptions& opt, int repeat, bool exact,
                            bool run_iris, const LiuOptions* liu) {
  repeat = std::max(1, repeat);
  CorridorRow r;
  Scene scene = loadScene(path);
  r.name = scene.name;
  r.obstacles = static_cast<int>(scene.static_obstacles.size());
  CorridorPipelineResult res;
  if (run_iris) {
    res = buildCorridorForScene(scene, opt);
  } else {  // the seed path and obstacles exactly as buildCorridorForScene makes them
    auto t0 = std::chrono::steady_clock::now();
    res.seed_path = planSeedPath(scene, opt.seed_path, opt.safety_margin);
    res.timing.seed_path_ms = msSince(t0);
    res.obstacles = inflateObstacles(scene, opt.safety_margin, opt.inflate);
    if (!res.seed_path.found) res.reason = "no seed path: " + res.seed_path.reason;
  }
  r.seed_ms = res.timing.seed_path_ms;
  r.seed_found = res.seed_path.found;
  r.seed_iterations = res.seed_path.iterations;
  r.seed_length = res.seed_path.found ? res.seed_path.length() : 0;
  if (liu && res.seed_path.found) runLiu(r, res, *liu, repeat, exact);
  if (!run_iris) {
    r.reason = res.reason;
    return r;
  }
  r.ok = res.ok;
  r.reason = res.reason;
  if (!res.ok) return r;
  // Corridor time: the median of `repeat` runs of Algorithm 1 on the same seed path (sub-millisecond timings).
  std::vector<double> times{res.timing.corridor_ms};
  for (int k = 1; k < repeat; ++k) {
    auto t0 = std::chrono::steady_clock::now();
    auto again = polyFsGen(res.obstacles, res.seed_path.path, opt.corridor);
    times.push_back(msSince(t0));
  }
  r.corridor_ms = quantile(times, 0.5);
  const Corridor& c = res.corridor.corridor;
  r.polytopes = c.size();
  r.iris_calls = res.corridor.iris_calls;
  r.min_overlap = c.overlap_radius.empty() ? 0 : *std::min_element(c.overlap_radius.begin(), c.overlap_radius.end());
  r.thin_overlaps = static_cast<int>(res.corridor.thin_overlaps.size());
  if (exact) {
    std::vector<HPolytope> hs;
    for (const auto& p : c.polytopes) hs.push_back(p.polytope);
    r.union_area = exactUnionArea(hs);
    auto chk = checkCorridorExact(c, res.obstacles.polygons, scene.start);
    r.exact_ok = chk.ok();
    r.exact_problem = chk.first_problem;
  }
  return r;
}

}  // namespace stride::bench
