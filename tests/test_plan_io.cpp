// The plan file sc-plan/1 read back (planner/mpc/plan_io.h): round trips of real plans, errors that name the file
// and the field, and the CLI's --plan replay (stride render / stride run) refusing a plan of another scene.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/lip_pushes.h"
#include "planner/mpc/plan_io.h"
#include "planner/scene/scene_io.h"
#include "sample_maps.h"

using namespace stride;
using stride::test::sampleMaps;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Planned {
  Scene scene;
  Corridor corridor;
  SequentialMpcOptions options;
  PlanResult plan;
  std::string text;  ///< the plan document as `stride plan -o` writes it
};

Planned planFor(const std::string& map, bool with_pushes) {
  Planned p;
  p.scene = loadScene(map);
  auto c = buildCorridorForScene(p.scene, CorridorPipelineOptions{});
  EXPECT_TRUE(c.ok) << map << ": " << c.reason;
  p.corridor = c.corridor.corridor;
  if (with_pushes) {  // re-planning on: the plan file then has "replans" when the kicks leave H_i
    p.options.replan.enabled = true;
    LipPushOptions push;
    push.max_speed_change = 0.3, push.seed = 7;
    p.options.disturb = randomLipPushes(push);
  }
  p.plan = runSequentialMpc(p.scene, p.corridor, p.options);
  p.text = planToJson(p.plan, p.options, p.scene.name, corridorToJson(p.corridor, p.scene.name, {})).dump(1);
  return p;
}

std::string errorOf(const std::string& text) {
  try {
    parsePlan(text, "plans/bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

/// The plan document of `p` with one field changed by `edit`.
std::string edited(const Planned& p, const std::function<void(json&)>& edit) {
  json j = json::parse(p.text);
  edit(j);
  return j.dump();
}

}  // namespace

TEST(PlanFile, RealPlansSurviveAWriteReadRoundTrip) {
  int maps = 0;
  for (const std::string& map : sampleMaps()) {
    if (++maps > 6) break;
    for (bool pushes : {false, true}) {
      const Planned p = planFor(map, pushes);
      const PlanFile back = parsePlan(p.text, map);
      EXPECT_EQ(back.scene, p.scene.name);
      ASSERT_EQ(back.plan.steps.size(), p.plan.steps.size()) << map;
      EXPECT_EQ(back.plan.status, p.plan.status);
      EXPECT_EQ(back.corridor.size(), p.corridor.size());
      EXPECT_EQ(back.options.mpc.N, p.options.mpc.N);
      EXPECT_EQ(back.options.lip.T, p.options.lip.T);
      for (size_t k = 0; k < p.plan.steps.size(); ++k) {
        const PlanStep &a = p.plan.steps[k], &b = back.plan.steps[k];
        EXPECT_EQ(a.k, b.k);
        EXPECT_EQ(a.x, b.x) << map << " step " << k;  // JSON keeps doubles exactly (17 significant digits)
        EXPECT_EQ(a.u, b.u);
        EXPECT_EQ(a.foot, b.foot);
        EXPECT_EQ(a.side, b.side);
        EXPECT_EQ(a.recovery, b.recovery);
        EXPECT_EQ(a.predicted, b.predicted);
      }
      EXPECT_EQ(back.plan.replans.size(), p.plan.replans.size());
      // Written again, the document is the same text.
      const std::string again = planToJson(back.plan, back.options, back.scene,
                                           corridorToJson(back.corridor, back.scene, {})).dump(1);
      EXPECT_EQ(again, p.text) << map;
    }
  }
}

TEST(PlanFile, BadFieldsNameTheFileAndThePath) {
  const Planned p = planFor(sampleMaps().front(), false);
  ASSERT_GE(p.plan.steps.size(), 3u);
  struct Case {
    std::function<void(json&)> edit;
    std::string path, problem;
  };
  const std::vector<Case> cases = {
      {[](json& j) { j["format"] = "sc-plan/2"; }, "plans/bad.json: format", "wrong format tag"},
      {[](json& j) { j["params"].erase("N"); }, "params.N", "missing field"},
      {[](json& j) { j["params"]["N"] = 2.5; }, "params.N", "whole number"},
      {[](json& j) { j["params"]["gamma"] = 1.5; }, "params", "gamma"},
      {[](json& j) { j["params"]["T"] = -0.35; }, "params", "T"},
      {[](json& j) { j["params"]["solver"] = "cplex"; }, "params.solver", "'cplex' is not one of fast, ipopt"},
      {[](json& j) { j["steps"][1]["side"] = "middle"; }, "steps[1].side", "is not one of left, right"},
      {[](json& j) { j["steps"][2]["k"] = 7; }, "steps[2].k", "numbered consecutively"},
      {[](json& j) { j["steps"][0]["mpc_index"] = 999; }, "steps[0].mpc_index", "whole number in [0,"},
      {[](json& j) { j["steps"][0]["x"].erase(4); }, "steps[0].x", "expected 5 numbers"},
      {[](json& j) { j["steps"][0]["u"][0] = "fast"; }, "steps[0].u[0]", "expected a number"},
      {[](json& j) { j["corridor"]["format"] = "x"; }, "corridor.format", "wrong format tag"},
      {[](json& j) { j["corridor"]["waypoints"].erase(0); }, "corridor.waypoints", "one waypoint per polytope"},
      {[](json& j) { j["final_state"] = json::array(); }, "final_state", "expected 5 numbers"},
  };
  for (const Case& c : cases) {
    const std::string e = errorOf(edited(p, c.edit));
    EXPECT_NE(e.find("plans/bad.json"), std::string::npos) << e;
    EXPECT_NE(e.find(c.path), std::string::npos) << e;
    EXPECT_NE(e.find(c.problem), std::string::npos) << e;
  }
  EXPECT_NE(errorOf("{\"format\": ").find("malformed JSON"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("top level"), std::string::npos);
}

TEST(PlanFile, ReplayRefusesAPlanOfAnotherScene) {
  const auto maps = sampleMaps();
  const Planned p = planFor(maps[0], false);
  const fs::path dir = fs::temp_directory_path() / "stride_plan_io";
  fs::create_directories(dir);
  const std::string plan = (dir / "plan.json").string(), png = (dir / "out.png").string();
  writeFileAtomic(plan, p.text);
  const std::string exe = STRIDE_EXE;
  auto status = [](const std::string& cmd) { return WEXITSTATUS(std::system((cmd + " 2>/dev/null").c_str())); };
  EXPECT_EQ(status(exe + " render " + maps[0] + " --plan " + plan + " --png " + png), 0);
  EXPECT_TRUE(fs::exists(png));
  fs::remove(png);
  EXPECT_EQ(status(exe + " render " + maps[1] + " --plan " + plan + " --png " + png), 2);
  EXPECT_EQ(status(exe + " run " + maps[1] + " --plan " + plan + " --png " + png + " -q"), 2);
  EXPECT_EQ(status(exe + " render " + maps[0] + " --plan " + plan + " --corridor --png " + png), 2);
  EXPECT_EQ(status(exe + " run " + maps[0] + " --plan " + plan + " --robot digit -q"), 2);
  EXPECT_FALSE(fs::exists(png));  // nothing written on bad input
  fs::remove_all(dir);
}

TEST(PlanFile, WritingAReadPlanIsStableWithNonUnitFaceRows) {
  // fuzz_plan_file's first finding (tests/corpus/fuzz_plan_file/regression-renormalized-face.json): a face row of
  // norm != 1 is normalized on reading; reading and writing that result again used to move coefficients by an
  // ulp (P[1][1] -0.76797693... -> ...2806736), so the document changed on every round trip.
  const std::string file =
      std::string(STRIDE_SOURCE_DIR) + "/tests/corpus/fuzz_plan_file/regression-renormalized-face.json";
  const PlanFile p = loadPlan(file);
  auto written = [](const PlanFile& f) {
    return planToJson(f.plan, f.options, f.scene, corridorToJson(f.corridor, f.scene, {})).dump(1);
  };
  const std::string once = written(p);
  EXPECT_EQ(written(parsePlan(once, "once.json")), once);
}
