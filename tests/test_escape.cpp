// The last resorts of a failed MPC(i) (planner/mpc/recovery.h, escape_step.h) and the keep-out ahead of moving
// obstacles (MpcParams::moving_lead), against independent references: the closed-form LIP path (lipStateAt) and
// the certified path clearance (path_clearance.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "planner/geometry/ellipse_distance.h"
#include "planner/geometry/hpolytope.h"
#include "planner/lip/step_hull.h"
#include "planner/mpc/corridor_mpc.h"
#include "planner/mpc/escape_step.h"
#include "planner/mpc/path_clearance.h"
#include "planner/mpc/recovery.h"
#include "planner/mpc/swept_barrier.h"
#include "tests/free_box.h"

namespace stride {
namespace {

std::mt19937 rng(23);
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

LipState randomState(double speed) {
  LipState x;
  x << uniform(-1, 1), uniform(-speed, speed), uniform(-1, 1), uniform(-speed, speed), uniform(-M_PI, M_PI);
  return x;
}

/// Digit's travel bound: the retry's recovery_delta_max equal to delta_max (no constant loosening).
MpcParams digitLikeParams() {
  MpcParams p;
  p.delta_max = p.recovery_delta_max = 0.14;
  return p;
}

}  // namespace

TEST(Escape, CaptureStepTravelIsTheClosedFormStop) {
  // The foot at the DCM: the COM moves |v| (1 - e^{-omega T}) / omega in one step and ends at rest over the foot's
  // side, by the closed-form LIP path.
  LipParams lp;
  const LipDiscrete lip = discretize(lp);
  for (int trial = 0; trial < 200; ++trial) {
    const LipState x0 = randomState(1.5);
    const Vec2 xi = dcmOf(x0, lip.omega);
    const LipInput u(xi.x() - x0(0), xi.y() - x0(2), 0);
    const LipState x1 = lipStateAt(lp, x0, u, lp.T);
    EXPECT_NEAR(captureStepTravel(x0, lip), (outputOf(x1) - outputOf(x0)).norm(), 1e-12) << trial;
    EXPECT_NEAR((dcmOf(x1, lip.omega) - xi).norm(), 0, 1e-9) << trial;  // the DCM stays on the foot
  }
}

TEST(Escape, AFastRobotGetsAStepWithinTheCaptureStepsTravel) {
  // In a free room a robot swaying at about 0.7-1.6 m/s, its DCM within the placed foot's reach, cannot keep a
  // step's travel within delta_max = 0.14 m; the looser retry allows the capture step's travel, so every such
  // state gets a solved step, and that step travels no further than the capture step (x 1.01).
  const LipDiscrete lip = discretize(LipParams{});
  const MpcParams params = digitLikeParams();
  int fast = 0;
  for (int trial = 0; trial < 60; ++trial) {
    MpcInstance inst;
    inst.polytope = boxPolytope(Box2{{-10, -10}, {10, 10}});
    inst.first_foot = trial % 2 ? Foot::Left : Foot::Right;
    const double th = uniform(-M_PI, M_PI), side = inst.first_foot == Foot::Left ? 1 : -1;
    const Vec2 fwd(std::cos(th), std::sin(th)), left(-std::sin(th), std::cos(th));
    const Vec2 d = uniform(-0.1, 0.5) * fwd + side * uniform(0.2, 0.45) * left;  // DCM - COM, inside the reach
    inst.x0 << 0, lip.omega * d.x(), 0, lip.omega * d.y(), th;
    inst.waypoint = 5 * fwd;
    const double capture = captureStepTravel(inst.x0, lip);
    if (capture <= params.delta_max) continue;
    ++fast;
    const StepSolve s = solveWithRecovery(inst, lip, params, SolverKind::Fast, SolveOptions{}, Eigen::VectorXd());
    ASSERT_NE(s.recovery, Recovery::Failed) << trial;
    const LipState x1 = lip.A * inst.x0 + lip.B * LipInput(s.plan.head<3>());
    EXPECT_LE((outputOf(x1) - outputOf(inst.x0)).norm(), 1.01 * capture + 1e-6) << trial;
  }
  EXPECT_GT(fast, 40);
}

TEST(Escape, EveryEscapeStepStaysInACorridorPolytopeAndClearOfTheObstacle) {
  // Three overlapping boxes H_{i-1}, H_i, H_{i+1}, the robot in one of them, and a disc near it at random times:
  // an escape step, when one is found, keeps its whole continuous path inside one of them and the robot's true radius
  // clear of the disc (certified clearance along the closed-form path); some escapes leave H_i for a neighbour.
  Scene scene;
  scene.workspace = Box2{{-5, -5}, {15, 15}};
  scene.robot_radius = 0.5;
  MovingObstacle o;
  o.semi_axes = Vec2(0.5, 0.5);
  o.path = {{0, Vec2(6, -1), 0}, {20, Vec2(0, 5), 0}};
  o.loop = LoopMode::PingPong;
  scene.moving_obstacles.push_back(o);
  const std::vector<HPolytope> H = {boxPolytope(Box2{{0, 0}, {3, 1.6}}), boxPolytope(Box2{{2.5, 0}, {4, 4}}),
                                    boxPolytope(Box2{{3.5, 3}, {7, 4}})};
  const LipParams lp;
  const LipDiscrete lip = discretize(lp);
  const MpcParams params = digitLikeParams();
  const double margin = 0.2;
  int found = 0, outside_own = 0;
  for (int trial = 0; trial < 600; ++trial) {
    MpcInstance inst;
    inst.previous_polytope = H[0], inst.polytope = H[1], inst.next_polytope = H[2];
    inst.x0 << uniform(0.1, 6.9), uniform(-0.8, 0.8), uniform(0.1, 3.9), uniform(-0.8, 0.8), uniform(-M_PI, M_PI);
    if (std::none_of(H.begin(), H.end(), [&](const HPolytope& h) { return h.margin(outputOf(inst.x0)) > 0; }))
      continue;
    inst.first_foot = trial % 2 ? Foot::Left : Foot::Right;
    inst.moving_margin = margin;
    const double t = uniform(0, 40);
    inst.swept = sweptObstacles(o, 0, scene.robot_radius + margin, t, lp.T, params.N, 2.8);
    const std::optional<EscapeStep> e = escapeStep(inst, lip, params);
    if (!e) continue;
    ++found;
    const Vec2 x0 = outputOf(inst.x0), xi0 = dcmOf(inst.x0, lip.omega);
    const std::vector<Vec2> polygon = stepHullVertices(stepHull(lip.omega, lip.T), x0, xi0, x0 + e->u.head<2>());
    const auto inside = [&](const HPolytope& h) {
      return std::all_of(polygon.begin(), polygon.end(), [&](const Vec2& p) { return h.margin(p) >= -1e-9; });
    };
    EXPECT_TRUE(inside(H[0]) || inside(H[1]) || inside(H[2])) << trial;
    outside_own += !inside(H[1]);
    PathClearance along;
    addStepClearance(scene, lp, inst.x0, e->u, t, lp.T, &along);
    EXPECT_GE(along.moving.value, -1e-6) << trial;
  }
  EXPECT_GT(found, 100);
  EXPECT_GT(outside_own, 0);
}

TEST(Escape, TheLeadKeepsTheRobotOffTheObstaclesWayAhead) {
  // A piece with the keep-out `ahead`: its support bounds the grown obstacle at c1 + ahead as well as the piece's
  // own sweep, so a solved plan with moving_lead keeps every step's path clear of the place the obstacle reaches
  // moving_lead seconds on.
  for (int trial = 0; trial < 200; ++trial) {
    SweptObstacle s;
    s.c0 = Vec2(uniform(-1, 1), uniform(-1, 1));
    s.c1 = s.c0 + Vec2(uniform(-0.2, 0.2), uniform(-0.2, 0.2));
    s.ahead = Vec2(uniform(-1, 1), uniform(-1, 1));
    s.semi_axes = Vec2(uniform(0.2, 1), uniform(0.2, 1));
    s.yaw0 = s.yaw1 = uniform(-3, 3);
    s.radius = 0.5;
    const double phi = uniform(-M_PI, M_PI);
    const Vec2 n(std::cos(phi), std::sin(phi));
    SweptObstacle bare = s;
    bare.ahead.setZero();
    bare.c0 = bare.c1 = s.c1 + s.ahead;
    EXPECT_GE(sweptSupport(s, n), sweptSupport(bare, n) - 1e-12) << trial;
  }
  MovingObstacle o;
  o.semi_axes = Vec2(0.5, 0.5);
  o.path = {{0, Vec2(5, 0.5), 0}, {15, Vec2(5, 5.5), 0}};
  o.loop = LoopMode::PingPong;
  const FreeBox box = freeBoxWith(o);
  const Corridor& c = box.corridor;
  const Scene& s = box.scene;
  SequentialMpcOptions opt;
  opt.mpc.moving_lead = 1.0;
  int solved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double t = uniform(0, 30);
    LipState x;
    x << uniform(1, 4), uniform(0, 0.3), uniform(0.5, 5.5), uniform(-0.2, 0.2), 0;
    if (movingClearance(s, 0, outputOf(x), t) < 0.3) continue;
    CorridorMpc mpc(s, c, opt);
    const CorridorMpc::Solve sol = mpc.solve(x, trial % 2 ? Foot::Left : Foot::Right, t, true);
    if (sol.step.recovery != Recovery::None || sol.instance.swept.empty()) continue;
    ++solved;
    // Step 0's path against the obstacle 1 s past the step's pieces, sampled densely along the closed form.
    for (const SweptObstacle& piece : sol.instance.swept) {
      if (piece.step != 0) continue;
      for (int k = 0; k <= 50; ++k) {
        const Vec2 y = outputOf(lipStateAt(opt.lip, x, sol.step.plan.head<3>(), opt.lip.T * k / 50));
        EXPECT_GE(ellipseSignedDistance(piece.semi_axes, piece.c1 + piece.ahead, piece.yaw1, y) - piece.radius, -1e-7)
            << trial;
      }
    }
  }
  EXPECT_GT(solved, 30);
}

}  // namespace stride
