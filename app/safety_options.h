#pragma once
// The MPC's safety options and its real-time solve budget, shared by `stride plan`, `run`, `bench mpc`,
// `bench push` and `bench digit`: one definition each.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>

#include "planner/mpc/sequential_mpc.h"

namespace stride::app {

struct SafetyArgs {
  bool discrete_moving_barriers = false;  ///< MovingBarriers::Discrete, the paper's (10)
  bool no_path_safety = false;            ///< MpcParams::path_safety off, the paper's program
  bool no_dcm_safety = false;             ///< MpcParams::dcm_safety off
  bool no_path_timing = false;            ///< SequentialMpcOptions::timing off
  bool no_parked_replan = false;          ///< ReplanOptions::on_parked off
  std::optional<double> capture_lookahead;  ///< s; unset: the program's own (the LIP's or Digit's)
  std::optional<double> swept_lookahead;    ///< s; unset: MpcParams::swept_lookahead
  std::optional<double> moving_lead;        ///< s; unset: the program's own
  std::optional<double> moving_margin;      ///< m; unset: the program's own (the LIP's or Digit's)
  double solve_budget_ms = 0;  ///< SolveOptions::max_time_ms
};

/// The options as JSON (what a bench's stored items depend on; bench/items.h).
inline nlohmann::json safetyKey(const SafetyArgs& a) {
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  return {{"discrete_moving_barriers", a.discrete_moving_barriers}, {"no_path_safety", a.no_path_safety},
          {"no_dcm_safety", a.no_dcm_safety}, {"no_path_timing", a.no_path_timing},
          {"no_parked_replan", a.no_parked_replan}, {"capture_lookahead", opt(a.capture_lookahead)},
          {"swept_lookahead", opt(a.swept_lookahead)}, {"moving_lead", opt(a.moving_lead)},
          {"moving_margin", opt(a.moving_margin)}, {"solve_budget_ms", a.solve_budget_ms}};
}

/// The options of safetyKey back (a merge of a bench's items, app/bench_merge.h).
inline SafetyArgs safetyArgsFromKey(const nlohmann::json& j) {
  auto opt = [&j](const char* name) {
    return j.at(name).is_null() ? std::optional<double>() : std::optional<double>(j.at(name).get<double>());
  };
  SafetyArgs a;
  a.discrete_moving_barriers = j.at("discrete_moving_barriers").get<bool>();
  a.no_path_safety = j.at("no_path_safety").get<bool>();
  a.no_dcm_safety = j.at("no_dcm_safety").get<bool>();
  a.no_path_timing = j.value("no_path_timing", false);
  a.no_parked_replan = j.value("no_parked_replan", false);
  a.capture_lookahead = opt("capture_lookahead"), a.swept_lookahead = opt("swept_lookahead");
  a.moving_lead = opt("moving_lead"), a.moving_margin = opt("moving_margin");
  a.solve_budget_ms = j.at("solve_budget_ms").get<double>();
  return a;
}

inline void addSafetyOptions(CLI::App& cmd, SafetyArgs& a) {
  cmd.add_flag("--discrete-moving-barriers", a.discrete_moving_barriers,
               "the paper's moving-obstacle barriers (10), at the step instants only, instead of the swept rows that "
               "hold over every whole step (docs/mpc.md)");
  cmd.add_flag("--no-path-safety", a.no_path_safety,
               "without the rows that keep every step's whole path inside the polytope, only its instants (the "
               "paper's program)");
  cmd.add_flag("--no-dcm-safety", a.no_dcm_safety,
               "without the rows that keep the DCM inside the polytope (the robot can then not always stop inside it)");
  cmd.add_flag("--no-path-timing", a.no_path_timing,
               "without the schedule along the corridor that makes the robot wait before a passage the moving "
               "obstacles will sweep (docs/mpc.md, the paper's sequential MPC)");
  cmd.add_flag("--no-parked-replan", a.no_parked_replan,
               "without the corridor re-plan when a moving obstacle comes to rest for good on the corridor ahead "
               "(docs/mpc.md, the paper's corridor planned once)");
  cmd.add_option("--capture-lookahead", a.capture_lookahead,
                 "s past the horizon that a stop at its end must stay clear of the moving obstacles (0: off) [LIP 1.4, "
                 "Digit 4.2]")
      ->check(CLI::Range(0.0, 60.0));
  cmd.add_option("--swept-lookahead", a.swept_lookahead,
                 "s of a moving obstacle's motion the separating lines are chosen to clear (0: the present only) [2]")
      ->check(CLI::Range(0.0, 60.0));
  cmd.add_option(
         "--moving-lead", a.moving_lead,
         "s of a moving obstacle's motion ahead of it that the barriers also keep the robot off (0: off) [LIP 0, "
         "Digit 0]")
      ->check(CLI::Range(0.0, 60.0));
  cmd.add_option(
         "--moving-margin", a.moving_margin,
         "m by which the moving-obstacle barriers grow the obstacles beyond the robot radius (the outcome checks "
         "the true radius) [LIP 0, Digit 0.2]")
      ->check(CLI::Range(0.0, 2.0));
  cmd.add_option("--solve-budget-ms", a.solve_budget_ms,
                 "wall-clock cap per MPC solve, ms, for real-time use; 0 (default): none, so that the outcome does not "
                 "depend on the machine's load (iteration bounds end every solve)")
      ->check(CLI::Range(0.0, 1e6));
}

inline void applySafetyOptions(const SafetyArgs& a, SequentialMpcOptions& o) {
  MpcParams& m = o.mpc;
  o.solve.max_time_ms = a.solve_budget_ms;
  if (a.discrete_moving_barriers) m.moving_barriers = MovingBarriers::Discrete;
  if (a.no_path_safety) m.path_safety = false;
  if (a.no_dcm_safety) m.dcm_safety = false;
  if (a.no_path_timing) o.timing.enabled = false;
  if (a.no_parked_replan) o.replan.on_parked = false;
  if (a.capture_lookahead) m.capture_lookahead = *a.capture_lookahead;
  if (a.swept_lookahead) m.swept_lookahead = *a.swept_lookahead;
  if (a.moving_lead) m.moving_lead = *a.moving_lead;
  if (a.moving_margin) o.moving_margin = *a.moving_margin;
}

}  // namespace stride::app
