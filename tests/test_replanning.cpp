// Online re-planning (planner/mpc/replanning.h) and the pushed LIP: Remark 1 rewiring when the output is thrown back
// into the corridor's union, Algorithm 1 again when it is thrown out of it, a scene edit, and random velocity kicks
// on every sample map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "planner/corridor/pipeline.h"
#include "planner/corridor/rewire.h"
#include "planner/mpc/lip_pushes.h"
#include "planner/mpc/replanning.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/crossing_scenes.h"
#include "planner/scene/scene_io.h"
#include "sample_maps.h"

using namespace stride;
using stride::test::sampleMaps;

namespace {

struct Planned {
  Scene scene;
  Corridor corridor;
};

Planned planned(const std::string& file) {
  Planned p{loadScene(file), {}};
  auto r = buildCorridorForScene(p.scene, {});
  EXPECT_TRUE(r.ok) << r.reason;
  p.corridor = r.corridor.corridor;
  return p;
}

/// Every step instant of the plan has the disc clear of the static obstacles.
void expectClear(const Scene& s, const PlanResult& plan) {
  for (const PlanStep& st : plan.steps) EXPECT_GE(staticClearance(s, outputOf(st.x)), 0) << "step " << st.k;
}

}  // namespace

TEST(Replanning, RebuildsWhenThrownOutOfTheCorridor) {
  // At step 30 the LIP is moved to a free point outside the corridor's union (a "kidnapped" robot): Algorithm 1 runs
  // again from there and the run still reaches the goal.
  int tried = 0;
  for (const std::string& f : sampleMaps()) {
    Planned p = planned(f);
    SequentialMpcOptions opt;
    opt.replan.enabled = true;
    bool moved = false;
    opt.disturb = [&](int k, LipState& x) {
      if (k != 30) return;
      for (double d = 0.3; d < 3 && !moved; d += 0.1)
        for (int a = 0; a < 16 && !moved; ++a) {
          Vec2 y = outputOf(x) + d * Vec2(std::cos(a * M_PI / 8), std::sin(a * M_PI / 8));
          double inside = -1e300;  // the largest margin over the polytopes: < 0 outside the union
          for (const CorridorPolytope& h : p.corridor.polytopes) inside = std::max(inside, h.polytope.margin(y));
          if (inside < -0.1 && staticClearance(p.scene, y) > 0.05 &&
              p.scene.freeBox().contains(y)) {
            x(0) = y.x(), x(2) = y.y(), x(1) = x(3) = 0;
            moved = true;
          }
        }
    };
    PlanResult plan = runSequentialMpc(p.scene, p.corridor, opt);
    if (!moved) continue;
    ++tried;
    ASSERT_FALSE(plan.replans.empty()) << f << ": " << toString(plan.status) << " " << plan.reason;
    EXPECT_EQ(plan.replans.front().kind, ReplanKind::Rebuilt) << f << ": " << plan.replans.front().reason;
    EXPECT_EQ(plan.status, PlanStatus::Reached) << f << ": " << plan.reason;
    EXPECT_GE(plan.final_corridor.size(), 1);
    expectClear(p.scene, plan);
    if (tried == 6) break;
  }
  EXPECT_EQ(tried, 6);
}

TEST(Replanning, RewiresWhenThrownBackInsideTheUnion) {
  // Once the output is in H_2 and out of H_0, the LIP is put back at a point of H_0 that is clearly outside every later
  // polytope: Remark 1 rewiring, no new Algorithm 1 run.
  int tried = 0;
  for (const std::string& f : sampleMaps()) {
    Planned p = planned(f);
    if (p.corridor.size() < 4) continue;
    std::optional<Vec2> back;  // in H_0 by 0.05, outside H_1.. by 0.1
    const HPolytope& h0 = p.corridor.polytopes[0].polytope;
    for (double dx = -3; dx <= 3 && !back; dx += 0.1)
      for (double dy = -3; dy <= 3 && !back; dy += 0.1) {
        Vec2 y = p.scene.start + Vec2(dx, dy);
        bool ok = h0.margin(y) > 0.05;
        for (int j = 1; j < p.corridor.size() && ok; ++j) ok = p.corridor.polytopes[j].polytope.margin(y) < -0.1;
        if (ok) back = y;
      }
    if (!back) continue;
    SequentialMpcOptions opt;
    opt.replan.enabled = true;
    bool moved = false;
    opt.disturb = [&](int, LipState& x) {
      const Vec2 y = outputOf(x);
      if (moved || h0.contains(y, 0.0) || !p.corridor.polytopes[2].polytope.contains(y, 0.0)) return;
      x(0) = back->x(), x(2) = back->y(), x(1) = x(3) = 0;
      moved = true;
    };
    PlanResult plan = runSequentialMpc(p.scene, p.corridor, opt);
    if (!moved) continue;
    ++tried;
    ASSERT_FALSE(plan.replans.empty()) << f << ": " << toString(plan.status) << " " << plan.reason << " steps "
                                       << plan.steps.size() << " back " << back->transpose();
    EXPECT_EQ(plan.replans.front().kind, ReplanKind::Rewired) << f;
    EXPECT_EQ(plan.status, PlanStatus::Reached) << f << ": " << plan.reason;
    expectClear(p.scene, plan);
    if (tried == 4) break;
  }
  EXPECT_EQ(tried, 4);
}

TEST(Replanning, SceneEditRebuildsOnTheNewScene) {
  // An obstacle dropped onto the corridor ahead of the robot: sceneChanged() plans around it.
  Planned p = planned(sampleMaps().front());
  const Vec2 w = p.corridor.waypoints[p.corridor.size() / 2];
  SequentialMpcOptions opt;
  ReplanningMpc mpc(p.scene, p.corridor, opt, {});
  p.scene.static_obstacles.push_back(
      {{w + Vec2(-0.3, -0.3), w + Vec2(0.3, -0.3), w + Vec2(0.3, 0.3), w + Vec2(-0.3, 0.3)}});
  ReplanEvent e = mpc.sceneChanged(p.scene.start, 0);
  ASSERT_EQ(e.kind, ReplanKind::Rebuilt) << e.reason;
  const Corridor& c = mpc.corridor();
  for (const CorridorPolytope& h : c.polytopes) EXPECT_FALSE(h.polytope.contains(w, 0.0));
}

TEST(Replanning, PushedLipNeverTouchesAnObstacle) {
  // Random velocity kicks of up to 0.2 m/s every 3-6 steps on all sample maps, re-planning on: at every step
  // instant the disc is clear of the static obstacles; nearly every run still reaches the goal.
  int reached = 0, runs = 0, pushes = 0;
  for (const std::string& f : sampleMaps()) {
    Planned p = planned(f);
    SequentialMpcOptions opt;
    opt.replan.enabled = true;
    LipPushOptions po;
    po.max_speed_change = 0.2;
    po.seed = 7 + runs;
    opt.disturb = randomLipPushes(po, &pushes);
    PlanResult plan = runSequentialMpc(p.scene, p.corridor, opt);
    ++runs;
    reached += plan.status == PlanStatus::Reached;
    EXPECT_NE(plan.status, PlanStatus::Collided) << f << ": " << plan.reason;
    expectClear(p.scene, plan);
  }
  std::printf("pushed LIP: %d of %d reached, %d pushes\n", reached, runs, pushes);
  EXPECT_GT(pushes, 50 * runs);
  EXPECT_GE(reached, runs - 2);
}

TEST(Replanning, CliRejectsBadPushAndMargin) {
  const std::string map = sampleMaps().front(), exe = STRIDE_EXE;
  auto rc = [&](const std::string& args) {
    return WEXITSTATUS(std::system((exe + " " + args + " 2>/dev/null").c_str()));
  };
  EXPECT_EQ(rc("plan " + map + " --push -1 -q"), 2);
  EXPECT_EQ(rc("plan " + map + " --push nan -q"), 2);
  EXPECT_EQ(rc("bench mpc --maps " + std::string(STRIDE_SAMPLE_MAPS) + " --push 9 -q"), 2);
  EXPECT_EQ(rc("run " + map + " --robot digit --safety-margin -0.1 -q"), 2);
  EXPECT_EQ(rc("bench push " + map + " --safety-margin 2 -q"), 2);
}

TEST(Replanning, ARunContinuedFromAStepFollowsTheSamePlan) {
  // runSequentialMpcFrom at step k0 of a plan, with the plan's corridor rewired (Remark 1) to start at the polytope
  // that holds C x_k0, the same state and foot: the steps are numbered from k0 with t = k T and the motion is the
  // plan's own (only the warm start of the first solve differs).
  for (int m = 0; m < 3; ++m) {
    Planned p = planned(sampleMaps()[m]);
    SequentialMpcOptions opt;
    PlanResult full = runSequentialMpc(p.scene, p.corridor, opt);
    ASSERT_EQ(full.status, PlanStatus::Reached);
    const int k0 = static_cast<int>(full.steps.size()) / 3;
    const PlanStep& at = full.steps[k0];
    std::optional<Corridor> from = rewire(p.corridor, outputOf(at.x), p.corridor.waypoints.back());
    ASSERT_TRUE(from.has_value());
    PlanResult rest = runSequentialMpcFrom(p.scene, *from, opt, at.x, k0, at.side);
    EXPECT_EQ(rest.status, PlanStatus::Reached);
    ASSERT_GE(rest.steps.size(), 20u);
    for (int q = 0; q < 20; ++q) {
      EXPECT_EQ(rest.steps[q].k, k0 + q);
      EXPECT_DOUBLE_EQ(rest.steps[q].t, (k0 + q) * opt.lip.T);
      EXPECT_LE((rest.steps[q].x - full.steps[k0 + q].x).cwiseAbs().maxCoeff(), 1e-4) << "step " << k0 + q;
    }
    EXPECT_NEAR(static_cast<double>(k0 + rest.steps.size()), static_cast<double>(full.steps.size()), 3);
  }
  Planned p = planned(sampleMaps()[0]);
  EXPECT_THROW(runSequentialMpcFrom(p.scene, p.corridor, {}, LipState::Zero(), -1, Foot::Left), std::invalid_argument);
}

TEST(Replanning, AStallRebuildsWithTheLargerMinimumOverlap) {
  // stalled() runs Algorithm 1 from where the robot stands with the minimum overlap radius raised: the corridor is
  // the one the pipeline builds with that option, and every overlap meets it or is reported thin.
  for (size_t m = 0; m < 6; ++m) {
    Planned p = planned(sampleMaps()[m * 4]);
    ReplanOptions ro;
    const SequentialMpcOptions opt;  // ReplanningMpc keeps a reference: it must outlive the object
    ReplanningMpc mpc(p.scene, p.corridor, opt, ro);
    const ReplanEvent e = mpc.stalled(p.scene.start, 3.0, 0.15);
    ASSERT_EQ(e.kind, ReplanKind::Rebuilt) << e.reason;
    EXPECT_EQ(e.cause, "stalled");
    EXPECT_EQ(mpc.events().size(), 1u);
    CorridorPipelineOptions wide = opt.pipeline;
    wide.corridor.min_overlap_radius = 0.15;
    const CorridorPipelineResult direct = buildCorridorForScene(p.scene, wide);
    ASSERT_TRUE(direct.ok);
    const Corridor& c = mpc.corridor();
    ASSERT_EQ(c.size(), direct.corridor.corridor.size());
    for (size_t i = 0; i < c.overlap_radius.size(); ++i) {
      EXPECT_EQ(c.overlap_radius[i], direct.corridor.corridor.overlap_radius[i]);
      const auto& thin = direct.corridor.thin_overlaps;
      EXPECT_EQ(c.overlap_radius[i] < 0.15, std::count(thin.begin(), thin.end(), static_cast<int>(i)) == 1) << i;
    }
  }
}

namespace {

/// True when no point of the disc (centre c, radius r) lies inside a polytope of `corridor` from H_first on
/// (sampled: 48 directions at 6 radii up to r - 1 mm, and the centre).
bool avoids(const Corridor& corridor, const Vec2& c, double r, int first = 0) {
  for (int i = first; i < corridor.size(); ++i) {
    const CorridorPolytope& h = corridor.polytopes[i];
    if (h.polytope.contains(c)) return false;
    for (int k = 1; k <= 6; ++k)
      for (int a = 0; a < 48; ++a) {
        const double d = (r - 1e-3) * k / 6, phi = 2 * M_PI * a / 48;
        if (h.polytope.contains(c + d * Vec2(std::cos(phi), std::sin(phi)))) return false;
      }
  }
  return true;
}

}  // namespace

TEST(Replanning, AnObstacleParkedOnTheCorridorIsGoneRoundByANewOne) {
  // Generated crossing rooms, the robot at the start: each disc that comes to rest for good is looked at once,
  // just after it parks. When its disc grown by the robot radius reaches into the corridor ahead (H_i on, i the
  // last polytope that contains the start), Algorithm 1 runs again and the whole new corridor keeps the robot's
  // disc off it; when it does not, nothing is re-planned.
  int rebuilt = 0, ignored = 0;
  for (int index = 0; index < 24; ++index) {
    const Scene scene = generateCrossingScene(index, 17);
    auto r = buildCorridorForScene(scene, {});
    ASSERT_TRUE(r.ok) << r.reason;
    const SequentialMpcOptions opt;
    ReplanningMpc mpc(scene, r.corridor.corridor, opt, ReplanOptions{});
    ReplanOptions no_parked;
    no_parked.on_parked = false;
    ReplanningMpc off(scene, r.corridor.corridor, opt, no_parked);
    const LipState x0 = (LipState() << scene.start.x(), 0, scene.start.y(), 0, 0).finished();
    std::vector<size_t> once;  // in the order they come to rest
    for (size_t j = 0; j < scene.moving_obstacles.size(); ++j)
      if (scene.moving_obstacles[j].loop == LoopMode::Once) once.push_back(j);
    std::sort(once.begin(), once.end(), [&](size_t a, size_t b) {
      return scene.moving_obstacles[a].path.back().t < scene.moving_obstacles[b].path.back().t;
    });
    for (const size_t j : once) {
      const MovingObstacle& o = scene.moving_obstacles[j];
      const double t = o.path.back().t + 0.1;
      const Corridor before = mpc.corridor();
      const double reach = o.semi_axes.maxCoeff() + scene.robot_radius;
      const std::optional<ReplanEvent> e = mpc.check(x0, t);
      EXPECT_FALSE(mpc.check(x0, t + 1)) << "looked at twice";
      const Vec2 c = o.poseAt(t).center;
      if (!e) {
        ++ignored;
        EXPECT_TRUE(avoids(before, c, reach, mpc.index())) << scene.name << " obstacle " << j;  // the corridor ahead
        continue;
      }
      EXPECT_EQ(e->cause, "obstacle " + std::to_string(j) + " parked");
      EXPECT_FALSE(off.check(x0, t)) << "on_parked = false";
      ASSERT_EQ(e->kind, ReplanKind::Rebuilt) << scene.name << ": " << e->reason;
      ++rebuilt;
      EXPECT_TRUE(avoids(mpc.corridor(), c, reach)) << scene.name << " obstacle " << j;
    }
  }
  std::printf("parked discs: %d re-planned round, %d off the corridor\n", rebuilt, ignored);
  EXPECT_GT(rebuilt, 3);
  EXPECT_GT(ignored, 3);
}
