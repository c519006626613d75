// --seed-path (app/shared_options.h) on every command that plans a corridor, and the CLI's report of an
// unreachable goal: exit 3 with the reason.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "planner/scene/scene_io.h"
#include "tests/random_scenes.h"
#include "tests/run_stride.h"

namespace {

using Result = test::StrideResult;
using test::runStride;

}  // namespace

TEST(CliSeedPath, EveryCorridorCommandHasTheOption) {
  for (const char* c : {"corridor", "plan", "run", "render", "bench corridor", "bench mpc", "bench digit",
                        "bench push"}) {
    const Result help = runStride(std::string(c) + " --help");
    EXPECT_NE(help.output.find("--seed-path TEXT:{rrtstar,thetastar}=rrtstar"), std::string::npos) << c;
  }
  const std::string scene = std::string(STRIDE_SOURCE_DIR) + "/scenes/fig7.json";
  EXPECT_EQ(runStride("corridor " + scene + " --seed-path astar -q").code, 2);
}

TEST(CliSeedPath, AnUnreachableGoalExitsWith3AndTheReason) {
  // The goal walled in (a closed door) on a random map: RRT* gives up after its iterations, Theta* proves it.
  stride::Scene s;
  for (unsigned seed = 1; seed < 100; ++seed) {
    s = stride::test::randomScene(seed, 30, 40, 2.5, true);
    if (s.static_obstacles.back().vertices[0].y() - s.static_obstacles[s.static_obstacles.size() - 2].vertices[2].y() <
        0.5)
      break;  // door narrower than 0.5 m: closed for the 0.3 m robot
  }
  const std::string path = (std::filesystem::temp_directory_path() / "stride-unreachable.json").string();
  stride::saveScene(s, path);
  const Result r = runStride("corridor " + path + " --seed-path thetastar");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("no seed path: the goal is unreachable"), std::string::npos) << r.output;
  std::filesystem::remove(path);
}
