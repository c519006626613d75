#include "app/bench_items.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"

namespace stride::app {
namespace {

std::optional<long> envNumber(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return std::nullopt;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end) throw InputError("", name, std::string("expected an integer, got \"") + v + "\"");
  return n;
}

}  // namespace

std::pair<int, int> shardOrEnvironment(const std::string& spec) {
  int k = 1, n = 1;
  if (!spec.empty()) {
    char tail = 0;
    if (std::sscanf(spec.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 || k > n)
      throw InputError("", "--shard", "expected K/N with 1 <= K <= N, got \"" + spec + "\"");
    return {k, n};
  }
  if (const auto id = envNumber("SLURM_ARRAY_TASK_ID")) {
    const auto count = envNumber("SLURM_ARRAY_TASK_COUNT");
    if (!count) throw InputError("", "SLURM_ARRAY_TASK_COUNT", "not set beside SLURM_ARRAY_TASK_ID");
    k = static_cast<int>(*id - envNumber("SLURM_ARRAY_TASK_MIN").value_or(0) + 1), n = static_cast<int>(*count);
  } else if (const auto index = envNumber("JOB_COMPLETION_INDEX")) {
    const auto count = envNumber("STRIDE_SHARD_COUNT");
    if (!count) throw InputError("", "STRIDE_SHARD_COUNT", "set it to the Job's completions beside JOB_COMPLETION_INDEX");
    k = static_cast<int>(*index + 1), n = static_cast<int>(*count);
  }
  if (n < 1 || k < 1 || k > n)
    throw InputError("", "--shard", "the environment gives shard " + std::to_string(k) + " of " + std::to_string(n));
  return {k, n};
}

BenchItems::BenchItems(const std::string& dir, nlohmann::json key) : dir_(dir), key_(std::move(key)) {
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) throw InputError(dir_, "--items", "cannot create the folder");
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.contains("key")) continue;  // not an item: left alone
    if (j["key"] != key_)
      throw InputError(e.path().string(), "key",
                       "the folder holds items of another bench or other options (" + j["key"].dump() + ")");
  }
}

std::string BenchItems::path(size_t i) const {
  char name[32];
  std::snprintf(name, sizeof name, "/item-%05zu.json", i);
  return dir_ + name;
}

std::optional<nlohmann::json> BenchItems::load(size_t i) const {
  if (dir_.empty()) return std::nullopt;
  std::ifstream in(path(i));
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || j.value("key", nlohmann::json()) != key_ || j.value("item", -1L) != static_cast<long>(i) ||
      !j.contains("result"))
    return std::nullopt;
  return j["result"];
}

void BenchItems::store(size_t i, const nlohmann::json& result) const {
  if (dir_.empty()) return;
  writeFileAtomic(path(i), nlohmann::json{{"key", key_}, {"item", i}, {"result", result}}.dump() + "\n");
}

}  // namespace stride::app
