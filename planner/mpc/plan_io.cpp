#include "planner/mpc/plan_io.h"

namespace stride {
namespace {

template <typename V>
nlohmann::ordered_json arr(const V& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

}  // namespace

nlohmann::ordered_json planToJson(const PlanResult& plan, const SequentialMpcOptions& o, const std::string& scene_name,
                                  const nlohmann::ordered_json& corridor) {
  nlohmann::ordered_json j;
  j["format"] = kPlanFormat;
  j["status"] = toString(plan.status);
  if (!plan.reason.empty()) j["reason"] = plan.reason;
  j["scene"] = scene_name;
  const MpcParams& m = o.mpc;
  j["params"] = {{"T", o.lip.T},
                 {"H", o.lip.H},
                 {"g", o.lip.g},
                 {"N", m.N},
                 {"solver", toString(o.solver)},
                 {"first_foot", toString(o.first_foot)},
                 {"reach_x", {m.reach_x_min, m.reach_x_max}},
                 {"reach_y_left", {m.reach_y_inner, m.reach_y_outer}},
                 {"reach_y_right", {-m.reach_y_outer, -m.reach_y_inner}},
                 {"delta_min", m.delta_min},
                 {"delta_max", m.delta_max},
                 {"utheta_max", m.utheta_max},
                 {"W1", arr(m.W1)},
                 {"W2", arr(m.W2)},
                 {"W3", arr(m.W3)},
                 {"gamma", m.gamma},
                 {"gamma_nu", m.gamma_nu},
                 {"recovery_gamma", m.recovery_gamma},
                 {"moving_inclusion_distance", m.moving_inclusion_distance},
                 {"continuous_safety_samples", m.continuous_safety_samples},
                 {"goal_tolerance", o.goal_tolerance}};
  j["corridor"] = corridor;
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const PlanStep& s : plan.steps) {
    steps.push_back({{"k", s.k},
                     {"t", s.t},
                     {"x", arr(s.x)},
                     {"u", arr(s.u)},
                     {"foot", arr(s.foot)},
                     {"side", toString(s.side)},
                     {"mpc_index", s.mpc_index},
                     {"solve_ms", s.solve_ms},
                     {"solver_status", toString(s.solver_status)},
                     {"recovery", toString(s.recovery)},
                     {"iterations", s.iterations}});
    nlohmann::ordered_json pred = nlohmann::ordered_json::array();
    for (const Vec2& p : s.predicted) pred.push_back({p.x(), p.y()});
    steps.back()["predicted"] = pred;
  }
  j["steps"] = steps;
  j["final_state"] = arr(plan.final_state);
  j["distance"] = plan.distance;
  if (!plan.replans.empty()) {  // online re-planning (replanning.h); "corridor" above is the first one
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
    for (const ReplanEvent& e : plan.replans) {
      nlohmann::ordered_json ej = {{"t", e.t}, {"from", {e.from.x(), e.from.y()}}, {"kind", toString(e.kind)}, {"cause", e.cause},
                 {"polytopes", e.polytopes}, {"ms", e.ms}};
      if (!e.reason.empty()) ej["reason"] = e.reason;
      events.push_back(ej);
    }
    j["replans"] = events;
  }
  return j;
}

}  // namespace stride
