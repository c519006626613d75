#pragma once
// Per-item results of a bench, one JSON file each (`--items DIR`), for runs that are split, stopped and resumed:
// each item is written atomically when it is done (DIR/item-NNNNN.json), and a run that finds an item's file with
// the same bench key (the options the results depend on) takes it instead of running the item again. A run over
// the same DIR with every item done runs nothing: it assembles the shards' results into the tables, JSON and PNG
// of a single run; `stride bench merge DIR...` does the same from the folders alone (app/bench_merge.h), and the
// Python module reads them (stride.read_bench_items). Generic: the item results are the benches' JSON. The shard
// of an item (`--shard K/N`) is i % N == K - 1; without --shard it defaults from the array-job variables of Slurm
// (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of SLURM_ARRAY_TASK_COUNT) or of a Kubernetes indexed Job
// (JOB_COMPLETION_INDEX + 1 of STRIDE_SHARD_COUNT).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace stride::bench {

/// (K, N) of `--shard K/N` (empty: from the environment as above, else (1, 1)); throws InputError when malformed.
std::pair<int, int> shardOrEnvironment(const std::string& spec);

/// The items this run does: those of shard `spec` (--shard K/N, or the environment's: shardOrEnvironment; item i in
/// shard i % N + 1) that `done` does not hold.
std::vector<size_t> pendingItems(const std::vector<std::optional<nlohmann::json>>& done, const std::string& spec);

class BenchItems {
 public:
  /// `dir` empty: nothing is stored or read. Else the folder is created. `key` holds what the items depend on and
  /// names the bench and the number of items: {"bench": "push", "items": 30, ...}; everything a merge needs to
  /// assemble the results (app/bench_merge.h) is in the key and the items. Throws InputError naming the folder when
  /// it cannot be created, or the file when it holds items of a different key.
  BenchItems(const std::string& dir, nlohmann::json key);
  bool enabled() const { return !dir_.empty(); }
  /// The stored result of item i, if it was done with this key and (when given) this id: what identifies the item
  /// beyond its index, e.g. the hash of a scene file, so that a changed file is run again.
  std::optional<nlohmann::json> load(size_t i, const nlohmann::json& id = nullptr) const;
  /// Stores the result of item i (atomically: a killed run leaves the item done or not, never half-written).
  void store(size_t i, const nlohmann::json& result, const nlohmann::json& id = nullptr) const;

 private:
  std::string path(size_t i) const;
  std::string dir_;
  nlohmann::json key_;
};

/// Every item of one bench read back from one or more --items folders (the shards of a run).
struct BenchItemSet {
  nlohmann::json key;                                 ///< the bench key the items share
  std::vector<std::optional<nlohmann::json>> results;  ///< key["items"] entries; empty where no folder holds it
  std::vector<std::string> folders;

  size_t done() const;
  /// The indices of the items no folder holds.
  std::vector<size_t> missing() const;
};

/// Reads the items of `dirs`. Throws InputError naming the folder or file: not a folder, no item, items of
/// different keys, an index beyond the key's item count, one index with two different results.
BenchItemSet readBenchItems(const std::vector<std::string>& dirs);

/// "BENCH: R NOUN run, T taken from DIR" on stderr (nothing when `dir` is empty or `quiet`): `run` items were run,
/// the other done ones were taken from the folder.
void reportItemsTaken(const std::string& bench, const std::string& noun, size_t run,
                      const std::vector<std::optional<nlohmann::json>>& done, const std::string& dir, bool quiet);

/// The FNV-1a 64-bit hash of `text` as 16 hex digits (an item id for a file's content).
std::string contentHash(const std::string& text);

}  // namespace stride::bench
