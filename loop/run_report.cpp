#include "loop/run_report.h"

#include "planner/mpc/plan_io.h"

namespace stride::loop {

long failedSolves(const CorridorRunResult& r) {
  long failed = 0;
  for (int v : r.recovery) failed += v == static_cast<int>(Recovery::Failed);
  return failed;
}

nlohmann::json runReport(const CorridorRunResult& r, const CorridorRunOptions& opt,
                         const std::string& scene_path, double wall) {
  nlohmann::json rep;
  rep["format"] = "sc-run-report/1";
  rep["scene"] = scene_path;
  rep["robot"] = "digit";
  rep["outcome"] = toString(r.outcome);
  rep["reason"] = r.reason;
  rep["simulated_time"] = r.time;
  rep["steps"] = r.steps;
  addRunMetrics(rep, r.metrics);
  nlohmann::ordered_json clearance;
  clearanceToJson(r.clearance, clearance);
  for (const auto& [key, value] : clearance.items()) rep[key] = value;
  rep["mpc_solves"] = r.recovery.size();
  rep["mpc_failed_solves"] = failedSolves(r);
  rep["safest_steps"] = r.safest_steps;
  rep["capture_steps"] = r.capture_steps;
  rep["step_timing"] = opt.step_timing.enabled;
  rep["moving_barriers"] = toString(opt.mpc.mpc.moving_barriers);
  rep["path_safety"] = opt.mpc.mpc.path_safety;
  rep["dcm_safety"] = opt.mpc.mpc.dcm_safety;
  rep["shortened_steps"] = r.shortened_steps;
  rep["stalls"] = r.stalls;
  rep["replans"] = nlohmann::json(replansToJson(r.replans));
  nlohmann::json pushes = nlohmann::json::array();
  for (const Push& p : r.pushes)
    pushes.push_back({{"t", p.t}, {"duration", p.duration}, {"force", {p.force.x(), p.force.y(), p.force.z()}}});
  rep["pushes"] = pushes;
  rep["real_time_factor"] = wall > 0 ? r.time / wall : 0;
  return rep;
}

}  // namespace stride::loop
