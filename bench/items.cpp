#include "bench/items.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"

namespace stride::bench {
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
    if (!count)
      throw InputError("", "STRIDE_SHARD_COUNT", "set it to the Job's completions beside JOB_COMPLETION_INDEX");
    k = static_cast<int>(*index + 1), n = static_cast<int>(*count);
  }
  if (n < 1 || k < 1 || k > n)
    throw InputError("", "--shard", "the environment gives shard " + std::to_string(k) + " of " + std::to_string(n));
  return {k, n};
}

std::vector<size_t> pendingItems(const std::vector<std::optional<nlohmann::json>>& done, const std::string& spec) {
  const auto [k, n] = shardOrEnvironment(spec);
  std::vector<size_t> mine;
  for (size_t i = 0; i < done.size(); ++i)
    if (static_cast<int>(i % n) == k - 1 && !done[i]) mine.push_back(i);
  return mine;
}

namespace {

/// An item file's JSON, or discarded when it is not one (other files are left alone).
nlohmann::json readItemFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("key") || !j.contains("result") ||
      !j.value("item", nlohmann::json()).is_number_unsigned())
    return nlohmann::json(nlohmann::json::value_t::discarded);
  return j;
}

}  // namespace

BenchItems::BenchItems(const std::string& dir, nlohmann::json key) : dir_(dir), key_(std::move(key)) {
  if (!key_.contains("bench") || !key_.contains("items")) throw std::logic_error("BenchItems: key without bench/items");
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) throw InputError(dir_, "--items", "cannot create the folder");
  checkWritable(path(0));
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    if (e.path().extension() != ".json") continue;
    const nlohmann::json j = readItemFile(e.path());
    if (j.is_discarded()) continue;  // not an item: left alone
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

std::optional<nlohmann::json> BenchItems::load(size_t i, const nlohmann::json& id) const {
  if (dir_.empty()) return std::nullopt;
  const nlohmann::json j = readItemFile(path(i));
  if (j.is_discarded() || j["key"] != key_ || j["item"] != i || j.value("id", nlohmann::json()) != id)
    return std::nullopt;
  return j["result"];
}

void BenchItems::store(size_t i, const nlohmann::json& result, const nlohmann::json& id) const {
  if (dir_.empty()) return;
  nlohmann::json j = {{"key", key_}, {"item", i}, {"result", result}};
  if (!id.is_null()) j["id"] = id;
  writeFileAtomic(path(i), j.dump() + "\n");
}

size_t BenchItemSet::done() const {
  return static_cast<size_t>(
      std::count_if(results.begin(), results.end(), [](const auto& r) { return r.has_value(); }));
}

std::vector<size_t> BenchItemSet::missing() const {
  std::vector<size_t> m;
  for (size_t i = 0; i < results.size(); ++i)
    if (!results[i]) m.push_back(i);
  return m;
}

BenchItemSet readBenchItems(const std::vector<std::string>& dirs) {
  BenchItemSet set;
  set.key = nullptr;
  for (const std::string& dir : dirs) {
    if (!std::filesystem::is_directory(dir)) throw InputError(dir, "DIR", "not a folder");
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const nlohmann::json j = readItemFile(f);
      if (j.is_discarded()) continue;
      if (set.key.is_null()) {
        set.key = j["key"];
        const auto n = set.key.value("items", nlohmann::json());
        if (!set.key.contains("bench") || !n.is_number_unsigned())
          throw InputError(f.string(), "key", "no bench name or item count");
        set.results.resize(n.get<size_t>());
      } else if (j["key"] != set.key) {
        throw InputError(f.string(), "key", "items of another bench or other options than " + set.folders.front() +
                                                "'s (" + j["key"].dump() + ")");
      }
      const size_t i = j["item"].get<size_t>();
      if (i >= set.results.size())
        throw InputError(f.string(), "item", std::to_string(i) + " is beyond the bench's " +
                                                 std::to_string(set.results.size()) + " items");
      if (set.results[i] && *set.results[i] != j["result"])
        throw InputError(f.string(), "result", "item " + std::to_string(i) + " has another result in another folder");
      set.results[i] = j["result"];
      if (set.folders.empty() || set.folders.back() != dir) set.folders.push_back(dir);
    }
    if (set.folders.empty() || set.folders.back() != dir) throw InputError(dir, "DIR", "no bench items in the folder");
  }
  return set;
}

void reportItemsTaken(const std::string& bench, const std::string& noun, size_t run,
                      const std::vector<std::optional<nlohmann::json>>& done, const std::string& dir, bool quiet) {
  if (dir.empty() || quiet) return;
  const size_t n =
      static_cast<size_t>(std::count_if(done.begin(), done.end(), [](const auto& d) { return d.has_value(); }));
  std::fprintf(stderr, "%s: %zu %s run, %zu taken from %s\n", bench.c_str(), run, noun.c_str(), n - run, dir.c_str());
}

std::string contentHash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace stride::bench
