// libFuzzer target: the corridor pipeline (RRT* seed path + PolyFsGen) on small scenes built from the fuzz bytes:
// a 10 m x 10 m workspace, at most 6 convex obstacles with bounded coordinates, small bounded options. No crash,
// no hang (libFuzzer's -timeout), a failure always has a reason, and every corridor it returns passes the exact
// checks (obstacle-free, connected, waypoints inside).
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "planner/corridor/pipeline.h"
#include "planner/exact/exact_checks.h"
#include "planner/core/input_error.h"
#include "planner/scene/scene_io.h"

namespace {

using stride::Vec2;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Andrew's monotone chain: counter-clockwise, without collinear points.
std::vector<Vec2> hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_pipeline: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  stride::Scene s;
  s.name = "fuzz";
  s.workspace = {{0, 0}, {10, 10}};
  s.robot_radius = in.ConsumeFloatingPointInRange(0.05, 0.8);
  auto point = [&](double lo, double hi) {
    double x = in.ConsumeFloatingPointInRange(lo, hi);
    return Vec2(x, in.ConsumeFloatingPointInRange(lo, hi));
  };
  s.start = point(0.8, 9.2);
  s.goal = point(0.8, 9.2);
  const int n = in.ConsumeIntegralInRange(0, 6);
  for (int i = 0; i < n; ++i) {
    const Vec2 c = point(0.0, 10.0);
    const int k = in.ConsumeIntegralInRange(3, 6);
    std::vector<Vec2> pts;
    for (int j = 0; j < k; ++j) pts.push_back(c + point(-2.5, 2.5));
    auto h = hull(pts);
    if (h.size() < 3 || stride::polygonProblem(h)) continue;
    s.static_obstacles.push_back(stride::ConvexPolygon{h});
  }
  try {
    stride::validateScene(s, "fuzz");
  } catch (const stride::InputError&) {
    return 0;  // start or goal blocked / outside: parseScene would reject this scene
  }
  stride::CorridorPipelineOptions opt;
  opt.seed_path.seed = in.ConsumeIntegral<uint8_t>();
  opt.seed_path.iterations = 300;
  opt.seed_path.max_iterations = 1200;
  opt.seed_path.time_limit = 2.0;
  opt.corridor.min_overlap_radius = in.ConsumeFloatingPointInRange(0.0, 0.2);
  opt.corridor.max_polytopes = 60;
  opt.corridor.max_bridge_polytopes = 20;
  opt.corridor.iris.max_iterations = 30;

  const auto t0 = std::chrono::steady_clock::now();
  auto res = stride::buildCorridorForScene(s, opt);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (secs > 10.0) fail("too slow", std::to_string(secs) + " s");
  if (!res.ok) {
    if (res.reason.empty()) fail("failure without a reason", "");
    return 0;
  }
  const auto& c = res.corridor.corridor;
  if (c.empty() || c.waypoints.size() != c.polytopes.size()) fail("malformed corridor", res.reason);
  auto chk = stride::checkCorridorExact(c, res.obstacles.polygons, s.start);
  if (!chk.ok()) fail("corridor fails the exact checks", chk.first_problem);
  return 0;
}
