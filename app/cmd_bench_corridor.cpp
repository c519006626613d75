// stride bench corridor --maps DIR [--methods iris,liu] [--png fig4.png] [--csv out.csv] [--jobs N] [--shard K/N]
//                       [--repeat R]
// Per obstacle count: median and p90 corridor time (RRT* reported separately), polytope count, exact union area
// (CGAL), success count, and the exact validity of every corridor. With --methods iris,liu also the comparison of
// the paper's Fig. 4 with the corridor of Liu et al. 2017 on the same seed paths (planner/corridor/liu_corridor.h):
// Liu's union area as % of ours, runtimes of both, and how far Liu's polytopes reach into the true inflated
// obstacles; --png draws it as a bar chart like Fig. 4 (PLplot).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "bench/corridor_row.h"
#include "bench/items.h"
#include "app/bench_merge.h"
#include "app/cli_common.h"
#include "app/commands.h"
#include "app/fig4_chart.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/core/stats.h"
#include "planner/corridor/liu_corridor.h"
#include "planner/corridor/pipeline.h"

namespace stride::app {
namespace {

using Row = bench::CorridorRow;

struct Args {
  std::string maps, csv, shard, methods = "iris", png, items;
  double liu_bbox = LiuOptions{}.local_bbox.x();
  bool liu_boundary_only = false;
  int jobs = 1, repeat = 5;
  unsigned seed = 1;
  std::string seed_path;  // addSeedPathOption sets the default
  bool quiet = false, no_exact = false, keep_thin = false;
};

struct Methods {
  bool iris = false, liu = false;
};

/// --methods: a comma-separated list of iris and liu.
Methods parseMethods(const std::string& list) {
  Methods m;
  std::string name;
  for (size_t i = 0; i <= list.size(); ++i) {
    if (i < list.size() && list[i] != ',') {
      name += list[i];
      continue;
    }
    if (name == "iris") m.iris = true;
    else if (name == "liu") m.liu = true;
    else throw InputError("", "--methods", "unknown method \"" + name + "\" (expected iris, liu)");
    name.clear();
  }
  return m;
}

/// What the stored maps depend on (bench/items.h): every option of the bench but --jobs, --shard and outputs.
nlohmann::json benchKey(const Args& a, size_t maps) {
  return {{"bench", "corridor"}, {"items", maps}, {"seed", a.seed}, {"seed_path", a.seed_path},
          {"methods", a.methods}, {"liu_bbox", a.liu_bbox}, {"liu_boundary_only", a.liu_boundary_only},
          {"no_exact", a.no_exact}, {"keep_thin", a.keep_thin}, {"repeat", a.repeat}};
}

/// bench::measureCorridor on the maps `todo` of `files`, a.jobs worker threads, each row stored in `items` and `done` when done;
/// the first exception of any is rethrown after all finished.
void runAll(const std::vector<std::string>& files, const std::vector<size_t>& todo, const Args& a, const Methods& m,
            const bench::BenchItems& items, const std::vector<std::string>& ids,
            std::vector<std::optional<nlohmann::json>>& done) {
  LiuOptions lopt;
  lopt.local_bbox = Vec2(a.liu_bbox, a.liu_bbox);
  lopt.cloud_interior = !a.liu_boundary_only;
  CorridorPipelineOptions opt;
  opt.seed_path.seed = a.seed;
  opt.seed_path.method = parseSeedPathOption(a.seed_path);
  opt.corridor.widen_thin_overlaps = !a.keep_thin;
  std::atomic<size_t> next{0};
  Progress progress("bench corridor", todo.size(), a.quiet);
  std::mutex err_mutex;
  std::exception_ptr first_error;
  auto worker = [&]() {
    for (size_t j; (j = next++) < todo.size();) {
      const size_t i = todo[j];
      try {
        const nlohmann::json row = bench::measureCorridor(files[i], opt, a.repeat, !a.no_exact, m.iris,
                                                          m.liu ? &lopt : nullptr);
        items.store(i, row, ids[i]);
        done[i] = row;
      } catch (...) {
        std::lock_guard<std::mutex> lock(err_mutex);
        if (!first_error) first_error = std::current_exception();
      }
      progress.advance();
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, a.jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.finish();
  if (first_error) std::rethrow_exception(first_error);
}

/// --csv: one line per map.
void writeCsv(const std::string& path, const std::vector<Row>& rows, bool liu) {
    std::string csv =
        "map,obstacles,ok,seed_path_ms,corridor_ms,polytopes,iris_calls,union_area_m2,min_overlap_radius_m,"
        "thin_overlaps,exact_valid,seed_iterations,seed_length_m,problem";
    if (liu)
      csv += ",liu_ok,liu_ms,liu_cloud_ms,liu_cloud_points,liu_polytopes,liu_union_area_m2,liu_min_overlap_radius_m,"
             "liu_leak_pairs,liu_leak_depth_m,liu_leak_area_m2,liu_problem";
    csv += "\n";
    for (const auto& r : rows) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "%s,%d,%d,%.4f,%.4f,%d,%d,%.3f,%.4f,%d,%d,%d,%.3f,\"%s\"", r.name.c_str(),
                    r.obstacles, r.ok, r.seed_ms, r.corridor_ms, r.polytopes, r.iris_calls, r.union_area,
                    r.min_overlap, r.thin_overlaps, r.exact_ok, r.seed_iterations, r.seed_length,
                    (r.ok ? r.exact_problem : r.reason).c_str());
      csv += buf;
      if (liu) {
        std::snprintf(buf, sizeof buf, ",%d,%.4f,%.4f,%d,%d,%.3f,%.4f,%d,%.5f,%.6f,\"%s\"", r.liu_ok, r.liu_ms,
                      r.liu_cloud_ms, r.liu_cloud_points, r.liu_polytopes, r.liu_union_area, r.liu_min_overlap,
                      r.liu_leak_pairs, r.liu_leak_depth, r.liu_leak_area,
                      (r.liu_run ? r.liu_reason : r.reason).c_str());
        csv += buf;
      }
      csv += "\n";
    }
    writeFileAtomic(path, csv);
}

/// One line of the Algorithm 1 table: the maps `rs` (of one obstacle count, or all).
void printIrisLine(const std::string& label, const std::vector<const Row*>& rs, bool no_exact) {
    std::vector<double> ct, st, pc, ua;
    int ok = 0, valid = 0, thin = 0;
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
      thin += r->thin_overlaps > 0;
    }
    std::printf("| %s | %zu | %d | %s | %.3f | %.3f | %.3f | %.1f | %.0f | %.1f | %.3f | %d |\n", label.c_str(),
                rs.size(), ok, no_exact ? "-" : std::to_string(valid).c_str(), quantile(ct, 0.5),
                quantile(ct, 0.9), quantile(ct, 0.99), quantile(st, 0.5), quantile(pc, 0.5), quantile(ua, 0.5),
                ct.empty() ? 0 : min_ov, thin);
}

/// One line of the Fig. 4 table (Liu et al. against Algorithm 1 on the same seed paths): the maps `rs`.
Fig4Group printLiuLine(const std::string& label, const std::vector<const Row*>& rs, bool iris, bool no_exact) {
    std::vector<double> pct, it, lt, cl, ip, lp, depth, pairs;
    int seeds = 0, ok = 0, lok = 0, leak_maps = 0;
    double leak_area = 0;
    for (const Row* r : rs) {
      seeds += r->seed_found;
      if (r->ok) ++ok, it.push_back(r->corridor_ms), ip.push_back(r->polytopes);
      if (!r->liu_ok) continue;
      ++lok;
      lt.push_back(r->liu_ms);
      cl.push_back(r->liu_cloud_ms);
      lp.push_back(r->liu_polytopes);
      if (r->ok && !no_exact && r->union_area > 0) pct.push_back(100.0 * r->liu_union_area / r->union_area);
      if (r->liu_leak_pairs > 0) {
        ++leak_maps;
        depth.push_back(r->liu_leak_depth);
        pairs.insert(pairs.end(), r->liu_pair_depths.begin(), r->liu_pair_depths.end());
        leak_area = std::max(leak_area, r->liu_leak_area);
      }
    }
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return v.empty() ? 0.0 : s / v.size();
    };
    auto num = [&](double v, const char* fmt, bool have) {
      char b[32];
      if (!have) return std::string("-");
      std::snprintf(b, sizeof b, fmt, v);
      return std::string(b);
    };
    const bool ex = !no_exact;
    std::printf(
        "| %s | %zu | %d | %s | %d | %s | %s | %s | %s | %.3f | %.3f | %.3f | %s / %.0f | %s | %s | %s | %s | %s |\n",
        label.c_str(), rs.size(), seeds, iris ? std::to_string(ok).c_str() : "-", lok,
        num(mean(pct), "%.1f", ex && iris).c_str(), num(quantile(pct, 0.5), "%.1f", ex && iris).c_str(),
        num(mean(it), "%.3f", iris).c_str(), num(quantile(it, 0.5), "%.3f", iris).c_str(), mean(lt), quantile(lt, 0.5),
        mean(cl), num(quantile(ip, 0.5), "%.0f", iris).c_str(), quantile(lp, 0.5),
        ex ? (std::to_string(leak_maps) + " / " + std::to_string(lok)).c_str() : "-",
        num(quantile(depth, 0.5), "%.3f", ex).c_str(),
        num(depth.empty() ? 0 : *std::max_element(depth.begin(), depth.end()), "%.3f", ex).c_str(),
        num(quantile(pairs, 0.5), "%.3f", ex).c_str(), num(leak_area, "%.4f", ex).c_str());
    return Fig4Group{label, mean(pct), mean(it), mean(lt)};
}

/// The Markdown tables on stdout (Algorithm 1; with liu the Fig. 4 comparison), the failures on stderr and the
/// Fig. 4 chart (--png).
void report(const std::vector<Row>& rows, bool no_exact, const std::string& png, const Methods& m) {
  std::map<int, std::vector<const Row*>> by_count;
  for (const auto& r : rows) by_count[r.obstacles].push_back(&r);
  std::vector<const Row*> all;
  for (auto& [count, rs] : by_count) all.insert(all.end(), rs.begin(), rs.end());
  if (m.iris) {
    std::printf(
        "| obstacles | maps | corridor ok | exactly valid | corridor ms median | p90 | p99 | seed path ms median "
        "| polytopes median | union area m^2 median | min overlap radius m (min) | maps with a thin "
        "overlap |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (auto& [count, rs] : by_count) printIrisLine(std::to_string(count), rs, no_exact);
    printIrisLine("all", all, no_exact);
    for (const auto& r : rows)
      if (!r.ok || (!no_exact && !r.exact_ok))
        std::fprintf(stderr, "%s: %s\n", r.name.c_str(), (r.ok ? r.exact_problem : r.reason).c_str());
  }
  if (!m.liu) return;
  // Fig. 4: Liu et al. vs Algorithm 1 on the same seed paths. Area ratio per map (both ok), then mean/median.
  if (m.iris) std::printf("\n");
  std::printf("| obstacles | maps | seed path | ours ok | Liu ok | Liu area %% of ours mean | median | ours ms mean "
              "| median | Liu ms mean | median | Liu cloud ms mean | polytopes median ours / Liu | maps with leak "
              "| leak depth m median | max | pair depth median | leak overlap m^2 max |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<Fig4Group> groups;
  for (auto& [count, rs] : by_count) groups.push_back(printLiuLine(std::to_string(count), rs, m.iris, no_exact));
  printLiuLine("all", all, m.iris, no_exact);
  for (const auto& r : rows)
    if (r.seed_found && !r.liu_ok) std::fprintf(stderr, "%s: Liu et al.: %s\n", r.name.c_str(), r.liu_reason.c_str());
  if (!png.empty()) writeFig4Png(png, groups);
}

}  // namespace

int assembleBenchCorridor(const bench::BenchItemSet& set, const BenchOutputs& outputs) {
  const Methods m = parseMethods(set.key["methods"].get<std::string>());
  const bool no_exact = set.key["no_exact"].get<bool>();
  if (!outputs.png.empty() && !(m.iris && m.liu && !no_exact))
    throw InputError(set.folders.front(), "--png", "the Fig. 4 chart needs --methods iris,liu with the exact areas");
  std::vector<Row> rows;
  for (const auto& item : set.results)
    if (item) rows.push_back(item->get<Row>());
  if (!outputs.csv.empty()) writeCsv(outputs.csv, rows, m.liu);
  report(rows, no_exact, outputs.png, m);  // the tables are the bench's output: printed also with --quiet
  if (rows.size() < set.results.size())
    std::fprintf(stderr, "bench corridor: %zu of %zu maps (the others: shards not done yet)\n", rows.size(),
                 set.results.size());
  return static_cast<int>(kOk);
}

Runner addBenchCorridor(CLI::App& cmd) {
  auto args = std::make_shared<Args>();
  cmd.add_option("--maps", args->maps, "folder of sc-scene/1 maps")->required();
  cmd.add_option("--csv", args->csv, "per-map results (CSV)")->check(writableOutput());
  addJobsOption(cmd, args->jobs, "maps built in parallel (timings are per thread; use 1 for the reported numbers)");
  addShardOption(cmd, args->shard);
  addItemsOption(cmd, args->items, "map");
  cmd.add_option("--repeat", args->repeat, "corridor runs per map; the median is reported");
  addSeedOption(cmd, args->seed);
  addSeedPathOption(cmd, args->seed_path);
  cmd.add_option("--methods", args->methods, "comma-separated corridor methods: iris (Algorithm 1), liu (Liu et al. "
                 "2017); both run on the same seed paths");
  cmd.add_option("--png", args->png, "with --methods iris,liu: bar chart like the paper's Fig. 4 (PNG)")
      ->check(writableOutput());
  cmd.add_option("--liu-bbox", args->liu_bbox, "Liu et al.: local box margin (m) beyond the segment's ends and sides");
  cmd.add_flag("--liu-boundary-only", args->liu_boundary_only,
               "Liu et al.: sample only the obstacle outlines into the cloud (default: outlines and interior grid)");
  cmd.add_flag("--no-exact", args->no_exact, "skip the CGAL union area and exact validity checks");
  cmd.add_flag("--keep-thin-overlaps", args->keep_thin,
               "Algorithm 1 as the paper has it: no extra region where an overlap is thinner than the minimum radius");
  addQuietFlag(cmd, args->quiet, "no progress line");
  return [args]() {
    const std::vector<std::string> files = jsonFilesIn(args->maps, "--maps");
    const Methods m = parseMethods(args->methods);
    if (!args->png.empty() && !(m.iris && m.liu))
      throw InputError("", "--png", "the Fig. 4 chart needs --methods iris,liu");
    if (!args->png.empty() && args->no_exact) throw InputError("", "--png", "the chart needs the exact union areas");
    const nlohmann::json key = benchKey(*args, files.size());
    const bench::BenchItems items(args->items, key);
    std::vector<std::optional<nlohmann::json>> done(files.size());
    std::vector<std::string> ids(files.size());
    for (size_t i = 0; i < files.size(); ++i) done[i] = items.load(i, ids[i] = bench::contentHash(readFile(files[i])));
    const std::vector<size_t> todo = bench::pendingItems(done, args->shard);
    if (todo.empty() && !items.enabled()) throw InputError(args->maps, "--shard", "no maps in this shard");
    runAll(files, todo, *args, m, items, ids, done);
    bench::reportItemsTaken("bench corridor", "maps", todo.size(), done, args->items, args->quiet);
    return assembleBenchCorridor(bench::BenchItemSet{key, std::move(done), {args->items}},
                                 BenchOutputs{"", args->png, args->csv, false});
  };
}

}  // namespace stride::app
