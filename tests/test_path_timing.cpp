// The schedule along the corridor (planner/mpc/path_timing.h): its search on random crossings against an
// independent sampling of the clearance and against the simplest schedules (wait, then walk), and the LIP and
// Digit on a room whose passage two discs sweep in turn, and on three generated crossing rooms where a disc walks
// at the waiting robot or comes along the passage at the walking one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "control/digit/digit_model.h"
#include "loop/corridor_run.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/path_timing.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/scene_io.h"

using namespace stride;

namespace {

constexpr double kRadius = 0.5, kSpeed = 0.3;

/// A straight path of length L along x and 1-2 discs that cross it (once or back and forth) at 0.2-0.5 m/s.
Scene randomCrossing(std::mt19937& rng, double L) {
  std::uniform_real_distribution<double> u(0, 1);
  Scene s;
  s.workspace = Box2{{-5, -8}, {L + 5, 8}};
  s.start = Vec2(0, 0), s.goal = Vec2(L, 0);
  const int n = 1 + static_cast<int>(u(rng) * 2);
  for (int j = 0; j < n; ++j) {
    MovingObstacle o;
    const double r = 0.3 + 0.4 * u(rng), x = 1.5 + (L - 3) * u(rng), v = 0.2 + 0.3 * u(rng);
    const double angle = (0.5 + u(rng)) * M_PI / 2, t_cross = 2 + 30 * u(rng);  // when it is on the path
    o.semi_axes = Vec2(r, r);
    const Vec2 d(std::cos(angle), std::sin(angle));
    const double half = 4 + 2 * u(rng);
    o.path = {{t_cross - half / v, Vec2(x, 0) - half * d, 0}, {t_cross + half / v, Vec2(x, 0) + half * d, 0}};
    o.loop = u(rng) < 0.5 ? LoopMode::Once : LoopMode::PingPong;
    s.moving_obstacles.push_back(o);
  }
  return s;
}

/// The smallest clearance (the disc of kRadius at the path's point) of the schedule over [from, to], sampled
/// every 0.01 s.
double sampledClearance(const Scene& s, const SchedulePath& path, const PathSchedule& q, double from, double to) {
  double c = 1e300;
  for (double t = from; t <= to + 1e-12; t += 0.01)
    for (const MovingObstacle& o : s.moving_obstacles)
      c = std::min(c, movingClearance(o, o.poseAt(t), kRadius, path.pointAt(q.at(t))));
  return c;
}

/// Whether "wait `wait` layers at s0, then walk at full speed" keeps every layer open as searchSchedule defines
/// it (the disc grown by the clearance and half a layer's motion of both, at the layer's time and within the
/// slack of it), and when it arrives (layer).
int waitThenWalkArrival(const Scene& s, const SchedulePath& path, double s0, int wait, const PathTimingOptions& o) {
  const double ds = kSpeed * o.dt;
  const int walk = static_cast<int>(std::ceil((path.length() - s0) / ds - 1e-9));
  const int slack = static_cast<int>(std::lround(o.slack / o.dt));
  for (int n = 1; n <= wait + walk; ++n) {
    const double sn = std::min(path.length(), s0 + std::max(0, n - wait) * ds);
    for (const MovingObstacle& ob : s.moving_obstacles) {
      const double v = (ob.path[1].p - ob.path[0].p).norm() / (ob.path[1].t - ob.path[0].t);
      const double r = kRadius + o.clearance + 0.5 * (ds + v * o.dt);
      for (int m = std::max(0, n - slack); m <= n + slack; ++m) {
        const double rm = parkedFrom(ob, m * o.dt) ? kRadius : r;  // at rest for good: its disc alone
        if (movingClearance(ob, ob.poseAt(m * o.dt), rm, path.pointAt(sn)) < 0) return -1;
      }
    }
  }
  return wait + walk;
}

}  // namespace

TEST(PathTiming, SchedulePathPointsAndProjection) {
  const SchedulePath p({Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)});
  EXPECT_DOUBLE_EQ(p.length(), 7);
  EXPECT_TRUE(p.pointAt(5).isApprox(Vec2(3, 2)));
  EXPECT_TRUE(p.pointAt(-1).isApprox(Vec2(0, 0)));
  EXPECT_TRUE(p.pointAt(9).isApprox(Vec2(3, 4)));
  EXPECT_NEAR(p.project(Vec2(3.5, 1), 4, 2), 4, 1e-12);
  // Only the arc lengths within reach of `near` are candidates: near 0, the second leg is out of reach.
  EXPECT_NEAR(p.project(Vec2(3.5, 3), 0, 2), 2, 1e-12);
}

TEST(PathTiming, WithoutObstaclesTheScheduleWalksAtFullSpeed) {
  Scene s;
  const SchedulePath path({Vec2(0, 0), Vec2(6, 0)});
  const PathTimingOptions o;
  const PathSchedule q = searchSchedule(s, path, kRadius, kSpeed, 0, 10, o);
  ASSERT_TRUE(q.arrives);
  EXPECT_EQ(static_cast<int>(q.s.size()) - 1, static_cast<int>(std::ceil(6 / (kSpeed * o.dt) - 1e-9)));
  EXPECT_DOUBLE_EQ(q.at(10 + 10), 3);
  EXPECT_DOUBLE_EQ(q.s.back(), 6);
}

TEST(PathTiming, SchedulesOnRandomCrossingsStayClearAndArriveNoLaterThanWaitingThenWalking) {
  // 300 random straight paths with 1-2 crossing discs: every schedule moves at most one cell per layer, keeps
  // the disc grown by the clearance off every obstacle at every 0.01 s of its span (sampled independently of
  // the search's cells), and arrives no later than the best "wait, then walk" schedule that is clear.
  std::mt19937 rng(7);
  const PathTimingOptions o;
  const double ds = kSpeed * o.dt;
  int arrived = 0, waited = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double L = 4 + 8 * std::uniform_real_distribution<double>(0, 1)(rng);
    const Scene s = randomCrossing(rng, L);
    const SchedulePath path({s.start, s.goal});
    const PathSchedule q = searchSchedule(s, path, kRadius, kSpeed, 0, 0, o);
    if (q.s.empty()) continue;  // caught within one layer whatever it does (a disc on the start)
    for (size_t n = 1; n < q.s.size(); ++n) ASSERT_LE(std::abs(q.s[n] - q.s[n - 1]), ds + 1e-9) << trial;
    const double end = (q.s.size() - 1) * o.dt;
    EXPECT_GE(sampledClearance(s, path, q, 0.5 * o.dt, end), o.clearance - 1e-9) << "trial " << trial;
    int best = -1;
    for (int wait = 0; wait <= 400 && best < 0; ++wait) best = waitThenWalkArrival(s, path, 0, wait, o);
    if (best >= 0 && best <= static_cast<int>(std::ceil(o.horizon / o.dt))) {
      ASSERT_TRUE(q.arrives) << trial;
      EXPECT_LE(static_cast<int>(q.s.size()) - 1, best) << trial;
    }
    arrived += q.arrives;
    waited += q.arrives && static_cast<int>(q.s.size()) - 1 > static_cast<int>(std::ceil(L / ds - 1e-9));
  }
  std::printf("[ timing ] %d of 300 arrive, %d of them after waiting\n", arrived, waited);
  EXPECT_GT(arrived, 250);
  EXPECT_GT(waited, 50);  // the crossings are timed to meet the robot: most must be waited for
}

TEST(PathTiming, OnlyADiscThatCoversThePassagesWholeCrossSectionBlocksIt) {
  // A disc stands 0.6 m beside the path at its middle from t = 0 to 60 s. In a passage 4 m wide the robot goes
  // past it (the MPC's barriers take it round); in one 0.6 m wide (for the robot's centre) it waits.
  Scene s;
  MovingObstacle o;
  o.path = {{0, Vec2(5, 0.6), 0}, {60, Vec2(5, 0.6), 0}, {70, Vec2(5, 8), 0}};
  s.moving_obstacles.push_back(o);
  const PathTimingOptions opt;
  const int walk = static_cast<int>(std::ceil(10 / (kSpeed * opt.dt) - 1e-9));
  for (const double half : {2.0, 0.3}) {
    const HPolytope passage = boxPolytope(Box2{{-1, -half}, {11, half}});
    const SchedulePath path({Vec2(0, 0), Vec2(10, 0)}, {&passage});
    const auto [left, right] = path.chordAt(5, opt.half_width);
    EXPECT_NEAR((left - right).norm(), 2 * half, 1e-12);
    const PathSchedule q = searchSchedule(s, path, kRadius, kSpeed, 0, 0, opt);
    ASSERT_TRUE(q.arrives) << half;
    if (half > 1) EXPECT_EQ(static_cast<int>(q.s.size()) - 1, walk);
    else EXPECT_GT((q.s.size() - 1) * opt.dt, 60);  // after the disc has left
  }
}

TEST(PathTiming, TwoDiscsThatTogetherCoverTheCrossSectionBlockIt) {
  // Two discs stand 1.2 m to either side of the path at its middle until t = 40 s, in a passage 4 m wide: the
  // robot's disc with its clearance (1.5 m) does not fit between them (1.4 m), though each alone leaves most of
  // the cross-section open. The schedule waits until they have gone; with one of them it walks past at once.
  MovingObstacle a, b;
  a.path = {{0, Vec2(5, 1.2), 0}, {40, Vec2(5, 1.2), 0}, {50, Vec2(5, 8), 0}};
  b.path = {{0, Vec2(5, -1.2), 0}, {40, Vec2(5, -1.2), 0}, {50, Vec2(5, -8), 0}};
  const PathTimingOptions opt;
  const HPolytope passage = boxPolytope(Box2{{-1, -2}, {11, 2}});
  const SchedulePath path({Vec2(0, 0), Vec2(10, 0)}, {&passage});
  const int walk = static_cast<int>(std::ceil(10 / (kSpeed * opt.dt) - 1e-9));
  Scene both, one;
  both.moving_obstacles = {a, b};
  one.moving_obstacles = {a};
  const PathSchedule q2 = searchSchedule(both, path, kRadius, kSpeed, 0, 0, opt);
  ASSERT_TRUE(q2.arrives);
  // Waits close before them: the chords they cover together are those within 0.44 m of x = 5 (their grown discs,
  // 1.28 m, reach past y = 0 there).
  EXPECT_GT(q2.at(40), 5 - 1.5);
  EXPECT_LT(q2.at(40), 5 - 0.44);
  EXPECT_GT((q2.s.size() - 1) * opt.dt, 40);
  const PathSchedule q1 = searchSchedule(one, path, kRadius, kSpeed, 0, 0, opt);
  ASSERT_TRUE(q1.arrives);
  EXPECT_EQ(static_cast<int>(q1.s.size()) - 1, walk);
}

TEST(PathTiming, WithTheWalkRuleTheScheduleKeepsThePathsPointClearOfMovingDiscsInAWidePassage) {
  // The random crossings of the test above in a passage 6 m wide, which no disc covers alone: with the walk rule
  // (Digit's) the schedule may not walk on into a moving disc's way (the MPC would have to dodge it), so its
  // point keeps the clearance from every disc at every 0.01 s, as on a path without a passage.
  std::mt19937 rng(11);
  PathTimingOptions o;
  o.walk_slack = loop::digitCorridorMpcOptions().timing.walk_slack;
  ASSERT_GE(o.walk_slack, 0);
  int arrived = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double L = 4 + 8 * std::uniform_real_distribution<double>(0, 1)(rng);
    const Scene s = randomCrossing(rng, L);
    const HPolytope passage = boxPolytope(Box2{{-1, -3}, {L + 1, 3}});
    const SchedulePath path({s.start, s.goal}, {&passage});
    const PathSchedule q = searchSchedule(s, path, kRadius, kSpeed, 0, 0, o);
    if (q.s.empty()) continue;
    EXPECT_GE(sampledClearance(s, path, q, 0.5 * o.dt, (q.s.size() - 1) * o.dt), o.clearance - 1e-9)
        << "trial " << trial;
    arrived += q.arrives;
  }
  std::printf("[ timing ] %d of 200 arrive\n", arrived);
  EXPECT_GT(arrived, 150);
}

TEST(PathTiming, ADiscParkedOnThePathGivesTheFallbackThatStaysClear) {
  Scene s;
  MovingObstacle o;
  o.path = {{0, Vec2(3, 3), 0}, {10, Vec2(3, 0), 0}};  // comes to rest on the path at t = 10 s
  s.moving_obstacles.push_back(o);
  const SchedulePath path({Vec2(0, 0), Vec2(6, 0)});
  const PathTimingOptions opt;
  const PathSchedule q = searchSchedule(s, path, kRadius, kSpeed, 0, 0, opt);
  ASSERT_FALSE(q.s.empty());
  EXPECT_FALSE(q.arrives);
  // Clear by the clearance while the disc moves; at rest it blocks only the cells it covers.
  EXPECT_GE(sampledClearance(s, path, q, 0.5 * opt.dt, 10 - opt.dt), opt.clearance - 1e-9);
  EXPECT_GE(sampledClearance(s, path, q, 10, (q.s.size() - 1) * opt.dt), -1e-9);
  EXPECT_LT(q.s.back(), 3 - kRadius - 0.5 + 1e-9);  // waits in front of the disc
  EXPECT_GT(q.s.back(), 3 - kRadius - 0.5 - 0.2);
}

TEST(PathTiming, TheScheduleWaitsOnlyWhereNoDiscComesNearThePathsOwnPoint) {
  // Disc B stands across a narrow passage (x in [7, 9], 0.6 m for the robot's centre) until t = 60 s, so the
  // robot must wait in the wide part before it; disc A stands 0.6 m beside the path at x = 6 there, covering the
  // path's point (grown) up to B's but not the wide passage's cross-section. The schedule walks past A (the
  // barriers take a walking robot round it) but waits, and steps back, only where A's grown disc leaves the path's
  // point clear: a robot waiting in its way could only be pushed.
  Scene s;
  MovingObstacle a, b;
  a.path = {{0, Vec2(6, 0.6), 0}, {60, Vec2(6, 0.6), 0}, {70, Vec2(6, 8), 0}};
  b.path = {{0, Vec2(8, 0.4), 0}, {60, Vec2(8, 0.4), 0}, {70, Vec2(8, 8), 0}};
  s.moving_obstacles = {a, b};
  const PathTimingOptions opt;
  const HPolytope wide = boxPolytope(Box2{{-1, -2}, {7.5, 2}}), narrow = boxPolytope(Box2{{6.5, -0.3}, {9.5, 0.3}});
  const HPolytope after = boxPolytope(Box2{{8.5, -2}, {13, 2}});
  const SchedulePath path({Vec2(0, 0), Vec2(7, 0), Vec2(9, 0), Vec2(12, 0)}, {&wide, &narrow, &after});
  const PathSchedule q = searchSchedule(s, path, kRadius, kSpeed, 0, 0, opt);
  ASSERT_TRUE(q.arrives);
  EXPECT_GT((q.s.size() - 1) * opt.dt, 60);  // after B has left
  const double r = kRadius + opt.clearance, grown = a.semi_axes.x() + r;
  int waits = 0;
  for (size_t n = 1; n < q.s.size(); ++n) {
    if (q.s[n] > q.s[n - 1]) continue;  // walking on
    ++waits;
    const double t = n * opt.dt;
    EXPECT_GE(movingClearance(a, a.poseAt(t), r, path.pointAt(q.s[n])), 0) << "t = " << t << ", s = " << q.s[n];
  }
  EXPECT_GT(waits, 100);
  EXPECT_LT(q.at(30), 6 - std::sqrt(grown * grown - 0.36));  // before A, not in A's way in front of B
}

TEST(PathTiming, TheHeldWaypointIsAnchoredAlongThePathFacingTheWay) {
  // A disc stands across a 0.6 m passage (for the robot's centre) until t = 60 s. While the schedule waits in
  // front of it, the cost's waypoint is at the schedule's arc length, wherever the robot sways or creeps within
  // the replan tolerance (also just past it: the robot steps back), at the robot's own offset across the path,
  // and the heading faces the way, not that point.
  Scene s;
  MovingObstacle o;
  o.path = {{0, Vec2(5, 0.6), 0}, {60, Vec2(5, 0.6), 0}, {70, Vec2(5, 8), 0}};
  s.moving_obstacles.push_back(o);
  PathTimingOptions opt;
  opt.replan_period = 1e9;  // searched once, at t = 0
  const HPolytope passage = boxPolytope(Box2{{-1, -0.3}, {11, 0.3}});
  const SchedulePath path({Vec2(0, 0), Vec2(10, 0)}, {&passage});
  const PathSchedule q = searchSchedule(s, path, kRadius, kSpeed, 0, 0, opt);
  ASSERT_TRUE(q.arrives);
  const double hold = q.at(30);
  ASSERT_NEAR(q.at(30 + opt.lead_time), hold, 1e-12);  // waiting at t = 30 s
  ASSERT_LT(hold, 5 - 2 * kRadius);
  PathTiming timing(s, path, kRadius, kSpeed, opt);
  const Vec2 way(10, 0);
  (void)timing.waypoint(Vec2(0, 0), 0, way);
  for (const double ahead : {-0.2, 0.0, 0.1, 0.25}) {
    const PathTiming::Target target = timing.waypoint(Vec2(hold + ahead, 0.05), 30, way);
    EXPECT_TRUE(target.waypoint.isApprox(Vec2(hold, 0.05), 1e-12)) << ahead << ": " << target.waypoint.transpose();
    ASSERT_TRUE(target.facing.has_value()) << ahead;
    EXPECT_TRUE(target.facing->isApprox(way)) << ahead;
    EXPECT_TRUE(timing.holding());
  }
  // Walking on at its speed, the schedule leaves the MPC's own waypoint in place.
  PathTiming early(s, path, kRadius, kSpeed, opt);
  const PathTiming::Target walk = early.waypoint(Vec2(0, 0), 0, way);
  EXPECT_TRUE(walk.waypoint.isApprox(way));
  EXPECT_FALSE(walk.facing.has_value());
}

namespace {

/// The corridor of the default pipeline (RRT* seed path); throws when there is none.
Corridor defaultCorridor(const Scene& s) {
  const auto c = buildCorridorForScene(s, CorridorPipelineOptions{});
  if (!c.ok) throw std::runtime_error(s.name + ": no corridor: " + c.reason);
  return c.corridor.corridor;
}

Scene sweptPassage() {
  return loadScene(std::string(STRIDE_SOURCE_DIR) + "/tests/data/scenes/two_discs_sweep_the_passage.json");
}

/// A room of tests/data/scenes and its corridor on a Theta* seed path (the pipeline options it was built with).
struct ThetaStarRoom {
  Scene scene;
  CorridorPipelineOptions pipeline;
  Corridor corridor;
};

ThetaStarRoom thetaStarRoom(const std::string& name) {
  ThetaStarRoom room;
  room.scene = loadScene(std::string(STRIDE_SOURCE_DIR) + "/tests/data/scenes/" + name + ".json");
  room.pipeline.seed_path.method = SeedPathMethod::ThetaStar;
  const auto c = buildCorridorForScene(room.scene, room.pipeline);
  if (!c.ok) throw std::runtime_error(name + ": no corridor: " + c.reason);
  room.corridor = c.corridor.corridor;
  return room;
}

/// Digit with its default run options on the room's corridor; the outcome printed.
loop::CorridorRunResult runDigit(const ThetaStarRoom& room) {
  loop::CorridorRunOptions o = loop::digitCorridorRunOptions();
  o.mpc.pipeline = room.pipeline;
  const control::DigitModel model = control::loadDigitModel(control::defaultDigitModelPath());
  const loop::CorridorRunResult r = loop::runCorridor(model, room.scene, room.corridor, o);
  std::printf("[ crossing ] Digit: %s after %.1f s, moving clearance %.3f m at %.1f s, %d capture steps\n",
              toString(r.outcome), r.time, r.clearance.moving.value, r.clearance.moving.t, r.capture_steps);
  return r;
}

}  // namespace

TEST(PathTiming, TheLipWaitsForTwoDiscsThatSweepItsPassageAndReachesTheGoal) {
  // A 13 m room whose last passage two discs sweep back and forth (0.24 and 0.39 m/s). With the schedule the LIP
  // waits before the passage and reaches the goal without touching anything; the paper's sequential MPC walks
  // into the passage and is cornered there (infeasible).
  const Scene s = sweptPassage();
  const Corridor c = defaultCorridor(s);
  SequentialMpcOptions o;
  const PlanResult with = runSequentialMpc(s, c, o);
  o.timing.enabled = false;
  const PlanResult without = runSequentialMpc(s, c, o);
  std::printf("[ passage ] LIP with the schedule: %s at %.1f s, moving clearance %.3f m; without: %s (%s)\n",
              toString(with.status), with.steps.size() * o.lip.T, with.clearance.moving.value,
              toString(without.status), without.reason.c_str());
  EXPECT_EQ(with.status, PlanStatus::Reached) << with.reason;
  // The LIP keeps no margin beyond its radius: a disc passing the waiting robot makes its barrier active (the
  // robot's disc touches the disc's, 3e-9 m clear), and the certified clearance must not go below that.
  EXPECT_GE(with.clearance.moving.value, -kClearanceTolerance);
  EXPECT_GT(with.clearance.statics.value, 0);
}

TEST(PathTiming, DigitWaitsBeforeThePassageAndReachesTheGoal) {
  // The same room with Digit: without the schedule Digit walks into the passage and a disc touches it at 41.5 s;
  // with it Digit waits in front of the passage and goes through when it opens, clear of both discs.
  const Scene s = sweptPassage();
  const Corridor c = defaultCorridor(s);
  const loop::CorridorRunOptions o = loop::digitCorridorRunOptions();
  const control::DigitModel model = control::loadDigitModel(control::defaultDigitModelPath());
  const loop::CorridorRunResult r = loop::runCorridor(model, s, c, o);
  std::printf("[ passage ] Digit: %s after %.1f s, moving clearance %.3f m, static %.3f m\n", toString(r.outcome),
              r.time, r.clearance.moving.value, r.clearance.statics.value);
  EXPECT_EQ(r.outcome, loop::RunOutcome::Reached) << r.reason;
  EXPECT_GT(r.clearance.moving.value, 0.1);
  EXPECT_GT(r.clearance.statics.value, 0);
}

TEST(PathTiming, TheLipWaitsOutOfTheWayOfADiscThatWalksDownItsPath) {
  // A generated crossing room (seed 31, crossing-025) on a Theta* corridor: a disc walks down the robot's path at
  // 0.4 m/s, beside the passage's middle where the LIP plan waits for it. Waiting in its way, the LIP plan was
  // chased into a corner (`infeasible` at 24.9 s); standing only where the disc leaves the path's point clear, it
  // reaches the goal.
  const ThetaStarRoom room = thetaStarRoom("disc_walks_down_the_path");
  SequentialMpcOptions o;
  o.pipeline = room.pipeline;
  const PlanResult r = runSequentialMpc(room.scene, room.corridor, o);
  std::printf("[ crossing ] LIP: %s after %zu steps, moving clearance %.3f m\n", toString(r.status), r.steps.size(),
              r.clearance.moving.value);
  EXPECT_EQ(r.status, PlanStatus::Reached) << r.reason;
  EXPECT_GT(r.clearance.moving.value, 0);
  EXPECT_GT(r.clearance.statics.value, 0);
}

TEST(PathTiming, DigitWaitingForTwoCrossingDiscsIsNotCreptIntoTheirWay) {
  // A generated crossing room (seed 31, crossing-022) on a Theta* corridor: the schedule holds Digit at the foot of
  // a passage that two discs walk down, one of them past the holding point about 1 m away (its disc grown by the
  // robot's touches the held point's). A hold that crept toward the MPC's waypoint with the sway (0.02 m ahead of
  // the robot at every solve) took Digit 0.3 m on into the discs' way, where escape steps ran out and a disc
  // touched it (0.1 mm deep at 22.0 s); anchored along the path, Digit waits clear of both and goes on after.
  const loop::CorridorRunResult r = runDigit(thetaStarRoom("disc_walks_at_the_waiting_robot"));
  EXPECT_EQ(r.outcome, loop::RunOutcome::Reached) << r.reason;
  EXPECT_GT(r.clearance.moving.value, 0.1);
  EXPECT_GT(r.clearance.statics.value, 0);
  EXPECT_EQ(r.capture_steps, 0);
}

TEST(PathTiming, DigitDoesNotWalkOntoTheTrackOfADiscThatComesAlongThePassage) {
  // A generated crossing room (seed 31, crossing-030) on a Theta* corridor: Digit's way turns into a passage along
  // which a disc comes at it (0.37 m/s) while a second one crosses behind it. Neither covers the passage's
  // cross-section, so without the walk rule the schedule walked Digit on onto the disc's track and left the
  // barriers to dodge it sideways: 14 failed solves, capture steps and a contact at 22.2 s. With it Digit waits
  // until the disc has passed the path's point and reaches the goal.
  const loop::CorridorRunResult r = runDigit(thetaStarRoom("disc_comes_along_the_passage"));
  EXPECT_EQ(r.outcome, loop::RunOutcome::Reached) << r.reason;
  EXPECT_GT(r.clearance.moving.value, 0.1);
  EXPECT_GT(r.clearance.statics.value, 0);
}

namespace {

/// A disc of radius r walking from a to b in `period` s and back, for good, from t = 0.
MovingObstacle backAndForth(double r, const Vec2& a, const Vec2& b, double period) {
  MovingObstacle o;
  o.semi_axes = Vec2(r, r);
  o.path = {{0, a, 0}, {period, b, 0}};
  o.loop = LoopMode::PingPong;
  return o;
}

/// A 4 m long passage (2 m wide: 1 m of room for the robot's centre) that a disc walks back and forth for good at
/// 0.5 m/s, faster than the robot: no schedule along it ever clears the disc.
Scene passageADiscWalksForGood() {
  Scene s;
  s.name = "disc walks the passage for good";
  s.workspace = Box2{{0, 0}, {12, 6}};
  s.start = Vec2(1, 3), s.goal = Vec2(11, 3);
  s.static_obstacles = {ConvexPolygon{{{4, 0}, {8, 0}, {8, 2}, {4, 2}}},
                        ConvexPolygon{{{4, 4}, {8, 4}, {8, 6}, {4, 6}}}};
  s.moving_obstacles = {backAndForth(0.45, Vec2(4.5, 3), Vec2(7.5, 3), 6)};
  return s;
}

}  // namespace

TEST(PathTiming, AnOutcomeWithoutAScheduleSaysSoAndSinceWhen) {
  // Where no schedule along the corridor clears the moving obstacles, the robot is left to the barriers: the LIP
  // plan and Digit end without the goal, and the reason says that the path timing found no schedule, and since
  // when. A corridor the disc never comes near gets no such note.
  const Scene s = passageADiscWalksForGood();
  const Corridor c = defaultCorridor(s);
  const PlanResult lip = runSequentialMpc(s, c, SequentialMpcOptions{});
  std::printf("[ passage ] LIP: %s (%s)\n", toString(lip.status), lip.reason.c_str());
  EXPECT_NE(lip.status, PlanStatus::Reached);
  EXPECT_FALSE(lip.clearance.entered()) << lip.reason;
  EXPECT_NE(lip.reason.find("no schedule along the corridor clears the moving obstacles since t = "),
            std::string::npos) << lip.reason;

  loop::CorridorRunOptions o = loop::digitCorridorRunOptions();
  o.time_limit = 30;
  const control::DigitModel model = control::loadDigitModel(control::defaultDigitModelPath());
  const loop::CorridorRunResult digit = loop::runCorridor(model, s, c, o);
  std::printf("[ passage ] Digit: %s (%s)\n", toString(digit.outcome), digit.reason.c_str());
  EXPECT_EQ(digit.outcome, loop::RunOutcome::Timeout) << digit.reason;
  EXPECT_NE(digit.reason.find("no schedule along the corridor clears the moving obstacles since t = "),
            std::string::npos) << digit.reason;

  Scene away = s;
  away.moving_obstacles[0].path = {{0, Vec2(6, 5.5), 0}, {6, Vec2(6.5, 5.5), 0}};  // over the wall, far off
  away.moving_obstacles[0].semi_axes = Vec2(0.2, 0.2);
  const PlanResult free = runSequentialMpc(away, c, SequentialMpcOptions{});
  EXPECT_EQ(free.status, PlanStatus::Reached) << free.reason;
  o.time_limit = 8;
  const loop::CorridorRunResult short_run = loop::runCorridor(model, away, c, o);
  EXPECT_EQ(short_run.outcome, loop::RunOutcome::Timeout);
  EXPECT_EQ(short_run.reason.find("no schedule"), std::string::npos) << short_run.reason;
}
