// `--items DIR` and `stride bench merge DIR...` (bench/items.h, app/bench_merge.h) for the benches over folders
// of maps: shards into one folder, or into a folder each, merged, give the single run's per-map results; a rerun
// over a folder runs only the maps whose result is missing or whose file changed; mixed folders are refused.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/run_stride.h"

namespace {

namespace fs = std::filesystem;
using test::runStride;

const std::string kMaps = STRIDE_SAMPLE_MAPS;

std::string freshDir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("stride_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

/// The rows of a bench corridor CSV with the timing columns (seed_path_ms, corridor_ms: they differ run to run)
/// blanked.
std::vector<std::string> csvWithoutTimes(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    std::string cell, row;
    for (int col = 0; std::getline(ss, cell, ','); ++col) row += (col == 3 || col == 4 ? "" : cell) + ",";
    rows.push_back(row);
  }
  return rows;
}

TEST(BenchMerge, CorridorShardsInTheirOwnFoldersMergeToTheSingleRunsRows) {
  const std::string d = freshDir("merge_corridor");
  const std::string bench = "bench corridor --maps " + kMaps + " --repeat 1 -q";
  ASSERT_EQ(runStride(bench + " --csv " + d + "/single.csv").code, 0);
  for (int k = 1; k <= 3; ++k) {
    const std::string dir = d + "/shard" + std::to_string(k);
    const auto r = runStride(bench + " --shard " + std::to_string(k) + "/3 --items " + dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const auto merged = runStride("bench merge " + d + "/shard1 " + d + "/shard2 " + d + "/shard3 --csv " + d +
                                "/merged.csv");
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_NE(merged.output.find("| all | 24 |"), std::string::npos) << merged.output;
  const std::vector<std::string> single = csvWithoutTimes(d + "/single.csv");
  EXPECT_EQ(single.size(), 25u);  // header + 24 maps
  EXPECT_EQ(csvWithoutTimes(d + "/merged.csv"), single);
  // two shards of three are not the whole bench
  const auto partial = runStride("bench merge " + d + "/shard1 " + d + "/shard3");
  EXPECT_EQ(partial.code, 3) << partial.output;
  EXPECT_NE(partial.output.find("8 of 24 corridor items missing (1, 4, 7,"), std::string::npos) << partial.output;
  // a rerun over a shard's folder with a map changed runs that map alone
  const std::string copy = d + "/maps";
  fs::copy(kMaps, copy);
  const auto first = runStride("bench corridor --maps " + copy + " --repeat 1 -q --items " + d + "/all");
  ASSERT_EQ(first.code, 0) << first.output;
  const std::string changed = copy + "/" + fs::path(*fs::directory_iterator(copy)).filename().string();
  std::ofstream(changed, std::ios::app) << "\n";
  const auto rerun = runStride("bench corridor --maps " + copy + " --repeat 1 --items " + d + "/all");
  ASSERT_EQ(rerun.code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find("bench corridor: 1 maps run, 23 taken from"), std::string::npos) << rerun.output;
  // folders of other options are refused, naming the file and the field
  ASSERT_EQ(runStride(bench + " --seed 2 --shard 1/3 --items " + d + "/seed2").code, 0);
  const auto mixed = runStride("bench merge " + d + "/shard1 " + d + "/seed2");
  EXPECT_EQ(mixed.code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("item-00000.json: key: items of another bench or other options"), std::string::npos)
      << mixed.output;
  EXPECT_EQ(runStride("bench merge " + d + "/nothing-here").code, 2);
  fs::remove_all(d);
}

/// The "all" row of a bench mpc table without its solve-time columns (they differ run to run).
std::string mpcAllRow(const std::string& output) {
  const size_t at = output.find("| swept | 2 | all |");
  if (at == std::string::npos) return "no all row in:\n" + output;
  std::stringstream ss(output.substr(at, output.find('\n', at) - at));
  std::string cell, row;
  for (int col = 0; std::getline(ss, cell, '|'); ++col) row += (col >= 14 && col <= 16 ? "" : cell) + "|";
  return row;
}

TEST(BenchMerge, MpcShardsInOneFolderMergeToTheSingleRunsTable) {
  const std::string d = freshDir("merge_mpc");
  const std::string bench = "bench mpc --maps " + kMaps + " --limit 4 --horizons 2 --moving 1 -q";
  const auto single = runStride(bench);
  ASSERT_EQ(single.code, 0) << single.output;
  for (const char* k : {"1/2", "2/2"}) ASSERT_EQ(runStride(bench + " --shard " + k + " --items " + d).code, 0);
  const auto merged = runStride("bench merge " + d);
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_EQ(mpcAllRow(merged.output), mpcAllRow(single.output));
  EXPECT_NE(merged.output.find("4 maps"), std::string::npos) << merged.output;
  // the run over the full folder runs nothing and prints the same table as the merge
  const auto again = runStride("bench mpc --maps " + kMaps + " --limit 4 --horizons 2 --moving 1 --items " + d);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("bench mpc: 0 maps run, 4 taken from"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find(merged.output), std::string::npos) << again.output;
  fs::remove_all(d);
}

}  // namespace
