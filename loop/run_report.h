#pragma once
// The reports of Digit runs: the JSON fields `stride walk` (sc-walk-report/1) and `stride run --robot digit`
// (sc-run-report/1) share, and the run report itself (also saved by the GUI's Digit run).
#include <nlohmann/json.hpp>

#include <string>

#include "control/sim/digit_simulation.h"
#include "loop/corridor_run.h"
#include "planner/core/stats.h"

namespace stride::loop {

inline nlohmann::json axesJson(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

inline nlohmann::json percentilesJson(const std::vector<double>& v) {
  return {{"p50", quantile(v, 0.5)}, {"p90", quantile(v, 0.9)}, {"p99", quantile(v, 0.99)},
          {"max", quantile(v, 1.0)}, {"count", v.size()}};
}

/// Tracking error (m, overall and per axis), torque saturation, QP and MPC solve times of a Digit run.
inline void addRunMetrics(nlohmann::json& rep, const control::DigitRunMetrics& m) {
  rep["max_tracking_error"] = m.max_error;
  rep["rms_tracking_error"] = m.rmsError();
  rep["max_tracking_error_axis"] = axesJson(m.max_error_axis);
  rep["rms_tracking_error_axis"] = axesJson(m.rmsErrorAxis());
  rep["max_tracking_error_startup"] = m.max_error_startup;
  rep["max_tracking_error_after_first_step"] = m.max_error_after_first_step;
  rep["rms_tracking_error_after_first_step"] = m.rmsErrorAfterFirstStep();
  rep["torque_saturation_ticks"] = m.saturated_ticks;
  rep["qp_failures"] = m.qp_failures;
  rep["qp_solve_us"] = percentilesJson(m.qp_us);
  rep["mpc_solve_ms"] = percentilesJson(m.mpc_ms);
}

/// MPC solves that failed with their Remark 3 recovery (answered with a fallback step).
long failedSolves(const CorridorRunResult& r);

/// The run report (sc-run-report/1, docs/control.md) of the run of `scene_path` with `options`, without its plots;
/// `wall`: s of wall clock the simulation took (the real-time factor).
nlohmann::json runReport(const CorridorRunResult& r, const CorridorRunOptions& options,
                         const std::string& scene_path, double wall);

}  // namespace stride::loop
