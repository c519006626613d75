#pragma once
// `stride bench merge DIR...`: the tables, JSON and PNG of a bench assembled from the --items folders of its shards
// (bench/items.h), with no scene or option given again: the items' key names the bench and holds its options.
// Each bench assembles its report with the same function after a run (from the items it ran and the ones it
// took) and in a merge, so a merge of the shards gives the single run's output, exactly.
#include <string>

#include "bench/items.h"

namespace stride::app {

/// Where an assembled bench writes (each empty: not written) and whether it prints its table.
struct BenchOutputs {
  std::string json;  ///< -o: the results JSON
  std::string png;   ///< --png: the bench's plot
  std::string csv;   ///< --csv: per-item rows (bench corridor)
  bool quiet = false;
};

/// The report of each bench from its items (the ones not done are left out, and the report says how many); each
/// returns the bench's exit code. They live beside the bench they assemble (app/cmd_bench_*.cpp).
int assembleBenchPush(const bench::BenchItemSet& items, const BenchOutputs& out);
int assembleBenchDigit(const bench::BenchItemSet& items, const BenchOutputs& out);
int assembleBenchMpc(const bench::BenchItemSet& items, const BenchOutputs& out);
int assembleBenchCorridor(const bench::BenchItemSet& items, const BenchOutputs& out);
int assembleBenchRender(const bench::BenchItemSet& items, const BenchOutputs& out);

}  // namespace stride::app
