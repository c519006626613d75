// The construction trace sc-trace/1 read back (planner/corridor/trace_io.h): recorded traces reload event for event,
// bad events are named by file, JSON path and problem, and `stride corridor --from-trace` draws the same frame as
// the live construction.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"
#include "planner/corridor/pipeline.h"
#include "planner/corridor/trace.h"
#include "planner/corridor/trace_io.h"
#include "planner/scene/scene_io.h"
#include "sample_maps.h"

using namespace stride;
using stride::test::sampleMaps;
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

ordered_json recordedTrace(const std::string& map, CorridorMethod method = CorridorMethod::Iris) {
  const Scene scene = loadScene(map);
  CorridorPipelineOptions opt;
  opt.method = method;
  TraceRecorder trace;
  buildCorridorForScene(scene, opt, &trace);
  return trace.document(scene.name);
}

std::string errorOf(const std::string& text) {
  try {
    parseTrace(text, "traces/bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(TraceFile, RecordedTracesReloadEventForEvent) {
  for (const std::string& map : sampleMaps()) {
    const ordered_json doc = recordedTrace(map);
    const TraceFile back = parseTrace(doc.dump(1), map);
    EXPECT_EQ(back.scene, doc["scene"]);
    ASSERT_EQ(back.events.size(), doc["events"].size()) << map;
    for (size_t i = 0; i < back.events.size(); ++i)
      EXPECT_EQ(back.events[i], doc["events"][i]) << map << " event " << i;
    EXPECT_EQ(back.events.back()["type"], "finished");
  }
}

TEST(TraceFile, BadEventsNameTheFileAndThePath) {
  const ordered_json doc = recordedTrace(sampleMaps().front());
  auto firstOf = [&](const std::string& type) {
    for (size_t i = 0; i < doc["events"].size(); ++i)
      if (doc["events"][i]["type"] == type) return i;
    ADD_FAILURE() << "no " << type << " event";
    return size_t{0};
  };
  const size_t iris = firstOf("iris_iteration"), poly = firstOf("polytope"), cheb = firstOf("chebyshev"),
               chain = firstOf("chain");
  struct Case {
    std::function<void(ordered_json&)> edit;
    std::string path, problem;
  };
  auto at = [](size_t i) { return "events[" + std::to_string(i) + "]"; };
  const std::vector<Case> cases = {
      {[](ordered_json& j) { j["format"] = "sc-trace/0"; }, "traces/bad.json: format", "wrong format tag"},
      {[](ordered_json& j) { j.erase("events"); }, "events", "missing field"},
      {[](ordered_json& j) { j["events"][0]["type"] = "teleport"; }, "events[0].type", "unknown event type 'teleport'"},
      {[](ordered_json& j) { j["events"][0].erase("step"); }, "events[0].step", "missing field"},
      {[&](ordered_json& j) { j["events"][iris]["contains_seed"] = 1; }, at(iris) + ".contains_seed", "true or false"},
      {[&](ordered_json& j) { j["events"][iris]["polytope"]["b"].erase(0); }, at(iris) + ".polytope.b",
       "one entry per row"},
      {[&](ordered_json& j) { j["events"][poly]["id"] = -1; }, at(poly) + ".id", "whole number"},
      {[&](ordered_json& j) { j["events"][poly]["ellipse"]["C"][1] = {1}; }, at(poly) + ".ellipse.C[1]",
       "expected [x, y]"},
      {[&](ordered_json& j) { j["events"][cheb]["ids"] = {1}; }, at(cheb) + ".ids", "2 polytope ids"},
      {[&](ordered_json& j) { j["events"][chain]["waypoint"] = "here"; }, at(chain) + ".waypoint", "expected an array"},
  };
  for (const Case& c : cases) {
    ordered_json j = doc;
    c.edit(j);
    const std::string e = errorOf(j.dump());
    EXPECT_NE(e.find("traces/bad.json"), std::string::npos) << e;
    EXPECT_NE(e.find(c.path), std::string::npos) << e;
    EXPECT_NE(e.find(c.problem), std::string::npos) << e;
  }
  EXPECT_NE(errorOf("{\"format\": \"sc-trace/1\", ").find("malformed JSON"), std::string::npos);
}

TEST(TraceFile, FromTraceDrawsTheFrameOfTheLiveConstruction) {
  const auto maps = sampleMaps();
  const fs::path dir = fs::temp_directory_path() / "stride_trace_io";
  fs::create_directories(dir);
  const std::string trace = (dir / "trace.json").string(), live = (dir / "live.png").string(),
                    saved = (dir / "saved.png").string();
  const std::string exe = STRIDE_EXE;
  auto status = [](const std::string& cmd) { return WEXITSTATUS(std::system((cmd + " 2>/dev/null").c_str())); };
  ASSERT_EQ(status(exe + " corridor " + maps[0] + " --trace " + trace + " --png-at 4 --png " + live +
                   " --size 320x240 -q"), 0);
  ASSERT_EQ(status(exe + " corridor " + maps[0] + " --from-trace " + trace + " --png-at 4 --png " + saved +
                   " --size 320x240 -q"), 0);
  EXPECT_EQ(readFile(live), readFile(saved));
  fs::remove(saved);
  EXPECT_EQ(status(exe + " corridor " + maps[1] + " --from-trace " + trace + " --png " + saved + " -q"), 2);
  EXPECT_EQ(status(exe + " corridor " + maps[0] + " --from-trace " + trace + " -q"), 2);
  EXPECT_EQ(status(exe + " corridor " + maps[0] + " --from-trace " + trace + " --png " + saved + " -o x.json -q"), 2);
  EXPECT_FALSE(fs::exists(saved));
  fs::remove_all(dir);
}
