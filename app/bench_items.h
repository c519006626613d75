#pragma once
// Per-item results of a bench, one JSON file each (`--items DIR`), for runs that are split, stopped and resumed:
// each item is written atomically when it is done (DIR/item-NNNNN.json), and a run that finds an item's file with
// the same bench key (the options the results depend on) takes it instead of running the item again. A run over
// the same DIR with every item done runs nothing: it assembles the shards' results into the tables, JSON and PNG
// of a single run. The shard of an item (`--shard K/N`) is i % N == K - 1; without --shard it defaults from the
// array-job variables of Slurm (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of SLURM_ARRAY_TASK_COUNT) or of a
// Kubernetes indexed Job (JOB_COMPLETION_INDEX + 1 of STRIDE_SHARD_COUNT).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>

namespace stride::app {

/// (K, N) of `--shard K/N` (empty: from the environment as above, else (1, 1)); throws InputError when malformed.
std::pair<int, int> shardOrEnvironment(const std::string& spec);

class BenchItems {
 public:
  /// `dir` empty: nothing is stored or read. Else the folder is created; `key` holds what the items depend on.
  /// Throws InputError naming the folder when it cannot be created or holds items of a different key.
  BenchItems(const std::string& dir, nlohmann::json key);
  bool enabled() const { return !dir_.empty(); }
  /// The stored result of item i, if it was done with this key.
  std::optional<nlohmann::json> load(size_t i) const;
  /// Stores the result of item i (atomically: a killed run leaves the item done or not, never half-written).
  void store(size_t i, const nlohmann::json& result) const;

 private:
  std::string path(size_t i) const;
  std::string dir_;
  nlohmann::json key_;
};

}  // namespace stride::app
