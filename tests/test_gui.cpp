// `stride gui --script` end to end: the built stride runs under Xvfb (xvfb-run -a, Debian xvfb, Mesa llvmpipe),
// driven by action scripts (docs/gui.md). Skipped when xvfb-run is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/scene/scene_io.h"
#include "render/image.h"

using namespace stride;
namespace fs = std::filesystem;

namespace {

std::string sourcePath(const std::string& rel) { return std::string(STRIDE_SOURCE_DIR) + "/" + rel; }

class Gui : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    dir_ = fs::temp_directory_path() /
           ("stride_gui_" + std::to_string(getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Writes the script, runs `stride gui --script ... --exit EXTRA` under xvfb-run; returns the exit code and
  /// fills `out` with stdout and stderr.
  int runScript(const nlohmann::json& actions, std::string& out, const std::string& extra = "") {
    const std::string script = path("actions.json"), log = path("log.txt");
    std::ofstream(script) << actions.dump(1);
    const std::string cmd = "xvfb-run -a -s '-screen 0 1600x1000x24' " + std::string(STRIDE_EXE) + " gui --script " +
                            script + " --exit " + extra + " > " + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::stringstream ss;
    ss << std::ifstream(log).rdbuf();
    out = ss.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
};

ConvexPolygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

}  // namespace

TEST_F(Gui, ScriptedEditSessionSavesTheExpectedScene) {
  const std::string out_scene = path("edited.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [1, 2]},
    {"action": "add_obstacle", "shape": "vertices", "vertices": [[2, 6], [3, 6], [2.5, 6.2], [3, 7], [2, 7]]},
    {"action": "move_obstacle", "index": 0, "delta": [0.5, 0]},
    {"action": "duplicate_obstacle", "index": 0, "offset": [0, -2.5]},
    {"action": "add_obstacle", "shape": "rectangle", "center": [8, 2], "size": [0.5, 0.5]},
    {"action": "delete_obstacle", "index": 3},
    {"action": "set_start", "point": [1.5, 2]},
    {"action": "set_goal", "point": [8.5, 8]},
    {"action": "set_robot_radius", "radius": 0.4},
    {"action": "save_as", "path": ")" + out_scene + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  Scene expected = loadScene(sourcePath("scenes/empty.json"));
  expected.static_obstacles = {rect(5, 4, 6, 6),
                               // the non-convex outline (reflex vertex at [2.5, 6.2]) became its convex hull
                               {{{2, 6}, {3, 6}, {3, 7}, {2, 7}}},
                               rect(5, 1.5, 6, 3.5)};
  expected.start = {1.5, 2};
  expected.goal = {8.5, 8};
  expected.robot_radius = 0.4;
  const Scene got = loadScene(out_scene);
  EXPECT_TRUE(got == expected) << sceneToJson(got).dump(1);
  EXPECT_NE(log.find("convex hull"), std::string::npos) << log;  // never silently
}

TEST_F(Gui, UndoRedoRoundTrip) {
  const std::string undone = path("undone.json"), redone = path("redone.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [1, 1]},
    {"action": "add_obstacle", "shape": "polygon", "center": [3, 7], "radius": 0.5, "sides": 6},
    {"action": "move_obstacle", "index": 1, "delta": [0.25, -0.5]},
    {"action": "set_goal", "point": [8, 9]},
    {"action": "save_as", "path": ")" + redone + R"("},
    {"action": "undo"}, {"action": "undo"}, {"action": "undo"}, {"action": "undo"},
    {"action": "save_as", "path": ")" + undone + R"("},
    {"action": "redo"}, {"action": "redo"}, {"action": "redo"}, {"action": "redo"},
    {"action": "save_as", "path": ")" + path("redone_again.json") + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_TRUE(loadScene(undone) == loadScene(sourcePath("scenes/empty.json")));
  const Scene edited = loadScene(redone);
  EXPECT_TRUE(loadScene(path("redone_again.json")) == edited);
  ASSERT_EQ(edited.static_obstacles.size(), 2u);
  EXPECT_NEAR(edited.static_obstacles[1].vertices[0].x(), 3.75, 1e-12);  // (3 + 0.5, 7) moved by (0.25, -0.5)
  EXPECT_NEAR(edited.static_obstacles[1].vertices[0].y(), 6.5, 1e-12);
}

TEST_F(Gui, ScriptErrorsNameTheFileTheActionAndTheProblem) {
  std::string log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "undo"}])"), log), 2) << log;
  EXPECT_NE(log.find(path("actions.json") + ": actions[0]: undo: nothing to undo"), std::string::npos) << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "undo"}, {"action": "fly"}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[1].action: unknown action \"fly\""), std::string::npos) << log;
  // An edit that would make the scene invalid is refused: the goal inside the new obstacle.
  const nlohmann::json covering = nlohmann::json::parse(R"([
    {"action": "add_obstacle", "shape": "rectangle", "center": [9, 9], "size": [1, 1]}])");
  EXPECT_EQ(runScript(covering, log), 2) << log;
  EXPECT_NE(log.find("actions[0]: add_obstacle: goal: goal [9, 9] is inside static_obstacles[0]"), std::string::npos)
      << log;
}

TEST_F(Gui, StepThroughShowsTheEventsOfCorridorTrace) {
  const std::string trace = path("trace.json");
  const std::string scene = sourcePath("scenes/fig7.json");
  ASSERT_EQ(std::system((std::string(STRIDE_EXE) + " corridor " + scene + " --seed 3 --trace " + trace + " -q").c_str()), 0);
  std::ifstream in(trace);
  const auto doc = nlohmann::json::parse(in);
  const size_t events = doc["events"].size();
  ASSERT_GT(events, 10u);
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + scene + R"("},
    {"action": "build_corridor", "seed": 3},
    {"action": "step", "n": 1},
    {"action": "step", "n": 1000000},
    {"action": "step", "n": 1},
    {"action": "step", "n": -1000000}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  const std::string n = std::to_string(events);
  EXPECT_NE(log.find("[1] build_corridor: corridor of "), std::string::npos) << log;
  EXPECT_NE(log.find(", " + n + " trace events"), std::string::npos) << log;
  EXPECT_NE(log.find("[2] step: event 2 of " + n + " (" + doc["events"][1]["type"].get<std::string>() + "): " +
                     doc["events"][1]["step"].get<std::string>()),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("[3] step: event " + n + " of " + n + " (finished)"), std::string::npos) << log;
  EXPECT_NE(log.find("[4] step: event " + n + " of " + n), std::string::npos) << log;  // clamped at the end
  EXPECT_NE(log.find("[5] step: event 1 of " + n + " (seed_path)"), std::string::npos) << log;
}

TEST_F(Gui, RunReachesTheGoalOnTheEmptyMap) {
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 1000}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_NE(log.find("status reached"), std::string::npos) << log;
}

TEST_F(Gui, ScreenshotHasTheWindowSizeAndShowsPanelAndView) {
  const std::string shot = path("shot.png"), mid = path("mid.png");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/fig7.json") + R"("},
    {"action": "build_corridor"},
    {"action": "step", "n": 20},
    {"action": "screenshot", "path": ")" + mid + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 640x400 --screenshot " + shot), 0) << log;
  for (const std::string& file : {shot, mid}) {
    const Image img = readPng(file);
    EXPECT_EQ(img.width, 640);
    EXPECT_EQ(img.height, 400);
    // The view (right of the 360-pixel panel column) is MuJoCo's: the ground is not the panel's background.
    const auto* panel = img.pixel(200, 390);
    const auto* view = img.pixel(500, 200);
    int diff = 0;
    for (int c = 0; c < 3; ++c) diff += std::abs(int(panel[c]) - int(view[c]));
    EXPECT_GT(diff, 30) << file;
  }
}
