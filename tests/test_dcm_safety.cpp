// DCM safety (MpcParams::dcm_safety): the LIP path of a step lies in conv{x_k, xi_k, xi_{k+1}}, so the CBF (9) on
// the COM and on the DCM xi = C x + C xdot / omega keeps the continuous path inside H_i, not only the step instants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "planner/corridor/pipeline.h"
#include "planner/geometry/hpolytope.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/scene_io.h"
#include "sample_maps.h"

namespace stride {
namespace {

TEST(DcmSafety, StepPathLiesInTheHullOfComAndDcms) {
  // Support functions: for every direction a, a . x(t) <= max(a . x_k, a . xi_k, a . xi_{k+1}). The hull of the two
  // step instants' COMs alone does not contain the path (the sway bulges out of the chord): counted as a check
  // that the test can fail.
  LipParams lip;
  const double omega = lip.omega();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-1, 1), vel(-0.8, 0.8), off(-0.5, 0.5);
  long chord_violations = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    LipState x0;
    x0 << pos(rng), vel(rng), pos(rng), vel(rng), 0.3 * pos(rng);
    LipInput u(off(rng), off(rng), 0.1 * pos(rng));
    const LipState x1 = lipStateAt(lip, x0, u, lip.T);
    const Vec2 c0 = outputOf(x0), xi0 = dcmOf(x0, omega), xi1 = dcmOf(x1, omega);
    for (int s = 1; s < 40; ++s) {
      const Vec2 y = outputOf(lipStateAt(lip, x0, u, lip.T * s / 40));
      for (int d = 0; d < 32; ++d) {
        const Vec2 a(std::cos(d * M_PI / 16), std::sin(d * M_PI / 16));
        EXPECT_LE(a.dot(y), std::max({a.dot(c0), a.dot(xi0), a.dot(xi1)}) + 1e-9) << "trial " << trial;
        chord_violations += a.dot(y) > std::max(a.dot(c0), a.dot(outputOf(x1))) + 1e-6;
      }
    }
  }
  EXPECT_GT(chord_violations, 0);
}

TEST(DcmSafety, PlansStayInsideTheirPolytopeBetweenStepInstants) {
  // On every sample map: each step solved with the DCM rows (no Remark 3 retry) from x_k and xi_k inside H_i keeps
  // its continuous LIP path inside H_i (40 samples per step). Without the rows the same count is printed.
  auto run = [](bool dcm, long* steps_checked, long* exits, int* reached) {
    *steps_checked = *exits = *reached = 0;
    SequentialMpcOptions opt;
    opt.mpc.dcm_safety = dcm;
    opt.solve.max_time_ms = 10000;  // the outcome must not depend on the machine's load
    const double omega = opt.lip.omega();
    for (const auto& f : test::sampleMaps()) {
      Scene s = loadScene(f);
      auto cr = buildCorridorForScene(s, {});
      EXPECT_TRUE(cr.ok) << f << ": " << cr.reason;
      const Corridor& c = cr.corridor.corridor;
      PlanResult plan = runSequentialMpc(s, c, opt);
      EXPECT_NE(plan.status, PlanStatus::Collided) << f << ": " << plan.reason;
      *reached += plan.status == PlanStatus::Reached;
      if (plan.status != PlanStatus::Reached) std::printf("%s (DCM %d): %s\n", f.c_str(), dcm, plan.reason.c_str());
      for (const PlanStep& st : plan.steps) {
        const HPolytope& H = c.polytopes[st.mpc_index].polytope;
        if (st.recovery != Recovery::None || H.margin(outputOf(st.x)) < 0 || H.margin(dcmOf(st.x, omega)) < 0) continue;
        ++*steps_checked;
        long out = 0;
        for (int q = 1; q < 40; ++q) out += H.margin(outputOf(lipStateAt(opt.lip, st.x, st.u, opt.lip.T * q / 40))) < -1e-9;
        *exits += out > 0;
        if (dcm) {
          EXPECT_EQ(out, 0) << f << " step " << st.k;
        }
      }
    }
  };
  long checked_dcm, exits_dcm, checked_paper, exits_paper;
  int reached_dcm, reached_paper;
  run(true, &checked_dcm, &exits_dcm, &reached_dcm);
  run(false, &checked_paper, &exits_paper, &reached_paper);
  const int maps = static_cast<int>(test::sampleMaps().size());
  std::printf("DCM safety: %d of %d maps reached, %ld steps checked, %ld left H_i between instants; without: %d reached, "
              "%ld checked, %ld left\n",
              reached_dcm, maps, checked_dcm, exits_dcm, reached_paper, checked_paper, exits_paper);
  EXPECT_EQ(exits_dcm, 0);
  EXPECT_GE(reached_dcm, maps - 1);  // measured 2026-12-14: 24 of 24, as without the rows
}

TEST(DcmSafety, AWallHuggingPlanStaysInsideOnlyWithTheRows) {
  // One box H_0 = [0, 6] x [0, 1] with the goal on its lower face: the cost pulls the COM onto the face, the step
  // instants stay inside by (9), and the sway between them crosses the face unless the DCM rows hold.
  Corridor c;
  c.polytopes.resize(1);
  c.polytopes[0].polytope = boxPolytope(Box2{{0, 0}, {6, 1}});
  Scene s;
  s.workspace = Box2{{-1, -1}, {7, 2}};
  s.robot_radius = 0.1;
  s.start = Vec2(0.5, 0.5), s.goal = Vec2(5.5, 0.0);
  c.waypoints = {s.goal};
  auto exits = [&](bool dcm) {
    SequentialMpcOptions opt;
    opt.mpc.dcm_safety = dcm;
    PlanResult plan = runSequentialMpc(s, c, opt);
    EXPECT_EQ(plan.status, PlanStatus::Reached) << "DCM " << dcm << ": " << plan.reason;
    long out = 0;
    for (const PlanStep& st : plan.steps)
      for (int q = 1; q < 40; ++q)
        out += c.polytopes[0].polytope.margin(outputOf(lipStateAt(opt.lip, st.x, st.u, opt.lip.T * q / 40))) < -1e-9;
    return out;
  };
  // dcm_margin: every step instant after a step solved with the rows has its DCM at least the margin inside.
  {
    SequentialMpcOptions opt;
    opt.mpc.dcm_safety = true;
    opt.mpc.dcm_margin = 0.05;
    PlanResult plan = runSequentialMpc(s, c, opt);
    EXPECT_EQ(plan.status, PlanStatus::Reached) << plan.reason;
    double least = 1e9;
    for (size_t k = 1; k < plan.steps.size(); ++k)
      if (plan.steps[k - 1].recovery == Recovery::None)
        least = std::min(least, c.polytopes[0].polytope.margin(dcmOf(plan.steps[k].x, opt.lip.omega())));
    EXPECT_GE(least, 0.05 - 1e-9);
  }
  const long with_rows = exits(true), without = exits(false);
  std::printf("wall-hugging plan: %ld of 39 samples per step outside H_0 with the DCM rows, %ld without\n", with_rows,
              without);
  EXPECT_EQ(with_rows, 0);
  EXPECT_GT(without, 0);
}

}  // namespace
}  // namespace stride
