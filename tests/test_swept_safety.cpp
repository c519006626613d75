// Continuous-time safety against moving obstacles: the exact clearances (ellipse and polygon signed distances, the
// certified minimum along a LIP step), the trajectory pieces and the swept support bound, and the swept rows of
// MPC(i), which keep the robot's disc off every obstacle over whole steps where the paper's (10) lets it in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "planner/core/lipschitz_minimum.h"
#include "planner/corridor/pipeline.h"
#include "planner/geometry/ellipse_distance.h"
#include "planner/mpc/corridor_mpc.h"
#include "planner/mpc/path_clearance.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/mpc/swept_barrier.h"
#include "planner/scene/crossing_scenes.h"
#include "planner/scene/traffic_scenes.h"
#include "planner/scene/scene_io.h"
#include "planner/scene/trajectory_pieces.h"
#include "tests/free_box.h"

namespace stride {
namespace {

std::mt19937 rng(17);
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

/// The boundary point of the ellipse at parameter s.
Vec2 ellipsePoint(const Vec2& ax, const Vec2& c, double yaw, double s) {
  const Vec2 local(ax.x() * std::cos(s), ax.y() * std::sin(s));
  return c + Vec2(std::cos(yaw) * local.x() - std::sin(yaw) * local.y(),
                  std::sin(yaw) * local.x() + std::cos(yaw) * local.y());
}

TEST(SweptSafety, EllipseSignedDistanceMatchesDenseSampling) {
  // Against 20000 boundary samples: |distance| is at most the nearest sample's distance and at least it minus the
  // samples' spacing; the sign is the side of the level set.
  for (int trial = 0; trial < 400; ++trial) {
    const Vec2 ax(uniform(0.05, 3), uniform(0.05, 3)), c(uniform(-1, 1), uniform(-1, 1));
    const double yaw = uniform(-4, 4);
    const Vec2 y = c + Vec2(uniform(-4, 4), uniform(-4, 4));
    const int n = 20000;
    double nearest = 1e300;
    for (int k = 0; k < n; ++k) nearest = std::min(nearest, (ellipsePoint(ax, c, yaw, 2 * M_PI * k / n) - y).norm());
    const double spacing = 2 * M_PI * std::max(ax.x(), ax.y()) / n;
    const double d = ellipseSignedDistance(ax, c, yaw, y);
    const Vec2 q(std::cos(yaw) * (y - c).x() + std::sin(yaw) * (y - c).y(),
                 -std::sin(yaw) * (y - c).x() + std::cos(yaw) * (y - c).y());
    const bool inside = std::pow(q.x() / ax.x(), 2) + std::pow(q.y() / ax.y(), 2) < 1;
    EXPECT_EQ(d < 0, inside) << trial;
    EXPECT_LE(std::abs(d), nearest + 1e-9) << trial;
    EXPECT_GE(std::abs(d), nearest - spacing) << trial;
  }
}

TEST(SweptSafety, PolygonSignedDistanceIsTheDepthInside) {
  const ConvexPolygon square{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
  EXPECT_NEAR(polygonSignedDistance(square, Vec2(1, 0.5)), -0.5, 1e-12);
  EXPECT_NEAR(polygonSignedDistance(square, Vec2(1.9, 0.5)), -0.1, 1e-12);
  EXPECT_NEAR(polygonSignedDistance(square, Vec2(3, 2)), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(polygonSignedDistance(square, Vec2(1, -0.3)), 0.3, 1e-12);
}

TEST(SweptSafety, TrajectoryPiecesFollowPoseAt) {
  // Random paths of 2-4 points in the three loop modes: the pieces tile [t0, t1], and poseAt equals the piece's
  // affine pose inside every piece (away from its ends, where a restart jumps).
  int pieces_seen = 0, jumps = 0;
  for (int trial = 0; trial < 300; ++trial) {
    MovingObstacle o;
    const int n = 2 + trial % 3;
    double t = uniform(-2, 5);
    for (int k = 0; k < n; ++k) {
      o.path.push_back({t, Vec2(uniform(-3, 3), uniform(-3, 3)), uniform(-4, 4)});
      t += uniform(0.2, 3);
    }
    o.loop = static_cast<LoopMode>(trial % 3);
    const double t0 = uniform(-3, 20), t1 = t0 + uniform(0.05, 6);
    const auto pieces = trajectoryPieces(o, t0, t1);
    ASSERT_FALSE(pieces.empty());
    EXPECT_DOUBLE_EQ(pieces.front().t0, t0);
    EXPECT_DOUBLE_EQ(pieces.back().t1, t1);
    for (size_t k = 0; k < pieces.size(); ++k) {
      const TrajectoryPiece& p = pieces[k];
      if (k > 0) {
        EXPECT_DOUBLE_EQ(p.t0, pieces[k - 1].t1);
        jumps += (p.a.center - pieces[k - 1].b.center).norm() > 1e-9;
      }
      ++pieces_seen;
      for (int q = 1; q < 20; ++q) {
        const double s = p.t0 + (p.t1 - p.t0) * q / 20;
        const ObstaclePose want = o.poseAt(s), got = p.at(s);
        EXPECT_LE((want.center - got.center).norm(), 1e-9)
            << trial << " loop " << toString(o.loop) << " t " << s << " piece " << p.t0 << ".." << p.t1 << " path "
            << o.path.front().t << ".." << o.path.back().t;
        EXPECT_LE(std::abs(std::remainder(want.yaw - got.yaw, 2 * M_PI)), 1e-9) << trial;
      }
    }
  }
  EXPECT_GT(pieces_seen, 300);
  EXPECT_GT(jumps, 0);  // "repeat" restarts were crossed
}

TEST(SweptSafety, SweptSupportBoundsTheGrownObstacleOverThePiece) {
  // For random pieces (moving and turning) and directions: the bound is above n . z for every sampled point z of
  // the grown obstacle at every sampled instant, and for a constant yaw it is the exact support (within sampling).
  for (int trial = 0; trial < 300; ++trial) {
    SweptObstacle s;
    s.c0 = Vec2(uniform(-1, 1), uniform(-1, 1));
    s.c1 = s.c0 + Vec2(uniform(-0.3, 0.3), uniform(-0.3, 0.3));
    s.yaw0 = uniform(-4, 4);
    const bool turning = trial % 2 == 0;
    s.yaw1 = s.yaw0 + (turning ? uniform(-1.5, 1.5) : 0.0);
    s.semi_axes = Vec2(uniform(0.1, 1.5), uniform(0.1, 1.5));
    s.radius = uniform(0, 0.6);
    const double phi = uniform(-4, 4);
    const Vec2 n(std::cos(phi), std::sin(phi));
    double sampled = -1e300;
    for (int i = 0; i <= 40; ++i) {
      const double u = i / 40.0, yaw = s.yaw0 + u * (s.yaw1 - s.yaw0);
      const Vec2 c = s.c0 + u * (s.c1 - s.c0);
      for (int k = 0; k < 720; ++k)
        sampled = std::max(sampled, n.dot(ellipsePoint(s.semi_axes, c, yaw, 2 * M_PI * k / 720)));
    }
    sampled += s.radius;  // the disc's support
    const double bound = sweptSupport(s, n);
    EXPECT_GE(bound, sampled - 1e-12) << trial;
    if (!turning) {
      EXPECT_LE(bound - sampled, 1e-4) << trial;
    }
  }
}

TEST(SweptSafety, LipschitzMinimumIsCertified) {
  // f(t) = |sin(7 t)| - 0.3 t on [0, 2], L = 7.3: the minimum to 1e-9, against 2e6 samples.
  auto f = [](double t) { return std::abs(std::sin(7 * t)) - 0.3 * t; };
  const IntervalMinimum m = lipschitzMinimum(f, 0, 2, 7.3, 1e-9, 1e300, 1000000);
  double sampled = 1e300;
  for (int k = 0; k <= 2000000; ++k) sampled = std::min(sampled, f(2.0 * k / 2000000));
  EXPECT_LE(m.value, sampled + 1e-12);
  EXPECT_GE(m.bound, m.value - 1e-9);
  EXPECT_NEAR(m.value, f(m.t), 0);
}

TEST(SweptSafety, StepClearanceMatchesDenseSamplingOfTheClosedForm) {
  // Random LIP steps against a random polygon and a random moving, turning ellipse: the certified minimum of
  // addStepClearance against 20000 samples of lipStateAt (the closed form (1)).
  LipParams lip;
  int close_calls = 0;
  for (int trial = 0; trial < 150; ++trial) {
    Scene s;
    s.robot_radius = 0.5;
    const Vec2 q(uniform(-1.5, 1.5), uniform(-1.5, 1.5));
    s.static_obstacles.push_back(ConvexPolygon{{q, q + Vec2(uniform(0.2, 1), 0), q + Vec2(0.3, uniform(0.2, 1))}});
    MovingObstacle o;
    o.semi_axes = Vec2(uniform(0.1, 0.8), uniform(0.1, 0.8));
    o.path = {{0, Vec2(uniform(-2, 2), uniform(-2, 2)), uniform(-3, 3)},
              {uniform(0.1, 0.5), Vec2(uniform(-2, 2), uniform(-2, 2)), uniform(-3, 3)}};
    o.loop = LoopMode::PingPong;
    s.moving_obstacles.push_back(o);
    LipState x;
    x << uniform(-1, 1), uniform(-0.5, 0.5), uniform(-1, 1), uniform(-0.5, 0.5), 0;
    const LipInput u(uniform(-0.4, 0.4), uniform(-0.4, 0.4), 0);
    const double t0 = uniform(0, 1);
    PathClearance c;
    addStepClearance(s, lip, x, u, t0, lip.T, &c);
    double sampled_static = 1e300, sampled_moving = 1e300;
    const int n = 20000;
    for (int k = 0; k <= n; ++k) {
      const double tau = lip.T * k / n;
      const Vec2 y = outputOf(lipStateAt(lip, x, u, tau));
      sampled_static = std::min(sampled_static, staticClearance(s, 0, y));
      sampled_moving = std::min(sampled_moving, movingClearance(s, 0, y, t0 + tau));
    }
    // The sampled minimum is within (speed) x (half the spacing) of the true one; ~10 m/s bounds every speed here.
    const double slack = 10 * lip.T / n;
    EXPECT_LE(c.statics.value, sampled_static + kClearanceTolerance) << trial;
    EXPECT_GE(c.statics.value, sampled_static - slack) << trial;
    EXPECT_LE(c.moving.value, sampled_moving + kClearanceTolerance) << trial;
    EXPECT_GE(c.moving.value, sampled_moving - slack) << trial;
    close_calls += std::abs(c.moving.value) < 0.3;
  }
  EXPECT_GT(close_calls, 5);
}

TEST(SweptSafety, SampledPathClearanceMinimizesAlongTheChords) {
  // A path known at 2 kHz samples (Digit's COM) passing a moving, turning ellipse and a polygon: the clearance along
  // the chords against 50 samples per chord; the samples alone would miss the closest point between two.
  Scene s;
  s.robot_radius = 0.5;
  s.static_obstacles.push_back(ConvexPolygon{{{1.0, -1.6}, {1.6, -1.6}, {1.3, -1.1}}});
  MovingObstacle o;
  o.semi_axes = Vec2(0.4, 0.2);
  o.path = {{0, Vec2(1.2, 1.0), 0.2}, {0.6, Vec2(1.0, 0.9), 0.9}};
  o.loop = LoopMode::Repeat;
  s.moving_obstacles.push_back(o);
  for (int trial = 0; trial < 20; ++trial) {
    SampledPathClearance c;
    double dense_static = 1e300, dense_moving = 1e300;
    const double vy = uniform(-0.05, 0.05), dt = 0.0005;
    Vec2 prev(0, 0);
    for (int k = 0; k <= 2000; ++k) {  // 1 s along x at 0.4 m/s, wobbling in y
      const double t = k * dt;
      const Vec2 y(0.4 * t + 0.6, vy * t + 0.02 * std::sin(40 * t));
      c.add(s, t, y);
      if (k > 0)
        for (int q = 0; q < 50; ++q) {
          const double a = q / 50.0, tq = t - dt + a * dt;
          const Vec2 yq = prev + a * (y - prev);
          dense_static = std::min(dense_static, staticClearance(s, 0, yq));
          dense_moving = std::min(dense_moving, movingClearance(s, 0, yq, tq));
        }
      prev = y;
    }
    EXPECT_LE(c.clearance().moving.value, dense_moving + kClearanceTolerance) << trial;
    EXPECT_GE(c.clearance().moving.value, dense_moving - 1e-4) << trial;
    EXPECT_LE(c.clearance().statics.value, dense_static + kClearanceTolerance) << trial;
    EXPECT_GE(c.clearance().statics.value, dense_static - 1e-4) << trial;
  }
}

TEST(SweptSafety, SolvedPlansKeepEveryStepOfTheHorizonClearOfTheObstacle) {
  // MPC(0) in a free box with a disc crossing in front of the robot, from random states and times: whenever the
  // program is solved with its swept rows (no recovery), each of the N planned steps keeps the robot's disc
  // (radius + margin) off the obstacle along its continuous path, by the certified clearance.
  MovingObstacle o;
  o.semi_axes = Vec2(0.6, 0.35);
  o.path = {{0, Vec2(4, 0.5), 0.3}, {12, Vec2(5, 5.5), 1.8}};
  o.loop = LoopMode::PingPong;
  const FreeBox box = freeBoxWith(o);
  const Corridor& c = box.corridor;
  const Scene& s = box.scene;
  SequentialMpcOptions opt;
  const LipDiscrete lip = discretize(opt.lip);
  int solved = 0, close = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // The robot 0.05-1 m from the obstacle's surface, in a random direction, at a random time.
    const double t = uniform(0, 24), phi = uniform(-M_PI, M_PI);
    const ObstaclePose q = o.poseAt(t);
    const Vec2 y = q.center + (1.1 + uniform(0.05, 1.0)) * Vec2(std::cos(phi), std::sin(phi));
    LipState x;
    x << y.x(), uniform(-0.3, 0.3), y.y(), uniform(-0.3, 0.3), uniform(-0.5, 0.5);
    if (!c.polytopes[0].polytope.contains(y) || movingClearance(s, 0, outputOf(x), t) < 0.05) continue;
    CorridorMpc mpc(s, c, opt);
    const CorridorMpc::Solve sol = mpc.solve(x, trial % 2 ? Foot::Left : Foot::Right, t, true);
    if (sol.step.recovery != Recovery::None || sol.instance.swept.empty()) continue;
    ++solved;
    LipState xk = x;
    PathClearance along;
    for (int k = 0; k < opt.mpc.N; ++k) {
      const LipInput u = sol.step.plan.segment<3>(3 * k);
      addStepClearance(s, opt.lip, xk, u, t + k * opt.lip.T, opt.lip.T, &along);
      xk = lip.A * xk + lip.B * u;
    }
    EXPECT_GE(along.moving.value, -1e-7) << "trial " << trial;
    close += along.moving.value < 0.3;
  }
  std::printf("swept rows: %d programs solved, %d with a planned clearance below 0.3 m\n", solved, close);
  EXPECT_GT(solved, 50);
  EXPECT_GE(close, 20);  // the obstacle was in the way, not far off (measured: 30)
}

/// A disc crossing an empty room's start-goal line as the LIP gets there: the paper's barriers (10), at the step
/// instants only, let the disc in between them; the swept rows do not.
Scene crossingRoom() {
  Scene s;
  s.name = "crossing-room";
  s.workspace = Box2{{0, 0}, {10, 10}};
  s.robot_radius = 0.5;
  s.start = Vec2(1, 5), s.goal = Vec2(9, 5);
  MovingObstacle o;
  o.semi_axes = Vec2(0.5, 0.5);
  o.path = {{2, Vec2(5, 9), 0}, {26, Vec2(5, 1), 0}};
  o.loop = LoopMode::PingPong;
  s.moving_obstacles.push_back(o);
  return s;
}

TEST(SweptSafety, ThePapersBarriersEnterBetweenStepsAndTheSweptRowsDoNot) {
  const Scene s = crossingRoom();
  auto cr = buildCorridorForScene(s, {});
  ASSERT_TRUE(cr.ok) << cr.reason;
  SequentialMpcOptions paper;
  paper.mpc.moving_barriers = MovingBarriers::Discrete;
  const PlanResult a = runSequentialMpc(s, cr.corridor.corridor, paper);
  EXPECT_EQ(a.status, PlanStatus::Collided) << a.reason;
  EXPECT_LT(a.clearance.moving.value, 0);
  EXPECT_NE(a.reason.find("moving obstacle 0"), std::string::npos) << a.reason;
  // The entry is between the step instants: at every one the disc was clear of the obstacle (what (10) checks;
  // for a disc the inflated ellipse is exact).
  for (const PlanStep& st : a.steps) EXPECT_GE(movingClearance(s, 0, outputOf(st.x), st.t), 0) << "step " << st.k;
  const double t_in = a.clearance.moving.t;
  const SequentialMpcOptions swept;
  const PlanResult b = runSequentialMpc(s, cr.corridor.corridor, swept);
  EXPECT_EQ(b.status, PlanStatus::Reached) << b.reason;
  EXPECT_GE(b.clearance.moving.value, 0);
  std::printf("crossing room: the paper's barriers %s with clearance %.4f m at t = %.3f s; swept rows %s, clearance "
              "%.4f m\n", toString(a.status), a.clearance.moving.value, t_in, toString(b.status),
              b.clearance.moving.value);
}

TEST(SweptSafety, AnEnteringPlanIsCollidedInTheFileAndTheExitCode) {
  const std::string dir = testing::TempDir() + "/swept_cli";
  std::filesystem::create_directories(dir);
  saveScene(crossingRoom(), dir + "/room.json");
  const std::string exe = STRIDE_EXE;
  for (bool discrete : {true, false}) {
    const std::string plan = dir + (discrete ? "/paper.json" : "/swept.json");
    const std::string cmd = exe + " plan " + dir + "/room.json -q -o " + plan +
                            (discrete ? " --discrete-moving-barriers" : "");
    const int code = WEXITSTATUS(std::system(cmd.c_str()));
    std::ifstream in(plan);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(code, discrete ? 3 : 0);
    EXPECT_EQ(j["status"], discrete ? "collided" : "reached");
    EXPECT_EQ(j["params"]["moving_barriers"], discrete ? "discrete" : "swept");
    EXPECT_EQ(j["min_moving_clearance"].get<double>() < 0, discrete);
    EXPECT_EQ(j["min_moving_clearance_at"]["obstacle"], 0);
    EXPECT_GE(j["min_static_clearance"].is_null() ? 1.0 : j["min_static_clearance"].get<double>(), 0);
  }
}

TEST(SweptSafety, NoEntriesOnGeneratedCrossingScenes) {
  // 30 Fig. 7-class rooms (crossing_scenes.h, seed 11, not a development set): no run's continuous path enters an
  // obstacle, static or moving, and most reach the goal (measured on 320 others: 94 %; failures are `infeasible`).
  int reached = 0;
  const int scenes = 30;
  for (int i = 0; i < scenes; ++i) {
    const Scene s = generateCrossingScene(i, 11);
    auto cr = buildCorridorForScene(s, {});
    ASSERT_TRUE(cr.ok) << s.name << ": " << cr.reason;
    const PlanResult plan = runSequentialMpc(s, cr.corridor.corridor, {});
    EXPECT_FALSE(plan.clearance.entered()) << s.name << ": " << plan.reason;
    EXPECT_NE(plan.status, PlanStatus::Collided) << s.name << ": " << plan.reason;
    reached += plan.status == PlanStatus::Reached;
    if (plan.status != PlanStatus::Reached) std::printf("%s: %s\n", s.name.c_str(), plan.reason.c_str());
  }
  std::printf("crossing scenes (seed 11): %d of %d reached, none entered an obstacle\n", reached, scenes);
  EXPECT_GE(reached, scenes * 8 / 10);
}

TEST(SweptSafety, NoEntriesOnGeneratedTrafficScenes) {
  // 20 traffic rooms (traffic_scenes.h, seed 17, not a development set), 5 of each motion: ellipses that turn in
  // place, come head-on down the route, walk ahead of the robot or patrol a loop. No run's continuous path enters
  // an obstacle, static or moving (with the paper's discrete barriers (10), 13 of these 20 plans enter a moving
  // ellipse between step instants, measured); most reach the goal (on the 40 rooms of seed 201: 37 reached, 1
  // stuck, 2 infeasible).
  int reached = 0, scenes = 0;
  for (TrafficMotion motion : kTrafficMotions) {
    TrafficSceneOptions opt;
    opt.motion = motion;
    for (int i = 0; i < 5; ++i, ++scenes) {
      const Scene s = generateTrafficScene(i, 17, opt);
      auto cr = buildCorridorForScene(s, {});
      ASSERT_TRUE(cr.ok) << s.name << ": " << cr.reason;
      const PlanResult plan = runSequentialMpc(s, cr.corridor.corridor, {});
      EXPECT_FALSE(plan.clearance.entered()) << s.name << " (" << toString(motion) << "): " << plan.reason;
      EXPECT_NE(plan.status, PlanStatus::Collided) << s.name << ": " << plan.reason;
      reached += plan.status == PlanStatus::Reached;
      if (plan.status != PlanStatus::Reached)
        std::printf("%s (%s): %s\n", s.name.c_str(), toString(motion), plan.reason.c_str());
    }
  }
  std::printf("traffic scenes (seed 17): %d of %d reached, none entered an obstacle\n", reached, scenes);
  EXPECT_GE(reached, scenes * 8 / 10);
}

}  // namespace
}  // namespace stride
