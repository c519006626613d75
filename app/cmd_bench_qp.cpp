// stride bench qp [--problems 2000] [--seed 1] [--n 110] [--eq 80] [--in 90] [--active 15] [--redundant 3]
//                 [--sequence 100] [--drift 1e-3] [-o results.json]
// The dense QP solver (control/qp) on OSC-sized problems as in a 400 Hz control loop: sequences of `sequence`
// slowly drifting problems (control/qp/random_qp.h), each solved warm (hint: the previous solve's active set) and
// cold (no hint). Prints median / p90 / p99 / max solve time (us) and iteration counts of both.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <random>

#include "app/commands.h"
#include "app/shared_options.h"
#include "control/qp/active_set_qp.h"
#include "control/qp/random_qp.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/core/stats.h"

namespace stride::app {

Runner addBenchQp(CLI::App& cmd) {
  struct Args {
    int problems = 2000, n = 110, eq = 80, in = 90, active = 15, redundant = 3, sequence = 100;
    double drift = 1e-3;
    unsigned seed = 1;
    std::string out;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("--problems", args->problems, "QPs in all (each solved warm and cold)");
  addSeedOption(cmd, args->seed, "the random QPs");
  cmd.add_option("--n", args->n, "variables");
  cmd.add_option("--eq", args->eq, "equality rows (redundant ones included)");
  cmd.add_option("--in", args->in, "inequality rows");
  cmd.add_option("--active", args->active, "inequalities active at the optimum of each sequence's first QP");
  cmd.add_option("--redundant", args->redundant, "redundant equality rows");
  cmd.add_option("--sequence", args->sequence, "QPs per drifting sequence (a fresh random QP starts each)");
  cmd.add_option("--drift", args->drift, "relative random-walk step of every datum between consecutive QPs");
  cmd.add_option("-o,--out", args->out, "results JSON")->check(writableOutput());
  addQuietFlag(cmd, args->quiet, "no progress line");
  return [args]() {
    const Args& a = *args;
    if (a.problems < 1 || a.sequence < 1) throw InputError("", "--problems/--sequence", "must be >= 1");
    if (a.n < 1 || a.eq < 0 || a.in < 0 || a.active < 0 || a.redundant < 0 || a.drift < 0)
      throw InputError("", "--n/--eq/--in/--active/--redundant/--drift", "must be >= 0 (n >= 1)");
    if (a.eq - std::min(a.redundant, a.eq / 3) + std::min(a.active, a.in) > a.n)
      throw InputError("", "--eq/--active", "independent equalities + active inequalities must be <= n");
    control::qp::RandomQpSpec spec;
    spec.n = a.n, spec.n_eq = a.eq, spec.n_in = a.in, spec.active = a.active, spec.redundant = a.redundant;
    std::mt19937_64 rng(a.seed);
    control::qp::ActiveSetQpSolver solver;
    control::qp::QpSolution warm, cold, prev;
    struct Sample {
      std::vector<double> us, iters;
      int optimal = 0;
    } w, c;
    std::vector<double> active_sizes;
    double max_disagreement = 0;  // |x_warm - x_cold|_inf / max(1, |x_cold|_inf)
    using Clock = std::chrono::steady_clock;
    auto timed = [&](const control::qp::DenseQpProblem& p, control::qp::QpSolution& s, const std::vector<int>& hint,
                     Sample& out) {
      const auto t0 = Clock::now();
      solver.solve(p, s, hint);
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      out.us.push_back(us);
      out.iters.push_back(s.iterations);
      out.optimal += s.status == control::qp::QpStatus::Optimal;
    };
    Progress progress("bench qp", a.problems, a.quiet);
    control::qp::RandomQp qp;
    const std::vector<int> no_hint;
    for (int k = 0; k < a.problems; ++k) {
      if (k % a.sequence == 0) {
        qp = control::qp::randomQp(spec, rng);
        solver.solve(qp.problem, prev);  // the loop's first solve (and the workspace allocation), not timed
      } else {
        control::qp::drift(qp, a.drift, rng);
      }
      timed(qp.problem, warm, prev.active_set, w);
      timed(qp.problem, cold, no_hint, c);
      if (warm.status == control::qp::QpStatus::Optimal && cold.status == control::qp::QpStatus::Optimal)
        max_disagreement = std::max(max_disagreement, (warm.x - cold.x).lpNorm<Eigen::Infinity>() /
                                                          std::max(1.0, cold.x.lpNorm<Eigen::Infinity>()));
      active_sizes.push_back(static_cast<double>(cold.active_set.size()));
      prev = warm;
      progress.advance();
    }
    progress.finish();
    std::printf("dense QP: n %d, %d equality rows (%d redundant), %d inequality rows; %d QPs in sequences of %d, "
                "drift %g; active set median %.0f (max %.0f); max warm/cold disagreement %.2e\n",
                a.n, a.eq, a.redundant, a.in, a.problems, a.sequence, a.drift, quantile(active_sizes, 0.5),
                quantile(active_sizes, 1.0), max_disagreement);
    std::printf("| start | solves | optimal | us median | p90 | p99 | max | iterations median | p90 | max |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [name, s] : {std::pair<const char*, const Sample&>{"warm", w}, {"cold", c}}) {
      std::printf("| %s | %zu | %d | %.1f | %.1f | %.1f | %.1f | %.0f | %.0f | %.0f |\n", name, s.us.size(),
                  s.optimal, quantile(s.us, 0.5), quantile(s.us, 0.9), quantile(s.us, 0.99), quantile(s.us, 1.0),
                  quantile(s.iters, 0.5), quantile(s.iters, 0.9), quantile(s.iters, 1.0));
      rows.push_back({{"start", name},
                      {"solves", s.us.size()},
                      {"optimal", s.optimal},
                      {"us", {{"median", quantile(s.us, 0.5)},
                              {"p90", quantile(s.us, 0.9)},
                              {"p99", quantile(s.us, 0.99)},
                              {"max", quantile(s.us, 1.0)}}},
                      {"iterations", {{"median", quantile(s.iters, 0.5)},
                                      {"p90", quantile(s.iters, 0.9)},
                                      {"max", quantile(s.iters, 1.0)}}}});
    }
    if (!a.out.empty()) {
      nlohmann::json doc = {{"format", "stride-bench-qp/1"},
                            {"n", a.n},
                            {"equalities", a.eq},
                            {"redundant", a.redundant},
                            {"inequalities", a.in},
                            {"active", a.active},
                            {"problems", a.problems},
                            {"sequence", a.sequence},
                            {"drift", a.drift},
                            {"seed", a.seed},
                            {"active_set_median", quantile(active_sizes, 0.5)},
                            {"max_warm_cold_disagreement", max_disagreement},
                            {"results", rows}};
      writeFileAtomic(a.out, doc.dump(1) + "\n");
    }
    return static_cast<int>(w.optimal == static_cast<int>(w.us.size()) && c.optimal == static_cast<int>(c.us.size())
                                ? kOk
                                : kNoResult);
  };
}

}  // namespace stride::app
