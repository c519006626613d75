// The CLI's shared contract (app/main.cpp, app/shared_options.h): every output option is checked writable while
// the options are parsed (exit 2 naming the option and the path, before any work), every listed command exists,
// and --help shows the shared options' defaults.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <memory>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

#include "render/video_encoder.h"
#include "tests/run_stride.h"

namespace {

using Result = test::StrideResult;
using test::runStride;

const std::string kScene = std::string(STRIDE_SOURCE_DIR) + "/scenes/fig7.json";
const std::string kMissing = "/nonexistent-stride-folder/out";

TEST(Cli, EveryOutputInAMissingFolderIsRefusedBeforeAnyWork) {
  // Each of these would otherwise plan, simulate or render for seconds to minutes before writing.
  const std::string maps = std::string(STRIDE_SOURCE_DIR) + "/tests/data/maps-sample";
  // Per command, its output options: the flag given and the name the error should use.
  struct Outputs {
    std::string command;
    std::vector<std::pair<std::string, std::string>> options;
  };
  const std::vector<Outputs> commands = {
      {"corridor " + kScene, {{"-o", "--output"}, {"--trace", "--trace"}, {"--video", "--video"}, {"--png", "--png"}}},
      {"plan " + kScene, {{"-o", "--output"}}},
      {"render " + kScene, {{"--png", "--png"}}},
      {"run " + kScene, {{"-o", "--report"}, {"--plots", "--plots"}, {"--video", "--video"}, {"--png", "--png"}}},
      {"walk", {{"-o", "--report"}, {"--video", "--video"}, {"--png", "--png"}}},
      {"gui", {{"--screenshot", "--screenshot"}}},
      {"bench corridor --maps " + maps, {{"--csv", "--csv"}, {"--png", "--png"}}},
      {"bench digit " + kScene, {{"-o", "--out"}, {"--png", "--png"}}},
      {"bench push " + kScene, {{"-o", "--out"}, {"--png", "--png"}}},
      {"bench qp", {{"-o", "--out"}}},
  };
  std::vector<std::pair<std::string, std::string>> cases;
  for (const Outputs& c : commands)
    for (const auto& [flag, name] : c.options) cases.push_back({c.command + " " + flag, name});
  for (const auto& [args, option] : cases) {
    const Result r = runStride(args + " " + kMissing + ".x -q");
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(option), std::string::npos) << args << ": the error should name " << option << "\n"
                                                        << r.output;
    EXPECT_NE(r.output.find(kMissing), std::string::npos) << args << ": the error should name the path\n" << r.output;
  }
}

TEST(Cli, AWritableOutputPassesTheCheckAndLeavesNoProbeBehind) {
  const std::string dir = ::testing::TempDir() + "cli_probe";
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  const Result r = runStride("corridor " + kScene + " -o " + dir + "/c.json -q");
  EXPECT_EQ(r.code, 0) << r.output;
  FILE* p = popen(("ls -A '" + dir + "'").c_str(), "r");
  std::array<char, 512> buf{};
  std::string listing;
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) listing.append(buf.data(), n);
  pclose(p);
  EXPECT_EQ(listing, "c.json\n");
}

TEST(Cli, EveryCommandOfTheTableIsListedAndTheSharedOptionsShowTheirDefaults) {
  const Result top = runStride("--help");
  for (const char* c : {"corridor", "render", "run", "gen-maps", "plan", "walk", "gui", "bench"})
    EXPECT_NE(top.output.find(c), std::string::npos) << c;
  const Result bench = runStride("bench --help");
  for (const char* c : {"corridor", "render", "mpc", "push", "digit", "qp"})
    EXPECT_NE(bench.output.find(c), std::string::npos) << c;
  const Result push = runStride("bench push --help");
  EXPECT_NE(push.output.find("--seed UINT=1"), std::string::npos) << push.output;
  EXPECT_NE(push.output.find("--jobs INT:INT in [1 - 64]=2"), std::string::npos) << push.output;
  const Result plan = runStride("plan --help");
  EXPECT_NE(plan.output.find("--solver TEXT:{fast,ipopt}=fast"), std::string::npos) << plan.output;
  const Result bad = runStride("plan " + kScene + " --solver foo -q");
  EXPECT_EQ(bad.code, 2) << bad.output;
}

TEST(Cli, ThePlanReplansRoundAParkedDiscUnlessToldNotTo) {
  // The room whose disc comes to rest on the corridor ahead at t = 50.5 s (docs/mpc.md): `stride plan` records
  // the re-plan in the plan file; --no-parked-replan plans the corridor once, as the paper does.
  const std::string scene = std::string(STRIDE_SOURCE_DIR) + "/tests/data/scenes/disc_parks_on_the_corridor.json";
  const std::string dir = ::testing::TempDir() + "stride_parked_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  auto replans = [&](const std::string& flags) {
    const Result r = runStride("plan " + scene + " -q -o " + dir + "/plan.json" + flags);
    EXPECT_EQ(r.code, 0) << r.output;
    std::ifstream in(dir + "/plan.json");
    return nlohmann::json::parse(in).value("replans", nlohmann::json::array());  // absent when none
  };
  const nlohmann::json with = replans(""), without = replans(" --no-parked-replan");
  ASSERT_EQ(with.size(), 1u) << with.dump();
  EXPECT_EQ(with[0].at("cause"), "obstacle 1 parked");
  EXPECT_EQ(with[0].at("kind"), "rebuilt");
  EXPECT_TRUE(without.empty()) << without.dump();
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST(CliRunVideo, TheDigitRunsVideoHasAFrameForEveryFrameTimeOfTheRun) {
  // `stride run --video` renders on its own thread from a bounded queue of snapshots (render/run_video.h): the video
  // must still hold one frame per 1 / fps s of the run, in order, none lost when the run ends, at the asked size.
  const std::string dir = testing::TempDir() + "stride_run_video_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string scene = dir + "/short.json", video = dir + "/run.mp4", report = dir + "/run.json";
  std::ofstream(scene) << R"({"format": "sc-scene/1", "name": "short", "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"radius": 0.5}, "start": [7.5, 7.5], "goal": [9, 9], "static_obstacles": [], "moving_obstacles": []})";
  const Result r = runStride("run " + scene + " -q --video " + video + " --fps 10 --size 320x180 -o " + report);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(report);
  const nlohmann::json rep = nlohmann::json::parse(in);
  const double t_end = rep["simulated_time"].get<double>();
  const stride::render::VideoInfo info = stride::render::probeVideo(video);
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 180);
  EXPECT_NEAR(info.frames, std::floor(t_end * 10) + 1, 1) << "simulated " << t_end << " s";
  std::filesystem::remove_all(dir);
}

namespace {

/// A short walk (1.4 m on the empty map) for benches that run Digit many times.
std::string writeShortScene(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string scene = dir + "/short.json";
  std::ofstream(scene) << R"({"format": "sc-scene/1", "name": "short", "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"radius": 0.5}, "start": [7.5, 7.5], "goal": [9, 9], "static_obstacles": [], "moving_obstacles": []})";
  return scene;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(CliBenchItems, FourShardsMergedEqualTheSingleRunAndAResumeRunsOnlyWhatIsMissing) {
  // bench/items.h: 4 shards of `bench push`, run side by side by GNU parallel into one --items folder, then the
  // same command over the folder (it runs nothing) give exactly the single run's results. A run stopped after
  // shard 1 of 2 and resumed without --shard runs only the other trials: the stored ones are not run again.
  if (std::system("command -v parallel > /dev/null") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const std::string dir = testing::TempDir() + "stride_bench_items_" + std::to_string(::getpid());
  const std::string scene = writeShortScene(dir), bench = "bench push " + scene + " --trials 4 --jobs 1 -q";
  ASSERT_EQ(runStride(bench + " -o " + dir + "/single.json").code, 0);
  const std::string shards = "parallel --halt now,fail=1 '" + std::string(STRIDE_EXE) + "' " + bench +
                             " --items " + dir + "/items --shard {}/4 ::: 1 2 3 4";
  ASSERT_EQ(std::system(shards.c_str()), 0) << shards;
  const Result merged = runStride("bench push " + scene + " --trials 4 --jobs 1 --items " + dir + "/items -o " + dir +
                                  "/merged.json");
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_NE(merged.output.find("bench push: 0 trials run, 4 taken from " + dir + "/items"), std::string::npos)
      << merged.output;
  const nlohmann::json single = readJson(dir + "/single.json");
  EXPECT_EQ(readJson(dir + "/merged.json"), single);
  EXPECT_EQ(single["trials"], 4);
  EXPECT_EQ(single["complete"], true);
  // `bench merge` gives the same from the folder alone, and its plot
  const Result merge = runStride("bench merge " + dir + "/items -o " + dir + "/merge.json --png " + dir + "/merge.png");
  ASSERT_EQ(merge.code, 0) << merge.output;
  EXPECT_EQ(readJson(dir + "/merge.json"), single);
  EXPECT_GT(std::filesystem::file_size(dir + "/merge.png"), 1000u);

  ASSERT_EQ(runStride(bench + " --items " + dir + "/resume --shard 1/2").code, 0);  // "killed" after trials 0, 2
  // a merge of the stopped run's folder says what is missing, and assembles it only when told to
  const Result missing = runStride("bench merge " + dir + "/resume -o " + dir + "/partial.json");
  EXPECT_EQ(missing.code, 3) << missing.output;
  EXPECT_NE(missing.output.find("2 of 4 push items missing (1, 3)"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/partial.json"));
  ASSERT_EQ(runStride("bench merge " + dir + "/resume --partial -q -o " + dir + "/partial.json").code, 0);
  EXPECT_EQ(readJson(dir + "/partial.json")["trials"], 2);
  EXPECT_EQ(readJson(dir + "/partial.json")["complete"], false);
  const auto stored = std::filesystem::last_write_time(dir + "/resume/item-00000.json");
  const Result resumed = runStride("bench push " + scene + " --trials 4 --jobs 1 --items " + dir + "/resume -o " +
                                   dir + "/resumed.json");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("bench push: 2 trials run, 2 taken from"), std::string::npos) << resumed.output;
  EXPECT_EQ(std::filesystem::last_write_time(dir + "/resume/item-00000.json"), stored);
  EXPECT_EQ(readJson(dir + "/resumed.json"), single);
  // items of other options are refused, naming the file and the field
  const Result other = runStride(bench + " --seed 2 --items " + dir + "/resume");
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("item-0000"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("key: the folder holds items of another bench or other options"), std::string::npos)
      << other.output;
  std::filesystem::remove_all(dir);
}
