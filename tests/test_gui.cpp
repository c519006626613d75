// `stride gui --script` end to end: the built stride runs under Xvfb (xvfb-run -a, Debian xvfb, Mesa llvmpipe),
// driven by action scripts (docs/gui.md). Skipped when xvfb-run is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "planner/mpc/moving_barrier.h"
#include "planner/scene/scene_io.h"
#include "render/image.h"
#include "image_compare.h"

using namespace stride;
namespace fs = std::filesystem;

namespace {

std::string sourcePath(const std::string& rel) { return std::string(STRIDE_SOURCE_DIR) + "/" + rel; }

class Gui : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    dir_ = fs::temp_directory_path() / ("stride_gui_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Runs `actions` from the source tree in a window of `size` (WxH) and returns its screenshot `name`.
  render::Image shootWindow(const nlohmann::json& actions, const std::string& size, const std::string& name) {
    std::string log;
    EXPECT_EQ(runScript(actions, log, "--size " + size + " --screenshot " + path(name), "", STRIDE_SOURCE_DIR), 0)
        << log;
    return render::readPng(path(name));
  }

  /// Runs `stride gui --script` (800 x 500) on `actions` under xvfb-run with a shell beside it that waits for the
  /// window ($w) and defines `after N` (1.5 s after the GUI's log shows action N done), then runs `events`
  /// (xdotool commands); returns the exit code, the GUI's log in `out`.
  int runWithXEvents(const nlohmann::json& actions, const std::string& events, std::string& out) {
    const std::string script = path("actions.json"), log = path("log.txt"), shell = path("events.sh"),
                      code = path("exit_code.txt");
    std::ofstream(script) << actions.dump(1);
    std::ofstream(shell) << "set -e\n"
                         << "XDG_CONFIG_HOME='" << path("cfg") << "' " << STRIDE_EXE << " gui --script " << script
                         << " --exit --size 800x500 > " << log << " 2>&1 &\n"
                         << "gui=$!\n"
                         << "w=''\n"
                         << "while [ -z \"$w\" ] && kill -0 $gui; do sleep 0.2; w=$(xdotool search --name '^stride$' "
                            "2>/dev/null | head -1); done\n"
                         << "after() { until grep -q \"^\\[$1\\] \" " << log
                         << " || ! kill -0 $gui; do sleep 0.1; done; sleep 1.5; }\n"
                         << events << "code=0; wait $gui || code=$?; echo $code > " << code << "\n";
    fs::remove(code);
    const std::string cmd = "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 1600x1000x24' sh " + shell;
    return exitCode(std::system(cmd.c_str()), log, code, out);  // else the shell's (a failed xdotool step)
  }

  /// Writes the script, runs `stride gui --script ... --exit EXTRA` under xvfb-run; returns the exit code and
  /// fills `out` with stdout and stderr.
  /// `env` prefixes the command (default: the recent-files list in the test's folder, never the user's); `cwd`
  /// is the working folder (default: the current one).
  int runScript(const nlohmann::json& actions, std::string& out, const std::string& extra = "",
                const std::string& env = "", const std::string& cwd = "") {
    const std::string script = path("actions.json"), log = path("log.txt"), code = path("exit_code.txt");
    std::ofstream(script) << actions.dump(1);
    fs::remove(code);
    const std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") +
                            (env.empty() ? "XDG_CONFIG_HOME='" + path("cfg") + "'" : env) +
                            // Sanitizer builds only: Mesa's GLX driver under Xvfb, loaded and unloaded by dlopen,
                            // leaves 2 allocations LeakSanitizer cannot attribute (docs/RELIABILITY.md); address
                            // and undefined-behaviour checks stay on.
                            " ASAN_OPTIONS=detect_leaks=0" +
                            // The GUI's own exit code, written to a file (exitCode).
                            " xvfb-run -a -s '-screen 0 1600x1000x24' sh -c '" + std::string(STRIDE_EXE) +
                            " gui --script " + script + " --exit " + extra + "; echo $? > " + code + "' > " + log +
                            " 2>&1";
    return exitCode(std::system(cmd.c_str()), log, code, out);
  }

  /// After a run under xvfb-run (std::system's `status`): `out` is the log; the exit code is the GUI's own from
  /// `code_file` when it wrote one (xvfb-run's may be its own: it exits 5 when it cannot clean up its temporary
  /// folder after the GUI has ended), else the command's.
  static int exitCode(int status, const std::string& log, const std::string& code_file, std::string& out) {
    std::stringstream ss;
    ss << std::ifstream(log).rdbuf();
    out = ss.str();
    int code = -1;
    if (std::ifstream(code_file) >> code) return code;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
};

ConvexPolygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

/// `got` equals `expected` with vertices, path points and times within `tol` (rotations round); every other field
/// exactly (operator== on the scene with the geometry copied over).
void expectSceneNear(const Scene& got, const Scene& expected, double tol = 1e-9) {
  ASSERT_EQ(got.static_obstacles.size(), expected.static_obstacles.size()) << sceneToJson(got).dump(1);
  ASSERT_EQ(got.moving_obstacles.size(), expected.moving_obstacles.size()) << sceneToJson(got).dump(1);
  Scene same = expected;
  for (size_t i = 0; i < got.static_obstacles.size(); ++i) {
    const auto &g = got.static_obstacles[i].vertices, &e = expected.static_obstacles[i].vertices;
    ASSERT_EQ(g.size(), e.size()) << "static_obstacles[" << i << "]: " << sceneToJson(got).dump(1);
    for (size_t k = 0; k < g.size(); ++k)
      EXPECT_LT((g[k] - e[k]).norm(), tol)
          << "static_obstacles[" << i << "].vertices[" << k << "] = (" << g[k].x() << ", " << g[k].y()
          << "), expected (" << e[k].x() << ", " << e[k].y() << ")";
    same.static_obstacles[i] = got.static_obstacles[i];
  }
  for (size_t i = 0; i < got.moving_obstacles.size(); ++i) {
    const auto &g = got.moving_obstacles[i].path, &e = expected.moving_obstacles[i].path;
    ASSERT_EQ(g.size(), e.size()) << "moving_obstacles[" << i << "]: " << sceneToJson(got).dump(1);
    for (size_t k = 0; k < g.size(); ++k) {
      EXPECT_LT((g[k].p - e[k].p).norm(), tol) << "moving_obstacles[" << i << "].path[" << k << "].p";
      EXPECT_NEAR(g[k].t, e[k].t, tol) << "moving_obstacles[" << i << "].path[" << k << "].t";
      EXPECT_NEAR(g[k].yaw, e[k].yaw, tol) << "moving_obstacles[" << i << "].path[" << k << "].yaw";
    }
    same.moving_obstacles[i].path = got.moving_obstacles[i].path;
  }
  EXPECT_TRUE(got == same) << sceneToJson(got).dump(1);
}

std::string readText(const std::string& file) {
  std::stringstream ss;
  ss << std::ifstream(file).rdbuf();
  return ss.str();
}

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
  ASSERT_EQ(
      std::system((std::string(STRIDE_EXE) + " corridor " + scene + " --seed 3 --trace " + trace + " -q").c_str()), 0);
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
  // The panel's Theta* seed path builds the corridor `stride corridor --seed-path thetastar` builds: the same trace.
  const std::string theta_trace = path("theta.json");
  ASSERT_EQ(std::system((std::string(STRIDE_EXE) + " corridor " + scene + " --seed-path thetastar --trace " +
                         theta_trace + " -q")
                            .c_str()),
            0);
  std::ifstream theta_in(theta_trace);
  const size_t theta_events = nlohmann::json::parse(theta_in)["events"].size();
  const nlohmann::json theta = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + scene + R"("},
    {"action": "build_corridor", "seed_path": "thetastar"}])");
  ASSERT_EQ(runScript(theta, log), 0) << log;
  EXPECT_NE(log.find(" polytopes (thetastar seed path), " + std::to_string(theta_events) + " trace events"),
            std::string::npos)
      << log;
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

namespace {

/// The LIP output C x at the start of a step of an sc-plan/1 file.
Vec2 stepOutput(const nlohmann::json& step) { return {step["x"][0].get<double>(), step["x"][2].get<double>()}; }

/// Distance from y to the axis-aligned box [lo, hi] (0 inside).
double boxDistance(const Vec2& y, const Vec2& lo, const Vec2& hi) {
  return (y - y.cwiseMax(lo).cwiseMin(hi)).norm();
}

nlohmann::json readJson(const std::string& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

/// Two plan-file vectors (a step's x or u) equal up to the solver's tolerance: every MPC solve has a 50 ms
/// wall-clock bound, so on a loaded machine two runs of the same plan can stop their SQP iterations ~1e-7 apart.
bool sameSteps(const nlohmann::json& x, const nlohmann::json& y) {
  if (x.size() != y.size()) return false;
  for (size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i].get<double>() - y[i].get<double>()) > 1e-5) return false;
  return true;
}

}  // namespace

// An edit of the static obstacles mid-run re-plans from the robot's position at the current step and the
// run goes on from the same time.
TEST_F(Gui, StaticObstacleEditsDuringARunReplanFromTheRobotsPosition) {
  const std::string ref = path("ref_plan.json"), replanned = path("replanned_plan.json");
  std::string log;
  const nlohmann::json reference = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "build_corridor", "seed": 1},
    {"action": "run", "seconds": 1000},
    {"action": "save_plan", "path": ")" + ref + R"("}
  ])");
  ASSERT_EQ(runScript(reference, log), 0) << log;
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "build_corridor", "seed": 1},
    {"action": "run", "seconds": 3},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [1, 1]},
    {"action": "run", "seconds": 2},
    {"action": "move_obstacle", "index": 0, "delta": [0.5, 0.5]},
    {"action": "run", "seconds": 1000},
    {"action": "save_plan", "path": ")" + replanned + R"("}
  ])");
  ASSERT_EQ(runScript(actions, log), 0) << log;
  // T = 0.35 s: the clock at 3 s is in step 8 (t = 2.8 s), at 5 s in step 14 (4.9 s).
  EXPECT_NE(log.find("[3] add_obstacle: add_obstacle; run re-planned from ("), std::string::npos) << log;
  EXPECT_NE(log.find(") at t = 2.80 s: corridor of "), std::string::npos) << log;
  EXPECT_NE(log.find("[4] run: run: t = 5.000000 s"), std::string::npos) << log;  // the clock went on
  EXPECT_NE(log.find("[5] move_obstacle: move_obstacle; run re-planned from ("), std::string::npos) << log;
  EXPECT_NE(log.find(") at t = 4.90 s: corridor of "), std::string::npos) << log;

  const nlohmann::json a = readJson(ref), b = readJson(replanned);
  ASSERT_EQ(a["status"], "reached");
  ASSERT_EQ(b["status"], "reached") << b.value("reason", "");
  ASSERT_EQ(b["replans"].size(), 2u);
  const double T = b["params"]["T"].get<double>();
  const int k1 = 8, k2 = 14;
  for (int r = 0; r < 2; ++r) {
    const nlohmann::json& e = b["replans"][r];
    const int k = r == 0 ? k1 : k2;
    EXPECT_EQ(e["kind"], "rebuilt");
    EXPECT_EQ(e["cause"], "scene changed");
    EXPECT_NEAR(e["t"].get<double>(), k * T, 1e-9);
    EXPECT_LT((Vec2(e["from"][0].get<double>(), e["from"][1].get<double>()) - stepOutput(b["steps"][k])).norm(), 1e-9);
  }
  // Steps numbered on one clock; before the first edit they are the reference run's; the plan file's corridor is
  // the run's first one.
  ASSERT_GT(b["steps"].size(), static_cast<size_t>(k2));
  double distance = 0;
  for (size_t j = 0; j < b["steps"].size(); ++j) {
    const nlohmann::json& st = b["steps"][j];
    EXPECT_EQ(st["k"].get<int>(), static_cast<int>(j));
    EXPECT_NEAR(st["t"].get<double>(), j * T, 1e-9);
    const Vec2 next = j + 1 < b["steps"].size()
                          ? stepOutput(b["steps"][j + 1])
                          : Vec2(b["final_state"][0].get<double>(), b["final_state"][2].get<double>());
    distance += (next - stepOutput(st)).norm();
  }
  EXPECT_NEAR(b["distance"].get<double>(), distance, 1e-6);
  for (int j = 0; j <= k1; ++j) {
    EXPECT_TRUE(sameSteps(b["steps"][j]["x"], a["steps"][j]["x"])) << "step " << j;
    if (j < k1) {
      EXPECT_TRUE(sameSteps(b["steps"][j]["u"], a["steps"][j]["u"])) << "step " << j;
    }
  }
  EXPECT_EQ(b["corridor"]["polytopes"], a["corridor"]["polytopes"]);
  // The reference walks the diagonal through the obstacle (its disc would overlap it); the re-planned run keeps
  // its disc clear of the obstacle where it stood at each step: [4.5, 5.5]^2, then from step 14 [5, 6]^2.
  const double radius = 0.5;
  double closest_ref = 1e300;
  for (const nlohmann::json& st : a["steps"])
    closest_ref = std::min(closest_ref, boxDistance(stepOutput(st), {4.5, 4.5}, {5.5, 5.5}));
  EXPECT_LT(closest_ref, radius);
  for (size_t j = k1; j < b["steps"].size(); ++j) {
    const double d = j < static_cast<size_t>(k2) ? boxDistance(stepOutput(b["steps"][j]), {4.5, 4.5}, {5.5, 5.5})
                                                 : boxDistance(stepOutput(b["steps"][j]), {5, 5}, {6, 6});
    EXPECT_GE(d, radius) << "step " << j;
  }
}

TEST_F(Gui, AnEditThatCoversTheRobotMidRunStopsTheRunAndSaysWhy) {
  const std::string early = path("early_plan.json");
  std::string log;
  const nlohmann::json probe = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 3},
    {"action": "save_plan", "path": ")" + early + R"("}
  ])");
  ASSERT_EQ(runScript(probe, log), 0) << log;
  const Vec2 y = stepOutput(readJson(early)["steps"][8]);  // where the robot stands at 3 s (step 8)
  nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 3},
    {"action": "add_obstacle", "shape": "rectangle", "size": [0.3, 0.3]},
    {"action": "run", "seconds": 1}
  ])");
  actions[2]["center"] = {y.x(), y.y()};
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_NE(log.find("[2] add_obstacle: add_obstacle; cannot re-plan the run from ("), std::string::npos) << log;
  EXPECT_NE(log.find("start is inside an inflated obstacle; the run stopped"), std::string::npos) << log;
  EXPECT_NE(log.find("[3] run: run: t = 1.000000 s"), std::string::npos) << log;  // a new run, from the start
}

// Edits of what the whole plan was made for stop the run, with a message; the next `run` starts a new one.
TEST_F(Gui, RobotRadiusAndWorkspaceEditsDuringARunStopIt) {
  std::string log;
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 3},
    {"action": "set_robot_radius", "radius": 0.4},
    {"action": "run", "seconds": 1},
    {"action": "set_workspace", "min": [0, 0], "max": [10, 11]},
    {"action": "run", "seconds": 2}
  ])");
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_NE(log.find("[2] set_robot_radius: set_robot_radius; the run stopped: the robot radius changed (a run "
                     "re-plans for edits of the obstacles and the goal)\n"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("[3] run: run: t = 1.000000 s"), std::string::npos) << log;
  EXPECT_NE(log.find("[4] set_workspace: set_workspace; the run stopped: the workspace changed"), std::string::npos)
      << log;
  EXPECT_NE(log.find("[5] run: run: t = 2.000000 s"), std::string::npos) << log;
}

// A goal edit mid-run re-plans the rest of the run from the robot's position to the new goal; the clock
// goes on.
TEST_F(Gui, GoalEditsDuringARunReplanToTheNewGoal) {
  const std::string plan_file = path("plan.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "build_corridor", "seed": 1},
    {"action": "run", "seconds": 3},
    {"action": "set_goal", "point": [8.5, 4]},
    {"action": "run", "seconds": 2},
    {"action": "run", "seconds": 1000},
    {"action": "save_plan", "path": ")" + plan_file + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_NE(log.find("[3] set_goal: set_goal; run re-planned from ("), std::string::npos) << log;
  EXPECT_NE(log.find(") at t = 2.80 s: corridor of "), std::string::npos) << log;
  EXPECT_NE(log.find("[4] run: run: t = 5.000000 s"), std::string::npos) << log;
  const nlohmann::json plan = readJson(plan_file);
  ASSERT_EQ(plan["status"], "reached") << plan.value("reason", "");
  ASSERT_EQ(plan["replans"].size(), 1u);
  EXPECT_EQ(plan["replans"][0]["kind"], "rebuilt");
  EXPECT_NEAR(plan["replans"][0]["t"].get<double>(), 8 * plan["params"]["T"].get<double>(), 1e-9);
  const Vec2 end(plan["final_state"][0].get<double>(), plan["final_state"][2].get<double>());
  EXPECT_LE((end - Vec2(8.5, 4)).norm(), 0.15 + 1e-9) << end.transpose();  // the goal tolerance of the new goal
}

// An edit of the moving obstacles mid-run continues the run from the current step with the new moving
// obstacles on the run's clock. The obstacle added at 3 s crosses the diagonal where the run without it stands at
// step 23; the continued run keeps every step instant from step 8 on outside its inflated ellipse (11) at k T.
TEST_F(Gui, MovingObstacleEditsDuringARunReplanWithTheNewObstacles) {
  const std::string ref = path("ref_plan.json"), plan_file = path("plan.json"), scene_file = path("scene.json");
  std::string log;
  const nlohmann::json reference = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "build_corridor", "seed": 1},
    {"action": "run", "seconds": 1000},
    {"action": "save_plan", "path": ")" + ref + R"("}
  ])");
  ASSERT_EQ(runScript(reference, log), 0) << log;
  const nlohmann::json a = readJson(ref);
  const double T = a["params"]["T"].get<double>();
  const int k_cross = 23;
  ASSERT_GT(a["steps"].size(), static_cast<size_t>(k_cross));
  const Vec2 p = stepOutput(a["steps"][k_cross]), d(1.5, -1.5);
  nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "build_corridor", "seed": 1},
    {"action": "run", "seconds": 3},
    {"action": "add_moving", "semi_axes": [0.4, 0.4]},
    {"action": "run", "seconds": 2},
    {"action": "run", "seconds": 1000},
    {"action": "save_plan", "path": ")" + plan_file + R"("},
    {"action": "save_as", "path": ")" + scene_file + R"("}
  ])");
  actions[3]["points"] = {{(p + d).x(), (p + d).y()}, {(p - d).x(), (p - d).y()}};
  actions[3]["speed"] = d.norm() / (k_cross * T);  // at p at step 23
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_NE(log.find("[3] add_moving: add_moving; run re-planned from ("), std::string::npos) << log;
  EXPECT_NE(log.find(") at t = 2.80 s: corridor of "), std::string::npos) << log;
  EXPECT_NE(log.find("[4] run: run: t = 5.000000 s"), std::string::npos) << log;
  const Scene scene = loadScene(scene_file);
  ASSERT_EQ(scene.moving_obstacles.size(), 1u);
  const MovingObstacle& o = scene.moving_obstacles[0];
  EXPECT_LT(barrierValue(barrierAt(o, scene.robot_radius, k_cross * T), p), 0);  // the run without it: inside
  const nlohmann::json b = readJson(plan_file);
  ASSERT_NE(b["status"], "collided") << b.value("reason", "");
  ASSERT_GE(b["replans"].size(), 1u);
  EXPECT_EQ(b["replans"][0]["cause"], "scene changed");
  for (size_t j = 1; j < b["replans"].size(); ++j)  // the disc ("once") comes to rest on the corridor ahead
    EXPECT_EQ(b["replans"][j]["cause"], "obstacle 0 parked") << j;
  for (size_t j = 0; j <= 8; ++j) EXPECT_TRUE(sameSteps(b["steps"][j]["x"], a["steps"][j]["x"])) << "step " << j;
  for (size_t j = 8; j < b["steps"].size(); ++j)
    EXPECT_GE(barrierValue(barrierAt(o, scene.robot_radius, j * T), stepOutput(b["steps"][j])), 0) << "step " << j;
  EXPECT_EQ(b["status"], "reached") << b.value("reason", "");
}

// A start edit mid-run restarts the run from the new start (t = 0), with a message saying so.
TEST_F(Gui, AStartEditDuringARunRestartsIt) {
  const std::string plan_file = path("plan.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 3},
    {"action": "set_start", "point": [2, 1]},
    {"action": "run", "seconds": 1},
    {"action": "save_plan", "path": ")" + plan_file + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_NE(log.find("[2] set_start: set_start; the start moved: the run restarts from the new start at t = 0 "
                     "(planning the LIP run ...)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("[3] run: run: t = 1.000000 s"), std::string::npos) << log;
  const nlohmann::json plan = readJson(plan_file);
  EXPECT_LT((stepOutput(plan["steps"][0]) - Vec2(2, 1)).norm(), 1e-12);
  EXPECT_FALSE(plan.contains("replans"));  // a new run, not a continued one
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
    const render::Image img = render::readPng(file);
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

TEST_F(Gui, DragVertexAndRotateSaveTheExpectedScene) {
  const std::string out_scene = path("edited.json"), undone = path("undone.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_obstacle", "shape": "rectangle", "center": [3, 5], "size": [2, 1]},
    {"action": "add_obstacle", "shape": "rectangle", "center": [7, 3], "size": [1, 1]},
    {"action": "rotate_obstacle", "obstacle": 0, "degrees": 90},
    {"action": "drag_vertex", "obstacle": 1, "vertex": 2, "to": [8, 4]},
    {"action": "drag_vertex", "obstacle": 1, "vertex": 0, "to": [7.2, 3]},
    {"action": "save_as", "path": ")" + out_scene + R"("},
    {"action": "undo"}, {"action": "undo"}, {"action": "undo"},
    {"action": "save_as", "path": ")" + undone + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  Scene expected = loadScene(sourcePath("scenes/empty.json"));
  expected.static_obstacles = {
      // the 2 x 1 rectangle turned a quarter counter-clockwise about its centre (3, 5): 1 wide, 2 deep
      {{{3.5, 4}, {3.5, 6}, {2.5, 6}, {2.5, 4}}},
      // [7.5, 3.5] dragged to [8, 4], then [6.5, 2.5] dragged inside to [7.2, 3]: a reflex vertex, so the outline
      // became its convex hull, a triangle
      {{{6.5, 3.5}, {7.5, 2.5}, {8, 4}}}};
  expectSceneNear(loadScene(out_scene), expected);
  EXPECT_NE(log.find("[5] drag_vertex: drag_vertex: obstacle 1 replaced by its convex hull (3 vertices; the outline "
                     "was non-convex"),
            std::string::npos)
      << log;  // never silently
  Scene two_rects = loadScene(sourcePath("scenes/empty.json"));
  two_rects.static_obstacles = {rect(2, 4.5, 4, 5.5), rect(6.5, 2.5, 7.5, 3.5)};
  EXPECT_TRUE(loadScene(undone) == two_rects) << readText(undone);
}

TEST_F(Gui, DragVertexAndRotateRefusals) {
  std::string log;
  // Dragging a triangle's vertex onto the opposite side leaves a degenerate outline: refused, with the reason.
  const nlohmann::json degenerate = nlohmann::json::parse(R"([
    {"action": "add_obstacle", "shape": "vertices", "vertices": [[6, 3], [8, 3], [7, 5]]},
    {"action": "drag_vertex", "obstacle": 0, "vertex": 2, "to": [7, 3]}])");
  EXPECT_EQ(runScript(degenerate, log), 2) << log;
  EXPECT_NE(log.find("actions[1]: drag_vertex: obstacle 0 refused: degenerate"), std::string::npos) << log;
  const nlohmann::json no_vertex = nlohmann::json::parse(R"([
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [1, 1]},
    {"action": "drag_vertex", "obstacle": 0, "vertex": 4, "to": [7, 3]}])");
  EXPECT_EQ(runScript(no_vertex, log), 2) << log;
  EXPECT_NE(log.find("actions[1]: drag_vertex: obstacle 0 has no vertex 4 (it has 4)"), std::string::npos) << log;
  // Rotating a long bar about its centre (8, 8) so that it covers the goal (9, 9) is refused by the validator.
  const nlohmann::json covering = nlohmann::json::parse(R"([
    {"action": "add_obstacle", "shape": "rectangle", "center": [8, 8], "size": [3, 0.2]},
    {"action": "rotate_obstacle", "obstacle": 0, "degrees": 45}])");
  EXPECT_EQ(runScript(covering, log), 2) << log;
  EXPECT_NE(log.find("actions[1]: rotate_obstacle: goal: goal [9, 9] is inside static_obstacles[0]"), std::string::npos)
      << log;
}

TEST_F(Gui, MovingObstaclesSaveTheExpectedSceneAndUndoRedo) {
  const std::string edited = path("edited.json"), undone = path("undone.json"), redone = path("redone.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_moving", "semi_axes": [0.4, 0.3], "points": [[2, 5], [5, 9], [8, 5]], "speed": 0.5},
    {"action": "set_moving_loop", "index": 0, "mode": "pingpong"},
    {"action": "add_moving", "semi_axes": [0.5, 0.5], "points": [[1, 8]]},
    {"action": "add_moving_point", "index": 1, "point": [4, 8]},
    {"action": "add_moving_point", "index": 1, "point": [4, 4]},
    {"action": "set_moving_speed", "index": 1, "speed": 2},
    {"action": "move_moving_point", "index": 1, "point": 2, "to": [4, 3]},
    {"action": "add_moving", "semi_axes": [0.2, 0.2], "points": [[7, 2], [8, 2]], "speed": 1},
    {"action": "set_moving_times", "index": 2, "times": [1, 4]},
    {"action": "set_moving_loop", "index": 2, "mode": "repeat"},
    {"action": "delete_moving_point", "index": 1, "point": 0},
    {"action": "add_moving", "semi_axes": [0.3, 0.3], "points": [[5, 5]]},
    {"action": "delete_moving", "index": 3},
    {"action": "preview_time", "t": 12},
    {"action": "preview_time", "t": 30},
    {"action": "save_as", "path": ")" + edited + R"("},
    {"action": "undo"}, {"action": "undo"}, {"action": "undo"}, {"action": "undo"}, {"action": "undo"},
    {"action": "undo"}, {"action": "undo"}, {"action": "undo"}, {"action": "undo"}, {"action": "undo"},
    {"action": "undo"}, {"action": "undo"}, {"action": "undo"},
    {"action": "save_as", "path": ")" + undone + R"("},
    {"action": "redo"}, {"action": "redo"}, {"action": "redo"}, {"action": "redo"}, {"action": "redo"},
    {"action": "redo"}, {"action": "redo"}, {"action": "redo"}, {"action": "redo"}, {"action": "redo"},
    {"action": "redo"}, {"action": "redo"}, {"action": "redo"},
    {"action": "save_as", "path": ")" + redone + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  Scene expected = loadScene(sourcePath("scenes/empty.json"));
  MovingObstacle a;  // 5 m segments at 0.5 m/s: 10 s each
  a.semi_axes = {0.4, 0.3};
  a.path = {{0, {2, 5}, 0}, {10, {5, 9}, 0}, {20, {8, 5}, 0}};
  a.loop = LoopMode::PingPong;
  MovingObstacle b;  // 3 m + 4 m at 2 m/s (0, 1.5, 3.5), point 2 moved (time kept), point 0 deleted
  b.semi_axes = {0.5, 0.5};
  b.path = {{1.5, {4, 8}, 0}, {3.5, {4, 3}, 0}};
  MovingObstacle c;
  c.semi_axes = {0.2, 0.2};
  c.path = {{1, {7, 2}, 0}, {4, {8, 2}, 0}};
  c.loop = LoopMode::Repeat;
  expected.moving_obstacles = {a, b, c};
  expectSceneNear(loadScene(edited), expected);
  // the preview: at 12 s, 2 s into the second segment; at 30 s ping-ponged back to the middle point
  EXPECT_NE(log.find("preview t = 12.000 s; moving 0 at (5.600, 8.200)"), std::string::npos) << log;
  EXPECT_NE(log.find("preview t = 30.000 s; moving 0 at (5.000, 9.000)"), std::string::npos) << log;
  EXPECT_TRUE(loadScene(undone) == loadScene(sourcePath("scenes/empty.json"))) << readText(undone);
  EXPECT_TRUE(loadScene(redone) == loadScene(edited)) << readText(redone);
}

TEST_F(Gui, MovingPathsAreEditedPointByPoint) {
  // A new path point's time comes from the speed (the action's, else the panel's 0.5 m/s); an inserted point sits
  // between its neighbours in time in proportion to the distances; yaw per point; the whole path moves; every
  // edit undoes and redoes.
  const std::string edited = path("edited.json"), undone = path("undone.json"), redone = path("redone.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_moving", "semi_axes": [0.3, 0.3], "points": [[2, 2]]},
    {"action": "save_as", "path": ")" + undone + R"("},
    {"action": "add_moving_point", "index": 0, "point": [5, 2], "speed": 1.5},
    {"action": "add_moving_point", "index": 0, "point": [5, 6]},
    {"action": "insert_moving_point", "index": 0, "before": 1, "point": [3, 3]},
    {"action": "set_moving_yaw", "index": 0, "point": 2, "yaw": 0.5},
    {"action": "move_moving", "index": 0, "delta": [1, 1]},
    {"action": "save_as", "path": ")" + edited + R"("},
    {"action": "undo"}, {"action": "undo"}, {"action": "undo"}, {"action": "undo"}, {"action": "undo"},
    {"action": "save_as", "path": ")" + path("undone2.json") + R"("},
    {"action": "redo"}, {"action": "redo"}, {"action": "redo"}, {"action": "redo"}, {"action": "redo"},
    {"action": "save_as", "path": ")" + redone + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  const double t1 = 2 * std::sqrt(2.0) / (std::sqrt(2.0) + std::sqrt(5.0));  // (3, 3) between t = 0 and t = 2
  Scene expected = loadScene(sourcePath("scenes/empty.json"));
  MovingObstacle m;
  m.semi_axes = {0.3, 0.3};
  m.path = {{0, {3, 3}, 0}, {t1, {4, 4}, 0}, {2, {6, 3}, 0.5}, {2 + 4 / 0.5, {6, 7}, 0}};
  expected.moving_obstacles = {m};
  expectSceneNear(loadScene(edited), expected);
  EXPECT_TRUE(loadScene(path("undone2.json")) == loadScene(undone)) << readText(path("undone2.json"));
  EXPECT_TRUE(loadScene(redone) == loadScene(edited)) << readText(redone);
  const nlohmann::json refused = nlohmann::json::parse(R"([
    {"action": "add_moving", "semi_axes": [0.3, 0.3], "points": [[2, 2], [4, 2]], "speed": 1},
    {"action": "insert_moving_point", "index": 0, "before": 2, "point": [3, 3]}])");
  EXPECT_EQ(runScript(refused, log), 2) << log;
  EXPECT_NE(log.find("actions[1]: insert_moving_point: a point is inserted between two path points: before must be "
                     "1..1, got 2"),
            std::string::npos)
      << log;
  const nlohmann::json slow = nlohmann::json::parse(R"([
    {"action": "add_moving", "semi_axes": [0.3, 0.3], "points": [[2, 2]]},
    {"action": "add_moving_point", "index": 0, "point": [4, 2], "speed": 0}])");
  EXPECT_EQ(runScript(slow, log), 2) << log;
  EXPECT_NE(log.find("actions[1].speed: expected a number in 0.001 .. 100"), std::string::npos) << log;
}

TEST_F(Gui, MovingObstacleRefusals) {
  std::string log;
  const nlohmann::json same_point = nlohmann::json::parse(R"([
    {"action": "add_moving", "semi_axes": [0.4, 0.3], "points": [[2, 5], [2, 5]], "speed": 1}])");
  EXPECT_EQ(runScript(same_point, log), 2) << log;
  EXPECT_NE(log.find("actions[0]: add_moving: path points 0 and 1 coincide"), std::string::npos) << log;
  const nlohmann::json times = nlohmann::json::parse(R"([
    {"action": "add_moving", "semi_axes": [0.4, 0.3], "points": [[2, 5], [3, 5]], "speed": 1},
    {"action": "set_moving_times", "index": 0, "times": [2, 1]}])");
  EXPECT_EQ(runScript(times, log), 2) << log;
  EXPECT_NE(log.find("actions[1]: set_moving_times: moving_obstacles[0].path[1].t: times must increase"),
            std::string::npos)
      << log;
  const nlohmann::json last = nlohmann::json::parse(R"([
    {"action": "add_moving", "semi_axes": [0.4, 0.3], "points": [[2, 5]]},
    {"action": "delete_moving_point", "index": 0, "point": 0}])");
  EXPECT_EQ(runScript(last, log), 2) << log;
  EXPECT_NE(log.find("actions[1]: delete_moving_point: a moving obstacle needs at least one path point"),
            std::string::npos)
      << log;
  const nlohmann::json mode = nlohmann::json::parse(R"([{"action": "set_moving_loop", "index": 0, "mode": "twice"}])");
  EXPECT_EQ(runScript(mode, log), 2) << log;
  EXPECT_NE(log.find("actions[0].mode: expected once, repeat or pingpong"), std::string::npos) << log;
}

TEST_F(Gui, RecentFilesArePersistedAndACorruptListIsIgnored) {
  const std::string a = path("a.json"), b = path("b.json"), c = path("c.json");
  const std::string list = path("cfg") + "/stride/recent.json";
  const std::string empty = fs::weakly_canonical(sourcePath("scenes/empty.json")).string();
  std::string log;
  const nlohmann::json saves = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + empty + R"("},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [1, 1]},
    {"action": "save_as", "path": ")" + a + R"("},
    {"action": "save_as", "path": ")" + b + R"("},
    {"action": "open", "path": ")" + a + R"("}
  ])");
  ASSERT_EQ(runScript(saves, log), 0) << log;
  auto files = [&] { return nlohmann::json::parse(readText(list)); };
  EXPECT_EQ(files(), nlohmann::json::parse(R"({"format": "stride-recent/1", "files": [")" + a + R"(", ")" + b +
                                           R"(", ")" + empty + R"("]})"))
      << readText(list);
  // The next session opens the third entry (the empty scene) from the list.
  const nlohmann::json reopen = nlohmann::json::parse(R"([
    {"action": "open_recent", "index": 2},
    {"action": "save_as", "path": ")" + c + R"("}
  ])");
  ASSERT_EQ(runScript(reopen, log), 0) << log;
  EXPECT_NE(log.find("[0] open_recent: opened " + empty), std::string::npos) << log;
  EXPECT_TRUE(loadScene(c) == loadScene(empty));
  EXPECT_EQ(files()["files"][0], c);
  EXPECT_EQ(files()["files"].size(), 4u);
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "open_recent", "index": 4}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0]: open_recent: no recent file 4 (the list has 4)"), std::string::npos) << log;
  // A corrupt list: a warning, an empty list, and the next open writes a valid list again.
  std::ofstream(list) << "{\"format\": \"stride-recent/1\", \"files\": [";
  ASSERT_EQ(runScript(nlohmann::json::parse(R"([{"action": "open", "path": ")" + a + R"("}])"), log), 0) << log;
  EXPECT_NE(log.find("warning: recent files: ignored the corrupt " + list), std::string::npos) << log;
  EXPECT_EQ(files()["files"], nlohmann::json::array({a}));
  // Without XDG_CONFIG_HOME the list is under $HOME/.config.
  ASSERT_EQ(runScript(nlohmann::json::parse(R"([{"action": "open", "path": ")" + b + R"("}])"), log, "",
                      "env -u XDG_CONFIG_HOME HOME='" + path("home") + "'"),
            0)
      << log;
  EXPECT_EQ(nlohmann::json::parse(readText(path("home") + "/.config/stride/recent.json"))["files"],
            nlohmann::json::array({b}));
}

// The click-to-place polygon tool: a square clicked counter-clockwise and closed on its first vertex, a triangle
// clicked clockwise (stored counter-clockwise, no message), an outline with a reflex vertex (its convex hull, with the
// message), a double click (ignored), a cancelled draft; each polygon one undoable edit. The draft is drawn.
TEST_F(Gui, PolygonToolAddsTheClickedOutlinesAndUndoes) {
  const std::string edited = path("edited.json"), undone = path("undone.json"), redone = path("redone.json");
  const std::string drafting = path("drafting.png"), cancelled = path("cancelled.png");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "polygon_click", "at": [2, 2]},
    {"action": "polygon_click", "at": [3, 2]},
    {"action": "polygon_click", "at": [3, 2]},
    {"action": "polygon_click", "at": [3, 3]},
    {"action": "polygon_click", "at": [2, 3]},
    {"action": "polygon_click", "at": [2.1, 2.05]},
    {"action": "polygon_click", "at": [6, 2]},
    {"action": "polygon_click", "at": [7, 4]},
    {"action": "polygon_click", "at": [8, 2]},
    {"action": "polygon_finish"},
    {"action": "polygon_click", "at": [2, 6]},
    {"action": "polygon_click", "at": [4, 6]},
    {"action": "polygon_click", "at": [3, 6.5]},
    {"action": "polygon_click", "at": [4, 8]},
    {"action": "polygon_click", "at": [2, 8]},
    {"action": "polygon_finish"},
    {"action": "polygon_click", "at": [6, 6]},
    {"action": "polygon_click", "at": [8, 6]},
    {"action": "polygon_click", "at": [8, 7.5]},
    {"action": "screenshot", "path": ")" + drafting + R"("},
    {"action": "polygon_cancel"},
    {"action": "screenshot", "path": ")" + cancelled + R"("},
    {"action": "save_as", "path": ")" + edited + R"("},
    {"action": "undo"}, {"action": "undo"}, {"action": "undo"},
    {"action": "save_as", "path": ")" + undone + R"("},
    {"action": "redo"}, {"action": "redo"}, {"action": "redo"},
    {"action": "save_as", "path": ")" + redone + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 800x500"), 0) << log;
  Scene expected = loadScene(sourcePath("scenes/empty.json"));
  expected.static_obstacles = {rect(2, 2, 3, 3),
                               // clicked clockwise: taken counter-clockwise
                               {{{8, 2}, {7, 4}, {6, 2}}},
                               // the reflex vertex [3, 6.5] dropped: the convex hull
                               rect(2, 6, 4, 8)};
  expectSceneNear(loadScene(edited), expected);
  EXPECT_NE(log.find("[3] polygon_click: polygon: (3.00, 2.00) is a vertex already"), std::string::npos) << log;
  EXPECT_NE(log.find("[6] polygon_click: add polygon\n"), std::string::npos) << log;  // closed on the first vertex
  EXPECT_NE(log.find("[10] polygon_finish: add polygon\n"), std::string::npos) << log;  // no hull message
  EXPECT_NE(log.find("[15] polygon_click: polygon: 5 vertices (not convex: Finish adds its convex hull)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("[16] polygon_finish: add polygon: polygon replaced by its convex hull (4 vertices; the outline "
                     "was non-convex"),
            std::string::npos)
      << log;  // never silently
  EXPECT_NE(log.find("[21] polygon_cancel: polygon cancelled (3 vertices dropped)"), std::string::npos) << log;
  EXPECT_TRUE(loadScene(undone) == loadScene(sourcePath("scenes/empty.json"))) << readText(undone);
  EXPECT_TRUE(loadScene(redone) == loadScene(edited)) << readText(redone);
  // The draft (outline, vertex handles, the first vertex's close disc) is drawn in the view: around (7, 6.75) the
  // two frames differ; the panel differs too (vertex count).
  const render::Image a = render::readPng(drafting), b = render::readPng(cancelled);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  long view_diff = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 360; x < a.width; ++x) {
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
      view_diff += m > 24;
    }
  EXPECT_GT(view_diff, 300) << "the draft is not drawn in the view";
  std::printf("the draft changes %ld pixels of the view\n", view_diff);
}

TEST_F(Gui, PolygonToolRefusals) {
  std::string log;
  // Fewer than 3 points: refused by Finish and by a click on the first vertex.
  const nlohmann::json two = nlohmann::json::parse(R"([
    {"action": "polygon_click", "at": [2, 2]},
    {"action": "polygon_click", "at": [4, 2]},
    {"action": "polygon_finish"}])");
  EXPECT_EQ(runScript(two, log), 2) << log;
  EXPECT_NE(log.find("actions[2]: polygon_finish: add polygon refused: a polygon needs at least 3 distinct points "
                     "(it has 2)"),
            std::string::npos)
      << log;
  const nlohmann::json closed_early = nlohmann::json::parse(R"([
    {"action": "polygon_click", "at": [2, 2]},
    {"action": "polygon_click", "at": [4, 2]},
    {"action": "polygon_click", "at": [2.05, 2.1]}])");
  EXPECT_EQ(runScript(closed_early, log), 2) << log;
  EXPECT_NE(log.find("actions[2]: polygon_click: add polygon refused: a polygon needs at least 3 distinct points"),
            std::string::npos)
      << log;
  // Collinear points, a polygon over the goal, no polygon being drawn.
  const nlohmann::json collinear = nlohmann::json::parse(R"([
    {"action": "polygon_click", "at": [2, 2]}, {"action": "polygon_click", "at": [3, 3]},
    {"action": "polygon_click", "at": [4, 4]}, {"action": "polygon_finish"}])");
  EXPECT_EQ(runScript(collinear, log), 2) << log;
  EXPECT_NE(log.find("actions[3]: polygon_finish: add polygon refused: the 3 points are on one line"),
            std::string::npos)
      << log;
  const nlohmann::json goal = nlohmann::json::parse(R"([
    {"action": "polygon_click", "at": [8.5, 8.5]}, {"action": "polygon_click", "at": [9.5, 8.5]},
    {"action": "polygon_click", "at": [9.5, 9.5]}, {"action": "polygon_click", "at": [8.5, 9.5]},
    {"action": "polygon_finish"}])");
  EXPECT_EQ(runScript(goal, log), 2) << log;
  EXPECT_NE(
      log.find("actions[4]: polygon_finish: add polygon refused: goal: goal [9, 9] is inside static_obstacles[0]"),
      std::string::npos)
      << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "polygon_finish"}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0]: polygon_finish: no polygon being drawn (use polygon_click first)"), std::string::npos)
      << log;
}

// A polygon finished mid-run is a static-obstacle edit: it re-plans the run from the robot's position.
TEST_F(Gui, PolygonFinishedDuringARunReplansIt) {
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 3},
    {"action": "polygon_click", "at": [6, 5]}, {"action": "polygon_click", "at": [7, 5]},
    {"action": "polygon_click", "at": [6.5, 6]}, {"action": "polygon_finish"},
    {"action": "run", "seconds": 1}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log), 0) << log;
  EXPECT_NE(log.find("[5] polygon_finish: add polygon; run re-planned from ("), std::string::npos) << log;
  EXPECT_NE(log.find("[6] run: run: t = 4.000000 s"), std::string::npos) << log;
}

// Play for the step-through: 2 s at 10 events/s is 20 events (60 frames); playing on from event 19 stops at the last
// event (n - 20 events at 20 events/s, 1.5 frames each, not the 3000 frames of 100 s); Play at the end starts again
// from the first event. The events are those of `stride corridor --trace`.
TEST_F(Gui, CorridorPlaybackPlaysStopsAtTheEndAndRestarts) {
  const std::string trace = path("trace.json");
  const std::string scene = sourcePath("scenes/fig7.json");
  ASSERT_EQ(
      std::system((std::string(STRIDE_EXE) + " corridor " + scene + " --seed 3 --trace " + trace + " -q").c_str()), 0);
  const auto doc = readJson(trace);
  const int n = static_cast<int>(doc["events"].size());
  ASSERT_GT(n, 30);
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + scene + R"("},
    {"action": "build_corridor", "seed": 3},
    {"action": "play_corridor", "seconds": 2, "speed": 10},
    {"action": "step", "n": -1},
    {"action": "play_corridor", "seconds": 100, "speed": 20},
    {"action": "play_corridor", "seconds": 0.5}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 640x400"), 0) << log;
  auto line = [&](int i, int event, const std::string& tail) {
    return "[" + std::to_string(i) + "] " + (i == 3 ? "step" : "play_corridor") + ": event " +
           std::to_string(event + 1) + " of " + std::to_string(n) + " (" +
           doc["events"][event]["type"].get<std::string>() + "): " + doc["events"][event]["step"].get<std::string>() +
           tail;
  };
  EXPECT_NE(log.find(line(2, 20, " (60 frames at 10 events/s)")), std::string::npos) << log;
  EXPECT_NE(log.find(line(3, 19, "\n")), std::string::npos) << log;  // playback paused where it stopped
  const int frames = static_cast<int>(std::ceil((n - 1 - 19) / 20.0 * 30 - 1e-9));
  EXPECT_NE(log.find(line(4, n - 1, " (" + std::to_string(frames) + " frames at 20 events/s)")), std::string::npos)
      << log;
  EXPECT_NE(log.find(line(5, 10, " (15 frames at 20 events/s)")), std::string::npos) << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "play_corridor", "seconds": 1}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0]: play_corridor: no corridor built (use build_corridor first)"), std::string::npos)
      << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "play_corridor", "seconds": 1, "speed": 0}])"), log), 2);
  EXPECT_NE(log.find("actions[0].speed: expected a number in 1 .. 100"), std::string::npos) << log;
}

// `play` plays the run on its clock over frames (1/30 s of wall time each, at the speed): 3 s at 4x in 23 frames, to
// the same clock as `run` (an edit then re-plans from step 8, t = 2.80 s); playing on stops at the end.
TEST_F(Gui, PlayPlaysTheRunForSecondsOfRunTime) {
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "play", "seconds": 3, "speed": 4},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [1, 1]},
    {"action": "play", "seconds": 1000, "speed": 10}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 640x400"), 0) << log;
  EXPECT_NE(log.find("[1] play: play: t = 3.000 s of "), std::string::npos) << log;
  EXPECT_NE(log.find(", status reached (23 frames at 4.0x)"), std::string::npos) << log;
  EXPECT_NE(log.find(") at t = 2.80 s: corridor of "), std::string::npos) << log;
  const size_t at = log.find("[3] play: play: t = ");
  ASSERT_NE(at, std::string::npos) << log;
  double t = 0, duration = 0;
  int frames = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + at, "[3] play: play: t = %lf s of %lf s, status reached (%d frames", &t,
                        &duration, &frames),
            3)
      << log;
  EXPECT_EQ(t, duration);  // stopped at the end
  EXPECT_EQ(frames, static_cast<int>(std::ceil((duration - 3) / (10.0 / 30) - 1e-9)));
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "play", "seconds": 1, "speed": 20}])"), log), 2);
  EXPECT_NE(log.find("actions[0].speed: expected a number in 0.1 .. 10"), std::string::npos) << log;
}

// The run's plot window: the tracking-error series up to the clock (one sample per step so far) and the MPC solve
// time of every step, the step at the clock marked; its numbers are the plan's. The window is drawn over the view.
TEST_F(Gui, RunPlotsWindowShowsTheTrackingErrorAndTheSolveTimes) {
  const std::string plan_file = path("plan.json"), with = path("with.png"), without = path("without.png");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 3},
    {"action": "show", "plots": true},
    {"action": "screenshot", "path": ")" + with + R"("},
    {"action": "show", "plots": false},
    {"action": "screenshot", "path": ")" + without + R"("},
    {"action": "save_plan", "path": ")" + plan_file + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 800x500"), 0) << log;
  const nlohmann::json plan = readJson(plan_file);
  double worst = -1;
  int worst_step = -1;
  for (size_t j = 0; j < plan["steps"].size(); ++j) {
    const double ms = static_cast<float>(plan["steps"][j]["solve_ms"].get<double>());  // plotted as floats
    if (ms > worst) worst = ms, worst_step = static_cast<int>(j);
  }
  char expected[256];
  std::snprintf(expected, sizeof expected,
                "[2] show: polytopes on, paths on, footsteps on, predictions on, HUD on, chart off, plots on; plots: "
                "tracking error: 9 samples, t = 0.00 .. 2.80 s, max 0.000 m; MPC solve time: %zu steps, max %.3f ms "
                "at step %d, step 8 marked",
                plan["steps"].size(), worst, worst_step);
  EXPECT_NE(log.find(expected), std::string::npos) << expected << "\n" << log;
  EXPECT_NE(log.find("[4] show: polytopes on, paths on, footsteps on, predictions on, HUD on, chart off, plots off\n"),
            std::string::npos)
      << log;
  // The window (first placed at the bottom right of the view) covers part of the view.
  const render::Image a = render::readPng(with), b = render::readPng(without);
  long diff = 0;
  for (int y = a.height / 2; y < a.height; ++y)
    for (int x = 360; x < a.width; ++x) {
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
      diff += m > 24;
    }
  EXPECT_GT(diff, 20000) << "no plot window over the view";
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "show", "plot": true}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0].plot: unknown (expected polytopes, paths, footsteps, predictions, hud, chart or "
                     "plots)"),
            std::string::npos)
      << log;
}

namespace {

/// An xdotool line: a left drag in the GUI's window $w from (x0, y0) to (x1, y1) px, through the midpoint, each
/// move 0.5 s apart (Dear ImGui 1.86 samples the mouse once per frame), then the mouse off the map.
std::string xdoDrag(int x0, int y0, int x1, int y1) {
  auto at = [](int x, int y) { return "mousemove --window $w " + std::to_string(x) + " " + std::to_string(y); };
  return "xdotool " + at(x0, y0) + " sleep 0.5 mousedown 1 sleep 0.5 " + at((x0 + x1) / 2, (y0 + y1) / 2) +
         " sleep 0.5 " + at(x1, y1) + " sleep 0.5 mouseup 1 sleep 0.5 " + at(700, 450) + "\n";
}

}  // namespace

// The real mouse and keyboard, through the X server (xdotool, Debian xdotool), not script actions: under
// the top camera a drag of the box with the select tool moves it (by about 100 px / 37.4 px per m), Ctrl+Z undoes
// it, Ctrl+Y redoes it, a click selects it and Delete deletes it. The script only opens, waits and saves; the
// events come from a shell beside the GUI, each 1.5 s after the GUI's log says the action before a wait is done
// (the waits are 6-10 s); the pauses within each event (0.3-0.5 s) let the GUI draw frames in between (Dear ImGui
// 1.86 samples the button and key state once per frame).
TEST_F(Gui, RealMouseAndKeysEditTheScene) {
  if (std::system("command -v xdotool > /dev/null") != 0)
    GTEST_SKIP() << "xdotool is not installed (setup.sh installs it)";
  const std::string a = path("a.json"), b = path("b.json"), c = path("c.json"), d = path("d.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [2, 2]},
    {"action": "camera", "preset": "top"},
    {"action": "wait", "seconds": 10},
    {"action": "save_as", "path": ")" + a + R"("},
    {"action": "wait", "seconds": 6},
    {"action": "save_as", "path": ")" + b + R"("},
    {"action": "wait", "seconds": 6},
    {"action": "save_as", "path": ")" + c + R"("},
    {"action": "wait", "seconds": 6},
    {"action": "save_as", "path": ")" + d + R"("}
  ])");
  // the window's view: the 10 m map around (580, 250) px in an 800 x 500 window with the 360 px panel
  std::string out;
  const int status =
      runWithXEvents(actions,
                     "after 2\n" +  // 1.5 s into the first wait
                         xdoDrag(580, 250, 680, 250) +
                     "after 4\n"  // the second
                     "xdotool keydown ctrl sleep 0.3 keydown z sleep 0.3 keyup z sleep 0.3 keyup ctrl\n"
                     "after 6\n"  // the third
                     "xdotool keydown ctrl sleep 0.3 keydown y sleep 0.3 keyup y sleep 0.3 keyup ctrl\n"
                     "after 8\n"  // the fourth
                     "xdotool mousemove --window $w 680 250 sleep 0.5 mousedown 1 sleep 0.5 mouseup 1 sleep 0.5 "
                     "mousemove --window $w 700 450 sleep 0.5 key --delay 300 Delete\n",
                     out);
  ASSERT_EQ(status, 0) << out;
  const Scene empty = loadScene(sourcePath("scenes/empty.json"));
  const Scene moved = loadScene(a), undone = loadScene(b), redone = loadScene(c), deleted = loadScene(d);
  ASSERT_EQ(moved.static_obstacles.size(), 1u) << out;
  Vec2 centre(0, 0);
  for (const Vec2& v : moved.static_obstacles[0].vertices) centre += v / 4;
  std::printf("dragged the box's centre from (5, 5) to (%.3f, %.3f)\n", centre.x(), centre.y());
  EXPECT_GT(centre.x(), 6.5) << out;  // 100 px at 37.4 px/m: 2.7 m
  EXPECT_LT(centre.x(), 9.0) << out;
  EXPECT_NEAR(centre.y(), 5.0, 0.3) << out;
  Scene box = empty;
  box.static_obstacles = {rect(4, 4, 6, 6)};
  EXPECT_TRUE(undone == box) << out;
  EXPECT_TRUE(redone == moved) << out;
  EXPECT_TRUE(deleted == empty) << out;
}

// Real X input on a moving obstacle (xdotool, as above): with the select tool a drag that grabs its ellipse (off its
// path point's handle) moves the whole path by about 75 px / 37.4 px per m, and a click on it then Delete removes
// it.
TEST_F(Gui, RealMouseDragsAMovingPathAndDeleteRemovesIt) {
  if (std::system("command -v xdotool > /dev/null") != 0)
    GTEST_SKIP() << "xdotool is not installed (setup.sh installs it)";
  const std::string a = path("a.json"), b = path("b.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_moving", "semi_axes": [0.5, 0.5], "points": [[5, 5], [7, 5]], "speed": 1},
    {"action": "camera", "preset": "top"},
    {"action": "wait", "seconds": 10},
    {"action": "save_as", "path": ")" + a + R"("},
    {"action": "wait", "seconds": 8},
    {"action": "save_as", "path": ")" + b + R"("}
  ])");
  // (5, 5) m is at (580, 250) px; the press at (5, 5.35) m, inside the ellipse and 0.35 m from the path point
  std::string out;
  const int status =
      runWithXEvents(actions,
                     "after 2\n" +
                         xdoDrag(580, 237, 655, 237) +
                     "after 4\n"
                     "xdotool mousemove --window $w 655 237 sleep 0.5 mousedown 1 sleep 0.5 mouseup 1 sleep 0.5 "
                     "mousemove --window $w 700 450 sleep 0.5 key --delay 300 Delete\n",
                     out);
  ASSERT_EQ(status, 0) << out;
  const Scene moved = loadScene(a), deleted = loadScene(b);
  ASSERT_EQ(moved.moving_obstacles.size(), 1u) << out;
  const auto& path0 = moved.moving_obstacles[0].path;
  ASSERT_EQ(path0.size(), 2u);
  const Vec2 shift = path0[0].p - Vec2(5, 5);
  std::printf("dragged the path by (%.3f, %.3f)\n", shift.x(), shift.y());
  EXPECT_GT(shift.x(), 1.5) << out;  // 75 px at 37.4 px/m: 2.0 m
  EXPECT_LT(shift.x(), 2.5) << out;
  EXPECT_NEAR(shift.y(), 0.0, 0.3) << out;
  EXPECT_NEAR((path0[1].p - path0[0].p - Vec2(2, 0)).norm(), 0.0, 1e-9) << out;  // the whole path, rigidly
  EXPECT_EQ(path0[1].t, 2.0);
  EXPECT_TRUE(deleted.moving_obstacles.empty()) << out;
}

// Real X clicks on a panel widget and in the view, and the mouse's camera control (xdotool, as above): a
// click on the "goal" radio button (its place in the 800 x 500 layout of the goldens) and one in the view at
// (680, 150) px set the goal there, about (7.4, 7.4) m; three wheel clicks zoom the view and a right drag orbits it
// (each changes most of the view's pixels).
TEST_F(Gui, RealClicksSetTheGoalAndTheMouseMovesTheCamera) {
  if (std::system("command -v xdotool > /dev/null") != 0)
    GTEST_SKIP() << "xdotool is not installed (setup.sh installs it)";
  const std::string a = path("a.json"), s1 = path("s1.png"), s2 = path("s2.png"), s3 = path("s3.png");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "camera", "preset": "top"},
    {"action": "wait", "seconds": 8},
    {"action": "save_as", "path": ")" + a + R"("},
    {"action": "screenshot", "path": ")" + s1 + R"("},
    {"action": "wait", "seconds": 5},
    {"action": "screenshot", "path": ")" + s2 + R"("},
    {"action": "wait", "seconds": 5},
    {"action": "screenshot", "path": ")" + s3 + R"("}
  ])");
  std::string out;
  const int status = runWithXEvents(actions,
                        "after 1\n"
                        "xdotool mousemove --window $w 207 182 sleep 0.5 mousedown 1 sleep 0.3 mouseup 1 sleep 0.5 "
                           "mousemove --window $w 680 150 sleep 0.5 mousedown 1 sleep 0.3 mouseup 1 sleep 0.5\n"
                        "after 4\n"  // the second wait
                        "xdotool mousemove --window $w 580 300 sleep 0.3 click 4 sleep 0.3 click 4 sleep 0.3 click 4 "
                           "sleep 0.3\n"
                        "after 6\n"  // the third
                        "xdotool mousemove --window $w 500 250 sleep 0.3 mousedown 3 sleep 0.3 mousemove --window $w "
                           "540 250 sleep 0.3 mousemove --window $w 580 250 sleep 0.3 mousemove --window $w 620 250 "
                           "sleep 0.3 mousemove --window $w 660 260 sleep 0.3 mouseup 3\n"
                        , out);
  ASSERT_EQ(status, 0) << out;
  const Scene set = loadScene(a);
  std::printf("the goal clicked at (%.3f, %.3f)\n", set.goal.x(), set.goal.y());
  EXPECT_NEAR(set.goal.x(), 7.4, 0.5) << out;
  EXPECT_NEAR(set.goal.y(), 7.4, 0.5) << out;
  Scene expected = loadScene(sourcePath("scenes/empty.json"));
  expected.goal = set.goal;
  EXPECT_TRUE(set == expected) << out;  // nothing else changed
  // fraction of the view's pixels that differ by more than 8 (the floor's checker tiles differ by about 20)
  auto viewChanged = [](const render::Image& x, const render::Image& y) {
    long n = 0, all = 0;
    for (int r = 0; r < x.height; ++r)
      for (int c = 370; c < x.width; ++c, ++all) {
        int m = 0;
        for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(int(x.pixel(c, r)[k]) - int(y.pixel(c, r)[k])));
        n += m > 8;
      }
    return static_cast<double>(n) / all;
  };
  const render::Image i1 = render::readPng(s1), i2 = render::readPng(s2), i3 = render::readPng(s3);
  const double zoomed = viewChanged(i1, i2), orbited = viewChanged(i2, i3);
  std::printf("view pixels changed: %.2f by the wheel, %.2f by the right drag\n", zoomed, orbited);
  EXPECT_GT(zoomed, 0.2);
  EXPECT_GT(orbited, 0.2);
}

// The Open / Save As dialog lists a folder (".." first, folders, then *.json files, by name; hidden entries
// and other files left out), enters folders and opens or saves the picked or typed file; it is drawn as a modal over
// the window. On Open with unsaved changes the prompt comes first: Cancel keeps them, Discard shows the dialog.
TEST_F(Gui, FileDialogListsAFolderOpensAndSaves) {
  const fs::path root = dir_ / "files";
  fs::create_directories(root / "maps" / "deep");
  fs::create_directories(root / ".hidden_folder");
  fs::copy_file(sourcePath("scenes/empty.json"), root / "b.json");
  fs::copy_file(sourcePath("scenes/empty.json"), root / "A.json");
  fs::copy_file(sourcePath("scenes/empty.json"), root / ".hidden.json");
  fs::copy_file(sourcePath("scenes/fig7.json"), root / "maps" / "c.json");
  std::ofstream(root / "notes.txt") << "not a scene\n";
  const std::string r = root.string(), before = path("before.png"), with = path("with.png");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "screenshot", "path": ")" + before + R"("},
    {"action": "open_dialog", "mode": "open", "folder": ")" + r + R"("},
    {"action": "screenshot", "path": ")" + with + R"("},
    {"action": "dialog_pick", "name": "maps"},
    {"action": "dialog_pick", "name": ".."},
    {"action": "dialog_pick", "name": "maps/c.json"},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 2], "size": [0.5, 0.5]},
    {"action": "open_dialog", "mode": "open"},
    {"action": "confirm_discard", "discard": false},
    {"action": "open_dialog", "mode": "open"},
    {"action": "confirm_discard", "discard": true},
    {"action": "dialog_pick", "name": ")" + r + R"(/b.json"},
    {"action": "add_obstacle", "shape": "rectangle", "center": [5, 5], "size": [1, 1]},
    {"action": "open_dialog", "mode": "save_as"},
    {"action": "dialog_pick", "name": "new.json"},
    {"action": "add_obstacle", "shape": "rectangle", "center": [2, 7], "size": [1, 1]},
    {"action": "open_dialog", "mode": "save_as"},
    {"action": "dialog_pick", "name": "A.json"},
    {"action": "confirm_overwrite", "replace": false},
    {"action": "open_dialog", "mode": "save_as"},
    {"action": "dialog_pick", "name": "A.json"},
    {"action": "confirm_overwrite", "replace": true},
    {"action": "open_dialog", "mode": "save_as"},
    {"action": "dialog_pick", "name": "A.json"}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 800x500"), 0) << log;
  EXPECT_NE(log.find("[1] open_dialog: open: " + r + ": .., maps/, A.json, b.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[3] dialog_pick: " + r + "/maps: .., deep/, c.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[4] dialog_pick: " + r + ": .., maps/, A.json, b.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[5] dialog_pick: opened " + r + "/maps/c.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[7] open_dialog: the scene has unsaved changes: discard them first\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[8] confirm_discard: kept the changes\n"), std::string::npos) << log;
  // Discard shows the dialog, in the scene's folder
  EXPECT_NE(log.find("[10] confirm_discard: open: " + r + "/maps: .., deep/, c.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[11] dialog_pick: opened " + r + "/b.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[13] open_dialog: save as: " + r + ": .., maps/, A.json, b.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[14] dialog_pick: saved " + r + "/new.json\n"), std::string::npos) << log;
  Scene expected = loadScene(sourcePath("scenes/empty.json"));
  expected.static_obstacles = {rect(4.5, 4.5, 5.5, 5.5)};
  EXPECT_TRUE(loadScene((root / "new.json").string()) == expected);
  EXPECT_TRUE(loadScene((root / "b.json").string()) == loadScene(sourcePath("scenes/empty.json")));  // untouched
  // Save As onto an existing file asks first: Cancel keeps it, Replace saves over it; the document's own file does
  // not ask.
  EXPECT_NE(log.find("[17] dialog_pick: " + r + "/A.json exists: replace it?\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[18] confirm_overwrite: not saved: kept " + r + "/A.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[21] confirm_overwrite: saved " + r + "/A.json\n"), std::string::npos) << log;
  EXPECT_NE(log.find("[23] dialog_pick: saved " + r + "/A.json\n"), std::string::npos) << log;
  expected.static_obstacles.push_back(rect(1.5, 6.5, 2.5, 7.5));
  EXPECT_TRUE(loadScene((root / "A.json").string()) == expected);
  // the modal covers the middle of the window
  const render::Image a = render::readPng(before), b = render::readPng(with);
  long diff = 0;
  for (int y = 100; y < 400; ++y)
    for (int x = 200; x < 600; ++x) {
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
      diff += m > 24;
    }
  EXPECT_GT(diff, 40000) << "no dialog drawn";
  // errors
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "dialog_pick", "name": "a.json"}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0]: dialog_pick: no file dialog open (use open_dialog first)"), std::string::npos) << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([
    {"action": "open_dialog", "mode": "open", "folder": ")" + r + R"(/nothing"},
    {"action": "dialog_pick", "name": "missing.json"}])"), log), 2) << log;
  EXPECT_NE(log.find("[0] open_dialog: open: " + r + "/nothing: .. (cannot list " + r + "/nothing: No such file or "
                     "directory)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("actions[1]: dialog_pick: " + r + "/nothing/missing.json: cannot open file"), std::string::npos)
      << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "confirm_discard", "discard": true}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0]: confirm_discard: no unsaved-changes prompt"), std::string::npos) << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "confirm_overwrite", "replace": true}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0]: confirm_overwrite: no replace-file prompt"), std::string::npos) << log;
}

namespace {

/// The numbers of a Digit run's line (GuiApp::digitLine) in the output line of action `index`.
struct DigitLine {
  double t = -1, torso = 0, error_mm = 0, max_error_mm = 0, factor = 0;
  int steps = -1, mpc = -1;
  std::string rest;  ///< "; paused", "; running" or "; outcome ..."
};
DigitLine digitLine(const std::string& log, int index, const std::string& prefix) {
  DigitLine d;
  const std::string head = "[" + std::to_string(index) + "] ";
  const size_t at = log.find(head);
  if (at == std::string::npos) return d;
  const size_t line = log.find(prefix, at);
  if (line == std::string::npos) return d;
  const char* p = log.c_str() + line + prefix.size();
  char phase[32];
  int n = 0;
  if (std::sscanf(p, "t = %lf s, %d steps, MPC(%d), %31[a-z], torso at %lf m, tracking error %lf mm (max %lf mm), %lfx "
                     "real time%n",
                  &d.t, &d.steps, &d.mpc, phase, &d.torso, &d.error_mm, &d.max_error_mm, &d.factor, &n) == 8)
    d.rest = std::string(p + n, log.c_str() + log.find('\n', line));
  return d;
}

}  // namespace

// Digit in MuJoCo walking the corridor in the GUI, on a worker thread. `run` simulates 3 s as fast as it
// goes and pauses there (exactly: t = 3.000 s); the robot stands (torso near 1 m) and walks (steps); the plot window
// has its tracking error (|COM - LIP reference| at 100 Hz from 0.5 s, when walking begins) and its MPC solves; a
// second of wall time while paused leaves the clock at 3 s; `play` at 0.5x takes at least 2 s of wall time for 1 s
// of simulated time; Step is one LIP step (T = 0.35 s); Reset restarts from the start.
TEST_F(Gui, DigitRunWalksPausesAndPlotsItsTrackingError) {
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "robot", "robot": "digit"},
    {"action": "run", "seconds": 3},
    {"action": "show", "plots": true},
    {"action": "wait", "seconds": 1},
    {"action": "play", "seconds": 1, "speed": 0.5},
    {"action": "step_run"},
    {"action": "reset_run"},
    {"action": "run", "seconds": 1}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 800x500"), 0) << log;
  EXPECT_NE(log.find("[1] robot: robot digit, safety margin 0.000 m"), std::string::npos) << log;
  const DigitLine at3 = digitLine(log, 2, "run (digit): ");
  EXPECT_NEAR(at3.t, 3.0, 1e-3) << log;
  EXPECT_EQ(at3.rest, "; paused") << log;
  EXPECT_GE(at3.steps, 3) << log;
  EXPECT_GT(at3.torso, 0.9) << log;  // standing (a fall is below 0.6 m)
  EXPECT_GT(at3.max_error_mm, 0.1) << log;  // Digit tracks the LIP, not exactly
  EXPECT_LT(at3.max_error_mm, 30) << log;
  EXPECT_GT(at3.factor, 0.1) << log;
  int samples = 0, solves = 0;
  double t0 = 0, t1 = 0, max_error = 0;
  const size_t plots = log.find("[3] show: ");
  ASSERT_NE(plots, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + log.find("plots: tracking error: ", plots),
                        "plots: tracking error: %d samples, t = %lf .. %lf s, max %lf m; MPC solve time: %d solves",
                        &samples, &t0, &t1, &max_error, &solves),
            5)
      << log;
  EXPECT_NEAR(samples, 250, 2) << log;  // 2.5 s of walking at 100 Hz
  EXPECT_NEAR(t0, 0.5, 0.01) << log;
  EXPECT_NEAR(t1, 3.0, 0.02) << log;
  EXPECT_NEAR(1000 * max_error, at3.max_error_mm, 0.5) << log;
  EXPECT_GT(solves, 10) << log;  // at 15 Hz during the steps
  const DigitLine waited = digitLine(log, 4, "; the Digit run: ");
  EXPECT_EQ(waited.t, at3.t) << log;  // paused: the worker waits
  EXPECT_EQ(waited.steps, at3.steps) << log;
  const DigitLine played = digitLine(log, 5, "; ");
  EXPECT_NEAR(played.t, 4.0, 1e-3) << log;
  EXPECT_GT(played.steps, at3.steps) << log;
  double wall = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + log.find("[5] play: "), "[5] play: play (digit): %lf s of wall time", &wall), 1)
      << log;
  EXPECT_GE(wall, 1.95) << log;  // paced at 0.5x real time
  EXPECT_NEAR(digitLine(log, 6, "step_run (digit): ").t, 4.35, 1e-3) << log;
  const DigitLine reset = digitLine(log, 7, "reset_run (digit): ");
  EXPECT_LT(reset.t, 0.01) << log;
  EXPECT_EQ(reset.steps, 0) << log;
  EXPECT_NEAR(digitLine(log, 8, "run (digit): ").t, 1.0, 1e-3) << log;
}

// A Digit run that cannot go on ends with its outcome and reason in the run's line (a moving obstacle crosses the
// start at 2 m/s: the MPC finds no step, or the robot's disc is hit); `run` stops there, early. An edit during a
// Digit run stops it with a message (it is not re-planned) and the next `run` starts a new one. Without the Digit
// model the run is refused with the loader's message.
TEST_F(Gui, DigitRunIsPushedAndSavesItsReport) {
  // A push given mid-run (as the panel's Push button does) acts from the next physics step, shows as an arrow while it
  // acts, and is in the saved report (sc-run-report/1, the fields of `stride run -o`); pushing a LIP run or saving a
  // report before the run has ended is refused.
  const std::string report = path("report.json"), during = path("during.png"), after = path("after.png");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "set_start", "point": [7.5, 7.5]},
    {"action": "robot", "robot": "digit"},
    {"action": "camera", "preset": "top"},
    {"action": "show", "hud": false},
    {"action": "run", "seconds": 3},
    {"action": "push", "force": [0, 45, 0], "duration": 0.2},
    {"action": "run", "seconds": 0.1},
    {"action": "screenshot", "path": ")" + during + R"("},
    {"action": "run", "seconds": 0.2},
    {"action": "screenshot", "path": ")" + after + R"("},
    {"action": "run", "seconds": 40},
    {"action": "save_report", "path": ")" + report + R"("}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 640x400"), 0) << log;
  EXPECT_NE(log.find("[6] push: push (0.0, 45.0, 0.0) N for 0.20 s from t = 3.000 s"), std::string::npos) << log;
  EXPECT_NE(log.find("[12] save_report: saved the Digit run's report (reached, 1 pushes) to " + report),
            std::string::npos)
      << log;
  const nlohmann::json r = nlohmann::json::parse(readText(report));
  EXPECT_EQ(r["format"], "sc-run-report/1");
  EXPECT_EQ(r["outcome"], "reached");
  ASSERT_EQ(r["pushes"].size(), 1u) << r.dump();
  EXPECT_NEAR(r["pushes"][0]["t"].get<double>(), 3.0, 0.002) << r.dump();  // the physics step after the pause
  EXPECT_EQ(r["pushes"][0]["duration"].get<double>(), 0.2);
  EXPECT_EQ(r["pushes"][0]["force"], nlohmann::json::parse("[0.0, 45.0, 0.0]"));
  for (const char* key : {"max_tracking_error", "min_static_clearance", "replans", "real_time_factor", "steps"})
    EXPECT_TRUE(r.contains(key)) << key;
  // the arrow: red pixels at 3.1 s (the push acts), none at 3.3 s (it has ended)
  auto red = [](const render::Image& im) {
    int n = 0;
    for (int i = 0; i < im.width * im.height; ++i) {
      const unsigned char* p = &im.rgb[3 * i];
      n += p[0] > 200 && p[1] < 90 && p[2] < 90;
    }
    return n;
  };
  const int red_during = red(render::readPng(during)), red_after = red(render::readPng(after));
  EXPECT_GT(red_during, red_after + 40) << log;
  EXPECT_LT(red_after, 10) << log;
  const nlohmann::json lip = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "run", "seconds": 1},
    {"action": "push", "force": [0, 45, 0]}])");
  EXPECT_EQ(runScript(lip, log), 2) << log;
  EXPECT_NE(log.find("actions[2]: push: no Digit run to push"), std::string::npos) << log;
  const nlohmann::json early = nlohmann::json::parse(R"([
    {"action": "robot", "robot": "digit"}, {"action": "run", "seconds": 1},
    {"action": "save_report", "path": ")" + report + R"("}])");
  EXPECT_EQ(runScript(early, log), 2) << log;
  EXPECT_NE(log.find("actions[2]: save_report: no report: the Digit run has not ended"), std::string::npos) << log;
}

// Real X input (xdotool, as above): Ctrl + a left drag in the view during a Digit run pushes the torso, as MuJoCo's
// `simulate` perturbs a body; the force is the drag's ground vector at 1/0.03 N per m (40 px at 37.4 px per m:
// about 36 N along +x), for the panel's 0.2 s, from the physics step after the paused run's 3.0 s.
TEST_F(Gui, RealCtrlDragPushesDigit) {
  if (std::system("command -v xdotool > /dev/null") != 0)
    GTEST_SKIP() << "xdotool is not installed (setup.sh installs it)";
  const std::string report = path("report.json");
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "set_start", "point": [7.5, 7.5]},
    {"action": "robot", "robot": "digit"},
    {"action": "camera", "preset": "top"},
    {"action": "run", "seconds": 3},
    {"action": "wait", "seconds": 8},
    {"action": "run", "seconds": 40},
    {"action": "save_report", "path": ")" + report + R"("}
  ])");
  std::string out;
  const int status = runWithXEvents(
      actions,
      "after 4\n"
      "xdotool mousemove --window $w 580 300 sleep 0.5 keydown ctrl sleep 0.3 mousedown 1 sleep 0.5 mousemove "
      "--window $w 600 300 sleep 0.5 mousemove --window $w 620 300 sleep 0.5 mouseup 1 sleep 0.3 keyup ctrl sleep 0.5 "
      "mousemove --window $w 700 450\n",
      out);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json r = nlohmann::json::parse(readText(report));
  ASSERT_EQ(r["pushes"].size(), 1u) << r.dump() << out;
  const nlohmann::json& f = r["pushes"][0]["force"];
  std::printf("Ctrl + drag pushed (%.1f, %.1f, %.1f) N\n", f[0].get<double>(), f[1].get<double>(), f[2].get<double>());
  EXPECT_GT(f[0].get<double>(), 28) << out;
  EXPECT_LT(f[0].get<double>(), 44) << out;
  EXPECT_NEAR(f[1].get<double>(), 0, 4) << out;
  EXPECT_EQ(f[2].get<double>(), 0);
  EXPECT_EQ(r["pushes"][0]["duration"].get<double>(), 0.2);
  EXPECT_NEAR(r["pushes"][0]["t"].get<double>(), 3.0, 0.002);
  EXPECT_EQ(r["outcome"], "reached") << out;
}

TEST_F(Gui, DigitRunShowsItsOutcomeAndAnEditReplansIt) {
  const nlohmann::json actions = nlohmann::json::parse(R"([
    {"action": "open", "path": ")" + sourcePath("scenes/empty.json") + R"("},
    {"action": "add_moving", "semi_axes": [0.8, 0.8], "points": [[7, 1.5], [1, 1.5]], "speed": 2},
    {"action": "robot", "robot": "digit"},
    {"action": "run", "seconds": 5},
    {"action": "delete_moving", "index": 0},
    {"action": "run", "seconds": 1},
    {"action": "add_obstacle", "shape": "rectangle", "center": [3, 3], "size": [1, 1]},
    {"action": "run", "seconds": 0.5}
  ])");
  std::string log;
  ASSERT_EQ(runScript(actions, log, "--size 640x400"), 0) << log;
  const DigitLine ended = digitLine(log, 3, "run (digit): ");
  EXPECT_GT(ended.t, 1.0) << log;
  EXPECT_LT(ended.t, 4.0) << log;
  const bool infeasible = ended.rest.find("; outcome infeasible at t = ") == 0;
  const bool collided = ended.rest.find("; outcome collided at t = ") == 0;
  EXPECT_TRUE(infeasible || collided) << log;
  EXPECT_NE(ended.rest.find(infeasible ? ": no MPC(0) solution for 3 consecutive steps"
                                       : ": the robot disc entered moving obstacle 0 at t = "),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("[4] delete_moving: delete_moving\n"), std::string::npos) << log;  // it had ended: no message
  EXPECT_NEAR(digitLine(log, 5, "run (digit): ").t, 1.0, 1e-3) << log;
  // The box on the diagonal from (1, 1) to (9, 9), dropped on the one-polytope corridor of the empty map while the
  // run is paused at t = 1 s: the run re-plans from Digit's COM at once (the action waits for it) and goes on.
  const size_t replanned = log.find("[6] add_obstacle: add_obstacle; Digit run re-planned from (");
  ASSERT_NE(replanned, std::string::npos) << log;
  const std::string line = log.substr(replanned, log.find('\n', replanned) - replanned);
  EXPECT_NE(line.find(") at t = 1.00 s (scene changed, "), std::string::npos) << line;
  int polytopes = 0;
  const size_t rebuilt = line.find("): rebuilt, corridor of ");
  ASSERT_NE(rebuilt, std::string::npos) << line;
  ASSERT_EQ(std::sscanf(line.c_str() + rebuilt, "): rebuilt, corridor of %d polytopes; the run continues", &polytopes),
            1);
  EXPECT_GE(polytopes, 2) << line;  // around the box
  const DigitLine continued = digitLine(log, 7, "run (digit): ");
  EXPECT_NEAR(continued.t, 1.5, 1e-3) << log;  // the same run, 0.5 s on
  EXPECT_NE(continued.rest.find(", 1 re-plans; paused"), std::string::npos) << continued.rest;
  EXPECT_EQ(
      runScript(nlohmann::json::parse(R"([{"action": "robot", "robot": "digit"}, {"action": "run", "seconds": 1}])"),
                log, "", "XDG_CONFIG_HOME='" + path("cfg") + "' STRIDE_ASSETS='" + path("no_assets") + "'"),
      2)
      << log;
  EXPECT_NE(log.find("actions[1]: run: cannot run Digit: " + path("no_assets") + "/digit/digit.xml: MuJoCo could not "
                     "load the model"),
            std::string::npos)
      << log;
  EXPECT_EQ(runScript(nlohmann::json::parse(R"([{"action": "robot", "robot": "atlas"}])"), log), 2) << log;
  EXPECT_NE(log.find("actions[0].robot: expected lip or digit"), std::string::npos) << log;
}

namespace {

/// Window goldens use the tolerance of every golden (tests/image_compare.h): at most 40 of 800 x 500 pixels may
/// differ by more than 24/255.
using test::kGoldenChannel;
using test::kGoldenFraction;

/// Pixels of `frame` differing from `golden` by more than kGoldenChannel (printed with `what`).
double pixelsBeyond(const render::Image& frame, const render::Image& golden, const std::string& what) {
  const auto d = test::compareImages(frame, golden, kGoldenChannel);
  const double pixels = d.same_size ? d.fraction * golden.width * golden.height : 1e300;
  std::printf("golden vs. %s: %.0f pixels differ by more than %d (limit %.0f), max channel difference %d\n",
              what.c_str(), pixels, kGoldenChannel, kGoldenFraction * golden.width * golden.height, d.max_channel_diff);
  return pixels;
}

/// Compares `frame` with tests/golden/NAME.png within the tolerance (on failure writes NAME.actual.png and
/// NAME.diff.png into the working folder) and returns the golden; with STRIDE_UPDATE_GOLDENS set, rewrites the
/// golden instead and returns nullopt (the caller skips).
std::optional<render::Image> expectMatchesWindowGolden(const render::Image& frame, const std::string& name) {
  const std::string golden = sourcePath("tests/golden/" + name + ".png");
  if (std::getenv("STRIDE_UPDATE_GOLDENS")) {
    render::writePng(frame, golden);
    return std::nullopt;
  }
  EXPECT_TRUE(fs::exists(golden)) << "missing golden " << golden;
  if (!fs::exists(golden)) return render::Image{};
  const render::Image ref = render::readPng(golden);
  const auto d = test::compareImages(frame, ref, kGoldenChannel);
  EXPECT_TRUE(d.same_size) << name << ": " << frame.width << " x " << frame.height << ", the golden " << ref.width
                           << " x " << ref.height;
  if (d.same_size && d.fraction > kGoldenFraction) {
    render::writePng(frame, fs::current_path().string() + "/" + name + ".actual.png");
    render::writePng(d.diff, fs::current_path().string() + "/" + name + ".diff.png");
  }
  EXPECT_LE(d.fraction, kGoldenFraction) << name << ": " << d.fraction * ref.width * ref.height
                                         << " pixels differ by more than " << kGoldenChannel
                                         << ", max channel difference " << d.max_channel_diff << "; wrote " << name
                                         << ".actual.png and .diff.png";
  pixelsBeyond(frame, ref, "this frame");
  return ref;
}

}  // namespace

// Goldens of the whole window (panels with relative paths only and no clock, the view), regenerated with
//   STRIDE_UPDATE_GOLDENS=1 ./build/tests/stride_tests --gtest_filter='Gui.*Golden'
// (each test prints its pixel counts). Each test also checks that a slightly different frame fails the tolerance.

// An edit frame: a static obstacle (one vertex dragged) and a moving obstacle previewed at t = 5 s; the same frame
// with the static obstacle 0.1 m to the right, or the moving one 0.1 s (0.1 m) later, must fail.
TEST_F(Gui, EditFrameMatchesGolden) {
  auto script = [](double dx, double t) {
    return nlohmann::json::parse(R"([
      {"action": "open", "path": "scenes/empty.json"},
      {"action": "add_obstacle", "shape": "rectangle", "center": [)" +
                                 std::to_string(4 + dx) + R"(, 5], "size": [2, 1]},
      {"action": "drag_vertex", "obstacle": 0, "vertex": 2, "to": [)" +
                                 std::to_string(5.5 + dx) + R"(, 6]},
      {"action": "add_moving", "semi_axes": [0.5, 0.35], "points": [[2, 8], [8, 8], [8, 2]], "speed": 1},
      {"action": "set_moving_loop", "index": 0, "mode": "repeat"},
      {"action": "preview_time", "t": )" +
                                 std::to_string(t) + R"(}
    ])");
  };
  auto shoot = [&](double dx, double t, const std::string& name) {
    return shootWindow(script(dx, t), "800x500", name);
  };
  const std::optional<render::Image> ref = expectMatchesWindowGolden(shoot(0, 5, "frame.png"), "gui_edit_frame");
  if (!ref) GTEST_SKIP() << "golden rewritten: gui_edit_frame";
  for (const auto& [dx, t] : {std::pair{0.1, 5.0}, std::pair{0.0, 5.1}}) {
    char what[64];
    std::snprintf(what, sizeof what, "moved frame (dx %.1f m, t %.1f s)", dx, t);
    EXPECT_GT(pixelsBeyond(shoot(dx, t, "moved.png"), *ref, what), kGoldenFraction * 800 * 500) << what;
  }
}

// A corridor step-through frame of fig7 (RRT* seed 3), reached by playing it: 3 s at 20 events/s, 90 frames, stop
// at event 61 of 182, the panel's corridor section in view (800 x 900). One event later must fail.
TEST_F(Gui, CorridorFrameMatchesGolden) {
  auto shoot = [&](double seconds, const std::string& name) {
    const nlohmann::json actions = nlohmann::json::parse(R"([
      {"action": "open", "path": "scenes/fig7.json"},
      {"action": "build_corridor", "seed": 3},
      {"action": "play_corridor", "seconds": )" + std::to_string(seconds) + R"(, "speed": 20}
    ])");
    return shootWindow(actions, "800x900", name);
  };
  const std::optional<render::Image> ref = expectMatchesWindowGolden(shoot(3, "frame.png"), "gui_corridor_frame");
  if (!ref) GTEST_SKIP() << "golden rewritten: gui_corridor_frame";
  EXPECT_GT(pixelsBeyond(shoot(3.05, "next.png"), *ref, "the next event's frame"), kGoldenFraction * 800 * 900);
}

// A run frame of fig7 (the LIP plan through the corridor of seed 3), reached by playing it: 20 s at 10x, 60 frames.
// The HUD is off (it shows the measured MPC solve time; so does the run panel, out of sight below). The frame one
// LIP step (0.35 s) later must fail.
TEST_F(Gui, RunFrameMatchesGolden) {
  auto shoot = [&](double seconds, const std::string& name) {
    const nlohmann::json actions = nlohmann::json::parse(R"([
      {"action": "open", "path": "scenes/fig7.json"},
      {"action": "build_corridor", "seed": 3},
      {"action": "show", "hud": false},
      {"action": "play", "seconds": )" + std::to_string(seconds) + R"(, "speed": 10}
    ])");
    return shootWindow(actions, "800x500", name);
  };
  const std::optional<render::Image> ref = expectMatchesWindowGolden(shoot(20, "frame.png"), "gui_run_frame");
  if (!ref) GTEST_SKIP() << "golden rewritten: gui_run_frame";
  EXPECT_GT(pixelsBeyond(shoot(20.35, "later.png"), *ref, "the frame a step later"), kGoldenFraction * 800 * 500);
}

// An obstacle dropped on the corridor during a (paused) Digit run; the view shows the re-planned corridor
// around it at once, with Digit where it stood (t = 1 s). The obstacle dropped 0.1 m to the right must fail.
TEST_F(Gui, DigitRunReplanFrameMatchesGolden) {
  auto shoot = [&](double dx, const std::string& name) {
    const nlohmann::json actions = nlohmann::json::parse(R"([
      {"action": "open", "path": "scenes/empty.json"},
      {"action": "robot", "robot": "digit"},
      {"action": "show", "hud": false},
      {"action": "camera", "preset": "top"},
      {"action": "run", "seconds": 1},
      {"action": "add_obstacle", "shape": "rectangle", "center": [)" + std::to_string(3 + dx) + R"(, 3], "size": [1, 1]}
    ])");
    return shootWindow(actions, "800x500", name);
  };
  const std::optional<render::Image> ref = expectMatchesWindowGolden(shoot(0, "frame.png"), "gui_digit_replan");
  if (!ref) GTEST_SKIP() << "golden rewritten: gui_digit_replan";
  EXPECT_GT(pixelsBeyond(shoot(0.1, "moved.png"), *ref, "the obstacle 0.1 m to the right"),
            kGoldenFraction * 800 * 500);
}

// A Digit run frame: the empty map's run paused at t = 3 s by `run` (the simulation is deterministic), the follow
// camera, HUD off (it shows measured QP times). One LIP step (0.35 s) later must fail.
TEST_F(Gui, DigitRunFrameMatchesGolden) {
  auto shoot = [&](double seconds, const std::string& name) {
    const nlohmann::json actions = nlohmann::json::parse(R"([
      {"action": "open", "path": "scenes/empty.json"},
      {"action": "robot", "robot": "digit"},
      {"action": "show", "hud": false},
      {"action": "camera", "preset": "follow"},
      {"action": "run", "seconds": )" + std::to_string(seconds) + R"(}
    ])");
    return shootWindow(actions, "800x500", name);
  };
  const std::optional<render::Image> ref = expectMatchesWindowGolden(shoot(3, "frame.png"), "gui_digit_frame");
  if (!ref) GTEST_SKIP() << "golden rewritten: gui_digit_frame";
  EXPECT_GT(pixelsBeyond(shoot(3.35, "later.png"), *ref, "the frame a step later"), kGoldenFraction * 800 * 500);
}
