// The MPC(i) programs and the sequential MPC (paper Sec. III-B): solver agreement (SQP vs Ipopt), CBF invariance
// at step instants, goal reached on the sample maps, parameter errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>

#include "planner/corridor/pipeline.h"
#include "planner/mpc/corridor_mpc.h"
#include "planner/mpc/crossing_obstacles.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/scene_io.h"
#include "sample_maps.h"

using namespace stride;
using stride::test::sampleMaps;

namespace {

Corridor corridorOf(const Scene& s, SeedPathMethod method = SeedPathOptions{}.method) {
  CorridorPipelineOptions o;
  o.seed_path.method = method;
  auto r = buildCorridorForScene(s, o);
  EXPECT_TRUE(r.ok) << r.reason;
  return r.corridor.corridor;
}

/// Output outside the corridor's union at a step instant (the paper's guarantee of (9)).
int outsideUnionAtStepInstants(const Corridor& c, const PlanResult& plan) {
  int outside = containingPolytope(c, outputOf(plan.final_state)) < 0;
  for (const auto& st : plan.steps) outside += containingPolytope(c, outputOf(st.x)) < 0;
  return outside;
}

}  // namespace

TEST(Mpc, BadParametersGiveClearErrors) {
  MpcParams p;
  p.N = 0;
  try {
    validate(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("N (horizon)"), std::string::npos) << e.what();
  }
  for (double g : {0.0, -0.1, 1.5, std::nan("")}) {
    MpcParams q;
    q.gamma = g;
    EXPECT_THROW(validate(q), std::invalid_argument);
    q = MpcParams{};
    q.gamma_nu = g;
    EXPECT_THROW(validate(q), std::invalid_argument);
  }
  Scene s;
  try {
    runSequentialMpc(s, Corridor{}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("corridor is empty"), std::string::npos) << e.what();
  }
}

TEST(Mpc, CliRejectsBadHorizonAndSolver) {
  std::string map = sampleMaps().front();
  std::string exe = STRIDE_EXE;
  EXPECT_EQ(WEXITSTATUS(std::system((exe + " plan " + map + " --horizon 0 -q 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((exe + " plan " + map + " --solver foo -q 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((exe + " plan /nonexistent.json -q 2>/dev/null").c_str())), 2);
}

TEST(Mpc, InflatedEllipseContainsTheMinkowskiSum) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    MovingObstacle o;
    o.semi_axes = Vec2(0.05 + 3 * U(rng), 0.05 + 3 * U(rng));
    double yaw = 6 * U(rng), r = 0.5;
    o.path = {{0, Vec2(1, 2), yaw}};
    BarrierEllipse e = barrierAt(o, r, 0);
    Eigen::Matrix2d R;
    R << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
    for (int q = 0; q < 64; ++q) {
      double a = 2 * M_PI * q / 64;
      Vec2 local(o.semi_axes.x() * std::cos(a), o.semi_axes.y() * std::sin(a));
      Vec2 n(std::cos(a) / o.semi_axes.x(), std::sin(a) / o.semi_axes.y());  // outward normal, local frame
      Vec2 y = Vec2(1, 2) + R * (local + r * n.normalized());                // boundary of E + disc(r)
      EXPECT_LE(barrierValue(e, y), 1e-12);
    }
  }
}

namespace {

/// Realistic random instances: the closed loop (fast solver) on sample maps with random moving obstacles, every
/// 7th MPC instance, with its warm start; plus a random perturbation of the initial velocity.
std::vector<std::pair<MpcInstance, Eigen::VectorXd>> agreementInstances(size_t count,
                                                                        const SequentialMpcOptions& base) {
  std::vector<std::pair<MpcInstance, Eigen::VectorXd>> out;
  std::mt19937 rng(11);
  std::normal_distribution<double> G(0, 0.05);
  auto maps = sampleMaps();
  for (size_t m = 0; out.size() < count; ++m) {
    Scene s = loadScene(maps[m % maps.size()]);
    // The instances of the measurement in docs/mpc.md ("Agreement"): corridors on RRT* seed paths.
    Corridor c = corridorOf(s, SeedPathMethod::RrtStar);
    addCrossingObstacles(s, c.seed_path, 2, rng);
    SequentialMpcOptions opt = base;
    int k = 0;
    opt.on_instance = [&](const MpcInstance& inst, const Eigen::VectorXd& warm) {
      if (k++ % 7 != 0 || out.size() >= count) return;
      MpcInstance perturbed = inst;
      perturbed.x0(1) += G(rng);
      perturbed.x0(3) += G(rng);
      out.push_back({perturbed, warm});
    };
    runSequentialMpc(s, c, opt);
  }
  return out;
}

/// Nonnegative least squares min ||A l - b|| s.t. l >= 0 (Lawson-Hanson active set), for the KKT check below.
Eigen::VectorXd nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const int m = static_cast<int>(A.cols());
  Eigen::VectorXd l = Eigen::VectorXd::Zero(m);
  std::vector<bool> passive(m, false);
  for (int outer = 0; outer < 3 * m + 10; ++outer) {
    Eigen::VectorXd w = A.transpose() * (b - A * l);
    int j = -1;
    for (int i = 0; i < m; ++i)
      if (!passive[i] && w(i) > 1e-14 && (j < 0 || w(i) > w(j))) j = i;
    if (j < 0) break;
    passive[j] = true;
    for (int inner = 0; inner < 3 * m + 10; ++inner) {
      std::vector<int> P;
      for (int i = 0; i < m; ++i)
        if (passive[i]) P.push_back(i);
      Eigen::MatrixXd AP(A.rows(), P.size());
      for (size_t q = 0; q < P.size(); ++q) AP.col(q) = A.col(P[q]);
      Eigen::VectorXd z = AP.completeOrthogonalDecomposition().solve(b);
      bool all_positive = true;
      for (size_t q = 0; q < P.size(); ++q) all_positive = all_positive && z(q) > 0;
      if (all_positive) {
        l.setZero();
        for (size_t q = 0; q < P.size(); ++q) l(P[q]) = z(q);
        break;
      }
      double alpha = 1;
      for (size_t q = 0; q < P.size(); ++q)
        if (z(q) <= 0) alpha = std::min(alpha, l(P[q]) / (l(P[q]) - z(q)));
      for (size_t q = 0; q < P.size(); ++q) l(P[q]) += alpha * (z(q) - l(P[q]));
      for (int i = 0; i < m; ++i)
        if (passive[i] && l(i) <= 1e-15) passive[i] = false, l(i) = 0;
    }
  }
  return l;
}

/// An independent check that u is a local minimum of p (neither solver's own convergence test): feasible; first-order
/// KKT, with nonnegative multipliers (NNLS) on the rows within 1e-3 of active whose complementarity lambda_i |c_i|
/// (the first-order cost of the gap) is at most 1e-7 of the cost; and the Hessian of the Lagrangian positive
/// semi-definite on the null space of the strongly active rows (second-order necessary condition).
bool isLocalMinimum(const MpcProblem& p, const Eigen::VectorXd& u) {
  Eigen::VectorXd c;
  Eigen::MatrixXd J;
  p.constraints(u, &c, &J);
  if (c.maxCoeff() > 1e-8) return false;
  std::vector<int> active;
  for (int i = 0; i < c.size(); ++i)
    if (c(i) > -1e-3) active.push_back(i);
  const Eigen::VectorXd g = p.costGradient(u);
  const double scale = std::max(1.0, g.lpNorm<Eigen::Infinity>());
  Eigen::MatrixXd JA(active.size(), u.size());
  for (size_t q = 0; q < active.size(); ++q) JA.row(q) = J.row(active[q]);
  Eigen::VectorXd lambda_active = active.empty() ? Eigen::VectorXd() : nnls(JA.transpose(), -g);
  Eigen::VectorXd residual = g;
  if (!active.empty()) residual += JA.transpose() * lambda_active;
  if (residual.lpNorm<Eigen::Infinity>() > 1e-5 * scale) return false;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(c.size());
  std::vector<int> strong;
  for (size_t q = 0; q < active.size(); ++q) {
    lambda(active[q]) = lambda_active(q);
    if (lambda_active(q) * -c(active[q]) > 1e-7 * std::max(1.0, std::abs(p.cost(u)))) return false;
    if (lambda_active(q) > 1e-6 * scale) strong.push_back(static_cast<int>(q));
  }
  Eigen::MatrixXd L = p.costHessian() + p.constraintHessian(u, lambda);
  Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(u.size(), u.size());
  if (!strong.empty()) {
    Eigen::MatrixXd JS(strong.size(), u.size());
    for (size_t q = 0; q < strong.size(); ++q) JS.row(q) = JA.row(strong[q]);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(JS);
    if (lu.rank() == u.size()) return true;  // a vertex: first order suffices
    Z = lu.kernel();
  }
  Eigen::MatrixXd R = Z.transpose() * L * Z;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (R + R.transpose()));
  return eig.eigenvalues().minCoeff() >= -1e-6 * std::max(1.0, L.norm());
}

/// `unexplained_share`: the share of instances where both solvers are optimal at different costs and the SQP's point
/// fails the independent local-minimum check; `not_minimum_share`: SQP-optimal points failing that check (rounded up:
/// one such point in 200 is within 0.3 %; the 1000-instance runs measure the share).
void checkAgreement(size_t count, const MpcParams& params, double unexplained_share = 0.002,
                    double not_minimum_share = 0.003) {
  SequentialMpcOptions base;
  base.mpc = params;
  LipDiscrete lip = discretize(base.lip);
  SolveOptions so;
  auto instances = agreementInstances(count, base);
  int sqp_not_minimum = 0;  // "optimal" SQP results that fail the independent local-minimum check
  int both = 0, agree = 0, only_sqp = 0, only_ipopt = 0, neither = 0, local_minima = 0, unexplained = 0;
  std::vector<double> t_sqp, t_ipopt;
  for (const auto& [inst, warm0] : instances) {
    MpcProblem p(inst, lip, base.mpc);
    Eigen::VectorXd warm = warm0.size() == p.numVars() ? warm0 : p.nominalInputs();
    SolveResult a = solveSqp(p, warm, so), b = solveIpopt(p, warm, so);
    if (a.ok()) sqp_not_minimum += !isLocalMinimum(p, a.u);
    if (a.ok() && b.ok()) {
      ++both;
      t_sqp.push_back(a.time_ms);
      t_ipopt.push_back(b.time_ms);
      EXPECT_LE(a.max_violation, 1e-8);
      EXPECT_LE(b.max_violation, 1e-8);
      double rel = std::abs(a.cost - b.cost) / std::max(1.0, std::abs(b.cost));
      if (rel <= 1e-6) {
        ++agree;
      } else {
        // Explained difference: the program is non-convex ((5) rotation, delta_min, (10)), so both may be local
        // solutions. Explained if both points pass the independent local-minimum check.
        if (isLocalMinimum(p, a.u) && isLocalMinimum(p, b.u)) {
          ++local_minima;
        } else {
          ++unexplained;
          std::printf("unexplained cost difference: sqp %.12g (local minimum: %d) ipopt %.12g (local minimum: %d)\n",
                      a.cost, isLocalMinimum(p, a.u), b.cost, isLocalMinimum(p, b.u));
        }
      }
    } else if (a.ok()) {
      ++only_sqp;
      EXPECT_LE(a.max_violation, 1e-8);
    } else if (b.ok()) {
      ++only_ipopt;
      std::printf("only Ipopt optimal: sqp %s (violation %.3g) ipopt cost %.9g\n", toString(a.status), a.max_violation,
                  b.cost);
    } else {
      ++neither;
    }
  }
  std::sort(t_sqp.begin(), t_sqp.end());
  std::sort(t_ipopt.begin(), t_ipopt.end());
  std::printf(
      "agreement over %zu instances: both optimal %d (same cost %d, different stationary points %d, unexplained %d), "
      "only sqp %d, "
      "only ipopt %d, neither %d; sqp optimal but not a verified local minimum %d; median solve sqp %.3f ms ipopt %.3f "
      "ms\n",
      instances.size(), both, agree, local_minima, unexplained, only_sqp, only_ipopt, neither, sqp_not_minimum,
      t_sqp.empty() ? 0 : t_sqp[t_sqp.size() / 2], t_ipopt.empty() ? 0 : t_ipopt[t_ipopt.size() / 2]);
  EXPECT_GE(both, static_cast<int>(0.95 * instances.size()));
  EXPECT_LE(unexplained, static_cast<int>(unexplained_share * instances.size()));
  EXPECT_LE(sqp_not_minimum, static_cast<int>(std::ceil(not_minimum_share * instances.size())));
  EXPECT_LE(only_ipopt, static_cast<int>(0.01 * instances.size()) + 1);
}

}  // namespace

/// The paper's program: (9), (10) at the step instants, no path, DCM or swept rows.
MpcParams papersProgram() {
  MpcParams p;
  p.moving_barriers = MovingBarriers::Discrete;
  p.path_safety = p.dcm_safety = false;
  return p;
}

// The default program (swept rows, path and DCM rows) and the paper's, each on instances from its own closed loops.
TEST(Mpc, FastSolverAgreesWithIpopt) { checkAgreement(200, MpcParams{}); }
TEST(Mpc, FastSolverAgreesWithIpoptOnThePapersProgram) { checkAgreement(200, papersProgram()); }

// The full 1000-instance runs (~1 min): stride_tests --gtest_also_run_disabled_tests --gtest_filter='*Agree*1000*'
TEST(Mpc, DISABLED_FastSolverAgreesWithIpopt1000) { checkAgreement(1000, MpcParams{}); }
TEST(Mpc, DISABLED_FastSolverAgreesWithIpoptOnThePapersProgram1000) { checkAgreement(1000, papersProgram()); }

TEST(Mpc, GoalReachedOnSampleMapsInsideTheCorridor) {
  SequentialMpcOptions opt;
  for (const auto& f : sampleMaps()) {
    Scene s = loadScene(f);
    Corridor c = corridorOf(s);
    PlanResult plan = runSequentialMpc(s, c, opt);
    EXPECT_EQ(plan.status, PlanStatus::Reached) << f << ": " << plan.reason;
    EXPECT_LE((outputOf(plan.final_state) - s.goal).norm(), opt.goal_tolerance + 1e-12);
    EXPECT_EQ(outsideUnionAtStepInstants(c, plan), 0) << f;
    EXPECT_GE(plan.clearance.statics.value, 0) << f;  // along the whole continuous path
  }
}

TEST(Mpc, NoEntryWithMovingObstaclesOnTheSampleMaps) {
  // 3 random crossing ellipses on every third sample map: no run enters an obstacle anywhere along its continuous
  // path (the outcome would be `collided`), and the step instants stay in the corridor's union.
  SequentialMpcOptions opt;
  std::mt19937 rng(7);
  auto maps = sampleMaps();
  int reached = 0, runs = 0;
  double closest = 1e300;
  for (size_t m = 0; m < maps.size(); m += 3) {
    Scene s = loadScene(maps[m]);
    Corridor c = corridorOf(s);
    addCrossingObstacles(s, c.seed_path, 3, rng);
    PlanResult plan = runSequentialMpc(s, c, opt);
    ++runs;
    reached += plan.status == PlanStatus::Reached;
    EXPECT_NE(plan.status, PlanStatus::Collided) << maps[m] << ": " << plan.reason;
    EXPECT_FALSE(plan.clearance.entered()) << maps[m];
    EXPECT_EQ(outsideUnionAtStepInstants(c, plan), 0) << maps[m];
    closest = std::min(closest, plan.clearance.moving.value);
  }
  std::printf("moving obstacles: %d of %d runs reached the goal; closest approach of the disc %.4f m\n", reached, runs,
              closest);
  EXPECT_GE(reached, runs - 2);
}

TEST(Mpc, SwitchDepthDelaysMpcOfTheNextPolytopeAndIsCapped) {
  // Two overlapping boxes: H_0 = [0, 2] x [0, 1], H_1 = [1.5, 4] x [0, 1]; w_1 (in H_0 and H_1) is (1.75, 0.5),
  // 0.25 m deep in H_1, so the switch depth is capped at 0.125 m.
  auto box = [](double x0, double x1) {
    HPolytope h;
    h.addFace(Vec2(1, 0), x1), h.addFace(Vec2(-1, 0), -x0), h.addFace(Vec2(0, 1), 1), h.addFace(Vec2(0, -1), 0);
    return h;
  };
  Corridor c;
  c.polytopes.resize(2);
  c.polytopes[0].polytope = box(0, 2), c.polytopes[1].polytope = box(1.5, 4);
  c.waypoints = {Vec2(1.75, 0.5), Vec2(3.5, 0.5)};
  Scene s;
  s.workspace = Box2{{0, 0}, {4, 1}};
  for (double depth : {0.0, 0.1, 0.5}) {
    SequentialMpcOptions o;
    o.switch_depth = depth;
    CorridorMpc mpc(s, c, o);
    const double expected = std::min(depth, 0.125);
    EXPECT_DOUBLE_EQ(mpc.switchDepth(0), expected);
    auto at = [](double x) {  // at rest: the DCM is the COM
      LipState s;
      s << x, 0, 0.5, 0, 0;
      return s;
    };
    EXPECT_EQ(mpc.advance(at(1.5 + 0.5 * expected)), expected > 0 ? 0 : 1) << "depth " << depth;
    EXPECT_EQ(mpc.advance(at(1.5 + expected)), 1) << "depth " << depth;  // w_1 itself always switches
  }
}

TEST(Mpc, TheMarginsInflateTheMovingBarriers) {
  // SequentialMpcOptions::moving_margin and the planner's safety margin (pipeline.safety_margin): the moving
  // obstacles of MPC(i) are grown by radius + both (the swept pieces and the paper's inflated ellipses alike); the
  // polytope (the static obstacles' corridor, built by the caller) is the same.
  Corridor c;
  c.polytopes.resize(1);
  c.polytopes[0].polytope.addFace(Vec2(1, 0), 4), c.polytopes[0].polytope.addFace(Vec2(-1, 0), 0);
  c.polytopes[0].polytope.addFace(Vec2(0, 1), 2), c.polytopes[0].polytope.addFace(Vec2(0, -1), 0);
  c.waypoints = {Vec2(3.5, 1)};
  Scene s;
  s.workspace = Box2{{0, 0}, {4, 2}};
  s.robot_radius = 0.5;
  MovingObstacle o;
  o.semi_axes = Vec2(0.3, 0.3);
  o.path = {{0, Vec2(2.5, 1), 0}};
  s.moving_obstacles.push_back(o);
  LipState x;
  x << 1, 0, 1, 0, 0;
  const Vec2 probe(2.5 - 0.85, 1);  // 0.85 m from the centre: outside 0.3 + 0.5, inside 0.3 + 0.5 + 0.1
  for (const auto& [moving, safety] : {std::pair{0.0, 0.0}, std::pair{0.1, 0.0}, std::pair{0.0, 0.1}}) {
    const double margin = moving + safety;
    SequentialMpcOptions opt;
    opt.moving_margin = moving;
    opt.pipeline.safety_margin = safety;
    CorridorMpc swept(s, c, opt);
    const CorridorMpc::Solve grown = swept.solve(x, Foot::Left, 0, true);
    ASSERT_FALSE(grown.instance.swept.empty());
    for (const SweptObstacle& p : grown.instance.swept) EXPECT_DOUBLE_EQ(p.radius, 0.5 + margin);
    opt.mpc.moving_barriers = MovingBarriers::Discrete;
    CorridorMpc mpc(s, c, opt);
    const CorridorMpc::Solve sol = mpc.solve(x, Foot::Left, 0, true);
    ASSERT_EQ(sol.instance.moving.size(), 1u);
    const double h = barrierValue(sol.instance.moving[0][0], probe);
    if (margin == 0) EXPECT_GT(h, 0);
    else EXPECT_LT(h, 0);
    EXPECT_EQ(sol.instance.polytope.b, c.polytopes[0].polytope.b);
  }
}

TEST(Mpc, HeadingFrameInputWeightsMakeThePlanIndependentOfTheWorldsOrientation) {
  // The same MPC(i) instance, and the instance rotated by alpha about the origin (state, polytope, waypoint): with
  // W3 in the heading frame the optimal inputs are the rotated ones, u^theta unchanged; with an anisotropic W3 in
  // the world frame, (14) as written, they are not.
  auto instance = [](double alpha) {
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(alpha).toRotationMatrix();
    MpcInstance inst;
    const Vec2 p = R * Vec2(0.3, 0.1), v = R * Vec2(0.25, -0.2);
    inst.x0 << p.x(), v.x(), p.y(), v.y(), 0.2 + alpha;
    inst.first_foot = Foot::Right;
    inst.polytope.addFace(R * Vec2(1, 0), 3), inst.polytope.addFace(R * Vec2(-1, 0), 1);
    inst.polytope.addFace(R * Vec2(0, 1), 0.6), inst.polytope.addFace(R * Vec2(0, -1), 0.5);
    inst.waypoint = R * Vec2(1.5, 0.4);
    return inst;
  };
  const LipDiscrete lip = discretize(LipParams{});
  auto solve = [&](const MpcParams& params, double alpha) {
    const MpcProblem p(instance(alpha), lip, params);
    SolveOptions so;
    const SolveResult r = solveIpopt(p, p.nominalInputs(), so);
    EXPECT_TRUE(r.ok()) << toString(r.status);
    return r.u;
  };
  for (bool heading_frame : {true, false}) {
    MpcParams params;
    params.W3 = Eigen::Vector3d(0.1, 10, 0.1);
    params.input_weights_in_heading_frame = heading_frame;
    const Eigen::VectorXd u0 = solve(params, 0);
    double worst = 0;
    for (double alpha : {0.7, M_PI / 2, 2.5, -2.0}) {
      const Eigen::VectorXd ua = solve(params, alpha);
      const Eigen::Matrix2d R = Eigen::Rotation2Dd(alpha).toRotationMatrix();
      for (int k = 0; k < params.N; ++k) {
        worst = std::max(worst, (Vec2(ua.segment<2>(3 * k)) - R * Vec2(u0.segment<2>(3 * k))).norm());
        worst = std::max(worst, std::abs(ua(3 * k + 2) - u0(3 * k + 2)));
      }
    }
    if (heading_frame)
      EXPECT_LT(worst, 1e-5);
    else
      EXPECT_GT(worst, 1e-3);  // the world-frame weights do depend on the orientation: the check can fail
  }
}

TEST(Mpc, AFacingPointKeepsTheHeadingWhileTheWaypointIsBehind) {
  // A robot facing +x with its waypoint 0.3 m behind it: aimed at the waypoint, (12)'s theta_des turns the robot
  // round; with the way ahead as its facing point it steps back with its heading kept.
  MpcInstance inst;
  inst.x0 << 0, 0, 0, 0, 0;
  inst.first_foot = Foot::Right;
  inst.polytope.addFace(Vec2(1, 0), 3), inst.polytope.addFace(Vec2(-1, 0), 3);
  inst.polytope.addFace(Vec2(0, 1), 1), inst.polytope.addFace(Vec2(0, -1), 1);
  inst.waypoint = Vec2(-0.3, 0);
  const LipDiscrete lip = discretize(LipParams{});
  const MpcParams params;
  auto finalHeading = [&](const MpcInstance& i) {
    const MpcProblem p(i, lip, params);
    const SolveResult r = solveIpopt(p, p.nominalInputs(), SolveOptions{});
    EXPECT_TRUE(r.ok()) << toString(r.status);
    double th = i.x0(4);
    for (int k = 0; k < params.N; ++k) th += r.u(3 * k + 2);
    return std::pair{th, predictedOutputs(lip, i.x0, r.u).back()};
  };
  const auto [turned, turned_at] = finalHeading(inst);
  inst.facing = Vec2(5, 0);
  const auto [kept, kept_at] = finalHeading(inst);
  EXPECT_GT(std::abs(turned), 0.5);  // aimed at the waypoint it turns round (the check can fail)
  EXPECT_LT(std::abs(kept), 0.02);
  EXPECT_LT(kept_at.x(), -0.1);  // and still goes back toward the waypoint
}
