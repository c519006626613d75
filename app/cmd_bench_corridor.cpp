// stride bench corridor --maps DIR [--csv out.csv] [--jobs N] [--shard K/N] [--repeat R]
// Per obstacle count: median and p90 corridor time (RRT* reported separately), polytope count, exact union area
// (CGAL), success count, and the exact validity of every corridor.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "app/commands.h"
#include "app/stats.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/corridor/pipeline.h"
#include "planner/exact/exact_checks.h"
#include "planner/scene/scene_io.h"

namespace stride::app {
namespace {

struct Row {
  std::string name;
  int obstacles = 0;
  bool ok = false;
  std::string reason;
  double seed_ms = 0, corridor_ms = 0;
  int polytopes = 0, iris_calls = 0;
  double union_area = 0, min_overlap = 0;
  bool exact_ok = false;
  std::string exact_problem;
};

Row runOne(const std::string& path, const CorridorPipelineOptions& opt, int repeat, bool exact) {
  Row r;
  Scene scene = loadScene(path);
  r.name = scene.name;
  r.obstacles = static_cast<int>(scene.static_obstacles.size());
  auto res = buildCorridorForScene(scene, opt);
  r.seed_ms = res.timing.seed_path_ms;
  r.ok = res.ok;
  r.reason = res.reason;
  if (!res.ok) return r;
  // Corridor time: the median of `repeat` runs of Algorithm 1 on the same seed path (sub-millisecond timings).
  std::vector<double> times{res.timing.corridor_ms};
  for (int k = 1; k < repeat; ++k) {
    auto t0 = std::chrono::steady_clock::now();
    auto again = polyFsGen(res.obstacles, res.seed_path.path, opt.corridor);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  r.corridor_ms = quantile(times, 0.5);
  const Corridor& c = res.corridor.corridor;
  r.polytopes = c.size();
  r.iris_calls = res.corridor.iris_calls;
  r.min_overlap = c.overlap_radius.empty() ? 0 : *std::min_element(c.overlap_radius.begin(), c.overlap_radius.end());
  if (exact) {
    std::vector<HPolytope> hs;
    for (const auto& p : c.polytopes) hs.push_back(p.polytope);
    r.union_area = exactUnionArea(hs);
    auto chk = checkCorridorExact(c, res.obstacles.polygons, scene.start);
    r.exact_ok = chk.ok();
    r.exact_problem = chk.first_problem;
  }
  return r;
}

}  // namespace

Runner addBenchCorridor(CLI::App& cmd) {
  struct Args {
    std::string maps, csv, shard;
    int jobs = 1, repeat = 5;
    unsigned seed = 1;
    bool quiet = false, no_exact = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("--maps", args->maps, "folder of sc-scene/1 maps")->required();
  cmd.add_option("--csv", args->csv, "per-map results (CSV)");
  cmd.add_option("--jobs", args->jobs, "worker threads (timings are per thread; use 1 for the reported numbers)");
  cmd.add_option("--shard", args->shard, "K/N: run only the K-th of N shares of the maps (K = 1..N)");
  cmd.add_option("--repeat", args->repeat, "corridor runs per map; the median is reported");
  cmd.add_option("--seed", args->seed, "RRT* seed");
  cmd.add_flag("--no-exact", args->no_exact, "skip the CGAL union area and exact validity checks");
  cmd.add_flag("-q,--quiet", args->quiet, "no progress line");
  return [args]() {
    std::vector<std::string> files;
    if (!std::filesystem::is_directory(args->maps)) throw InputError(args->maps, "--maps", "not a folder");
    for (const auto& e : std::filesystem::directory_iterator(args->maps))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (!args->shard.empty()) {
      int k = 0, n = 0;
      if (std::sscanf(args->shard.c_str(), "%d/%d", &k, &n) != 2 || n < 1 || k < 1 || k > n)
        throw InputError("", "--shard", "expected K/N with 1 <= K <= N, got \"" + args->shard + "\"");
      std::vector<std::string> mine;
      for (size_t i = 0; i < files.size(); ++i)
        if (static_cast<int>(i % n) == k - 1) mine.push_back(files[i]);
      files.swap(mine);
    }
    if (files.empty()) throw InputError(args->maps, "--maps", "no .json maps found");
    CorridorPipelineOptions opt;
    opt.seed_path.seed = args->seed;
    std::vector<Row> rows(files.size());
    std::atomic<size_t> next{0};
    Progress progress("bench corridor", files.size(), args->quiet);
    std::mutex err_mutex;
    std::exception_ptr first_error;
    auto worker = [&]() {
      for (size_t i; (i = next++) < files.size();) {
        try {
          rows[i] = runOne(files[i], opt, std::max(1, args->repeat), !args->no_exact);
        } catch (...) {
          std::lock_guard<std::mutex> lock(err_mutex);
          if (!first_error) first_error = std::current_exception();
        }
        progress.advance();
      }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < std::max(1, args->jobs); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    progress.finish();
    if (first_error) std::rethrow_exception(first_error);

    if (!args->csv.empty()) {
      std::string csv =
          "map,obstacles,ok,seed_path_ms,corridor_ms,polytopes,iris_calls,union_area_m2,min_overlap_radius_m,"
          "exact_valid,problem\n";
      for (const auto& r : rows) {
        char buf[512];
        std::snprintf(buf, sizeof buf, "%s,%d,%d,%.4f,%.4f,%d,%d,%.3f,%.4f,%d,\"%s\"\n", r.name.c_str(), r.obstacles,
                      r.ok, r.seed_ms, r.corridor_ms, r.polytopes, r.iris_calls, r.union_area, r.min_overlap,
                      r.exact_ok, (r.ok ? r.exact_problem : r.reason).c_str());
        csv += buf;
      }
      writeFileAtomic(args->csv, csv);
    }
    std::map<int, std::vector<const Row*>> by_count;
    for (const auto& r : rows) by_count[r.obstacles].push_back(&r);
    std::printf("| obstacles | maps | corridor ok | exactly valid | corridor ms median | p90 | p99 | seed path ms median "
                "| polytopes median | union area m^2 median | min overlap radius m (min) |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    auto line = [&](const std::string& label, const std::vector<const Row*>& rs) {
      std::vector<double> ct, st, pc, ua;
      int ok = 0, valid = 0;
      double min_ov = 1e9;
      for (const Row* r : rs) {
        st.push_back(r->seed_ms);
        if (!r->ok) continue;
        ++ok;
        valid += r->exact_ok;
        ct.push_back(r->corridor_ms);
        pc.push_back(r->polytopes);
        ua.push_back(r->union_area);
        min_ov = std::min(min_ov, r->min_overlap);
      }
      std::printf("| %s | %zu | %d | %s | %.3f | %.3f | %.3f | %.1f | %.0f | %.1f | %.3f |\n", label.c_str(), rs.size(),
                  ok, args->no_exact ? "-" : std::to_string(valid).c_str(), quantile(ct, 0.5), quantile(ct, 0.9),
                  quantile(ct, 0.99), quantile(st, 0.5), quantile(pc, 0.5), quantile(ua, 0.5), ct.empty() ? 0 : min_ov);
    };
    std::vector<const Row*> all;
    for (auto& [count, rs] : by_count) {
      line(std::to_string(count), rs);
      all.insert(all.end(), rs.begin(), rs.end());
    }
    line("all", all);
    for (const auto& r : rows)
      if (!r.ok || (!args->no_exact && !r.exact_ok))
        std::fprintf(stderr, "%s: %s\n", r.name.c_str(), (r.ok ? r.exact_problem : r.reason).c_str());
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
