// Continuous-time safety against the static faces: the LIP path of a step lies in its path polygon
// (planner/lip/step_hull.h) and in conv{x_k, xi_k, xi_{k+1}} (the DCM argument), so the rows of
// MpcParams::path_safety and ::dcm_safety keep the whole continuous path inside H_i, not only the step instants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "planner/corridor/pipeline.h"
#include "planner/geometry/hpolytope.h"
#include "planner/lip/step_hull.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/scene_io.h"
#include "sample_maps.h"

namespace stride {
namespace {

/// A random LIP step: COM in [-1, 1]^2, velocity up to 0.8 m/s per axis, foot offset up to 0.5 m per axis.
struct RandomStep {
  LipState x0;
  LipInput u;
};
RandomStep randomStep(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-1, 1), vel(-0.8, 0.8), off(-0.5, 0.5);
  RandomStep s;
  s.x0 << pos(rng), vel(rng), pos(rng), vel(rng), 0.3 * pos(rng);
  s.u = LipInput(off(rng), off(rng), 0.1 * pos(rng));
  return s;
}

/// max over the points of a . p
double support(const std::vector<Vec2>& points, const Vec2& a) {
  double m = -1e300;
  for (const Vec2& p : points) m = std::max(m, a.dot(p));
  return m;
}

TEST(PathSafety, StepPathLiesInItsPolygonAndInTheDcmTriangle) {
  // Support functions in 32 directions: a . x(t) <= max_j a . v_j for the path polygon's vertices, and the same for
  // the triangle conv{x_k, xi_k, xi_{k+1}}. The path is the closed form of lipStateAt, not the polygon's formula.
  // The polygon is tight (its support exceeds the path's by at most 1.5 % of |x_k - p| + |xi_k - p|), the triangle
  // is not, and the chord of the two step instants alone does not hold the path: counted, so the test can fail.
  LipParams lip;
  const double omega = lip.omega();
  const StepHull hull = stepHull(omega, lip.T);
  std::mt19937 rng(3);
  long chord_violations = 0;
  double worst_polygon_gap = 0, worst_triangle_gap = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomStep st = randomStep(rng);
    const LipState x1 = lipStateAt(lip, st.x0, st.u, lip.T);
    const Vec2 c0 = outputOf(st.x0), xi0 = dcmOf(st.x0, omega), xi1 = dcmOf(x1, omega);
    const Vec2 foot = c0 + st.u.head<2>();
    const std::vector<Vec2> polygon = stepHullVertices(hull, c0, xi0, foot), triangle{c0, xi0, xi1};
    std::vector<Vec2> path;
    for (int s = 0; s <= 200; ++s) path.push_back(outputOf(lipStateAt(lip, st.x0, st.u, lip.T * s / 200)));
    const double scale = (c0 - foot).norm() + (xi0 - foot).norm();
    for (int d = 0; d < 32; ++d) {
      const Vec2 a(std::cos(d * M_PI / 16), std::sin(d * M_PI / 16));
      const double on_path = support(path, a);
      EXPECT_LE(on_path, support(polygon, a) + 1e-9) << "trial " << trial;
      EXPECT_LE(on_path, support(triangle, a) + 1e-9) << "trial " << trial;
      worst_polygon_gap = std::max(worst_polygon_gap, (support(polygon, a) - on_path) / scale);
      worst_triangle_gap = std::max(worst_triangle_gap, (support(triangle, a) - on_path) / scale);
      chord_violations += on_path > std::max(a.dot(c0), a.dot(outputOf(x1))) + 1e-6;
    }
  }
  std::printf("path polygon: support at most %.4f x (|x - p| + |xi - p|) beyond the path; DCM triangle %.4f\n",
              worst_polygon_gap, worst_triangle_gap);
  EXPECT_LE(worst_polygon_gap, 0.015);
  EXPECT_GT(worst_triangle_gap, 5 * worst_polygon_gap);
  EXPECT_GT(chord_violations, 0);
}

TEST(PathSafety, PlansStayInsideTheirPolytopeBetweenStepInstants) {
  // On every sample map, with the default rows (path polygon, DCM) and with the path polygon alone: each step's
  // continuous LIP path (40 samples) stays inside the H_i it was planned in (or H_{i-1}, see below), whatever the
  // recovery; without either the count is printed (the paper's program guarantees the step instants only).
  auto run = [](bool path, bool dcm, long* steps_checked, long* exits, int* reached) {
    *steps_checked = *exits = *reached = 0;
    SequentialMpcOptions opt;
    opt.mpc.path_safety = path;
    opt.mpc.dcm_safety = dcm;
    for (const auto& f : test::sampleMaps()) {
      Scene s = loadScene(f);
      auto cr = buildCorridorForScene(s, {});
      EXPECT_TRUE(cr.ok) << f << ": " << cr.reason;
      const Corridor& c = cr.corridor.corridor;
      PlanResult plan = runSequentialMpc(s, c, opt);
      EXPECT_NE(plan.status, PlanStatus::Collided) << f << ": " << plan.reason;
      *reached += plan.status == PlanStatus::Reached;
      if (plan.status != PlanStatus::Reached) std::printf("%s (path %d, DCM %d): %s\n", f.c_str(), path, dcm,
                                                          plan.reason.c_str());
      for (const PlanStep& st : plan.steps) {
        const HPolytope& H = c.polytopes[st.mpc_index].polytope;
        if (st.recovery == Recovery::Failed || H.margin(outputOf(st.x)) < 0) continue;
        ++*steps_checked;
        // Step 0's rows hold in H_i or in H_{i-1} (whichever fits the linearization better): either is obstacle-free.
        auto outside = [&](const HPolytope& P) {
          long n = 0;
          for (int q = 1; q < 40; ++q)
            n += P.margin(outputOf(lipStateAt(opt.lip, st.x, st.u, opt.lip.T * q / 40))) < -1e-9;
          return n;
        };
        long out = outside(H);
        if (out > 0 && st.mpc_index > 0) out = std::min(out, outside(c.polytopes[st.mpc_index - 1].polytope));
        *exits += out > 0;
        if (path) {
          EXPECT_EQ(out, 0) << f << " step " << st.k << " recovery " << toString(st.recovery);
        }
      }
    }
  };
  const int maps = static_cast<int>(test::sampleMaps().size());
  long checked, exits;
  int reached;
  for (bool dcm : {true, false}) {
    run(true, dcm, &checked, &exits, &reached);
    std::printf("path rows%s: %d of %d maps reached, %ld steps checked, %ld left H_i between instants\n",
                dcm ? " + DCM rows" : "", reached, maps, checked, exits);
    EXPECT_EQ(exits, 0);
    EXPECT_GE(reached, dcm ? maps - 1 : maps - 3);  // measured: 24 and 22 of 24
  }
  run(false, false, &checked, &exits, &reached);
  std::printf("the paper's program: %d of %d maps reached, %ld steps checked, %ld left H_i between instants\n", reached,
              maps, checked, exits);
}

TEST(PathSafety, AWallHuggingPlanStaysInsideOnlyWithTheRows) {
  // One box H_0 = [0, 6] x [0, 1] with the goal on its lower face: the cost pulls the COM onto the face, the step
  // instants stay inside by (9), and the sway between them crosses the face unless the path or DCM rows hold.
  Corridor c;
  c.polytopes.resize(1);
  c.polytopes[0].polytope = boxPolytope(Box2{{0, 0}, {6, 1}});
  Scene s;
  s.workspace = Box2{{-1, -1}, {7, 2}};
  s.robot_radius = 0.1;
  s.start = Vec2(0.5, 0.5), s.goal = Vec2(5.5, 0.0);
  c.waypoints = {s.goal};
  auto exits = [&](bool path, bool dcm) {
    SequentialMpcOptions opt;
    opt.mpc.path_safety = path;
    opt.mpc.dcm_safety = dcm;
    PlanResult plan = runSequentialMpc(s, c, opt);
    EXPECT_EQ(plan.status, PlanStatus::Reached) << "path " << path << " DCM " << dcm << ": " << plan.reason;
    long out = 0;
    for (const PlanStep& st : plan.steps)
      for (int q = 1; q < 40; ++q)
        out += c.polytopes[0].polytope.margin(outputOf(lipStateAt(opt.lip, st.x, st.u, opt.lip.T * q / 40))) < -1e-9;
    return out;
  };
  // dcm_margin: every step instant after a step solved with the rows has its DCM at least the margin inside.
  {
    SequentialMpcOptions opt;
    opt.mpc.dcm_margin = 0.05;
    PlanResult plan = runSequentialMpc(s, c, opt);
    EXPECT_EQ(plan.status, PlanStatus::Reached) << plan.reason;
    double least = 1e9;
    for (size_t k = 1; k < plan.steps.size(); ++k)
      if (plan.steps[k - 1].recovery == Recovery::None)
        least = std::min(least, c.polytopes[0].polytope.margin(dcmOf(plan.steps[k].x, opt.lip.omega())));
    EXPECT_GE(least, 0.05 - 1e-9);
  }
  const long both = exits(true, true), path = exits(true, false), dcm = exits(false, true), none = exits(false, false);
  std::printf("wall-hugging plan, samples outside H_0 (39 per step): path + DCM rows %ld, path rows %ld, DCM rows %ld, "
              "neither %ld\n", both, path, dcm, none);
  EXPECT_EQ(both, 0);
  EXPECT_EQ(path, 0);
  EXPECT_EQ(dcm, 0);
  EXPECT_GT(none, 0);
}

}  // namespace
}  // namespace stride
