#include "planner/mpc/plan_io.h"

#include <cmath>
#include <stdexcept>

#include "planner/core/atomic_file.h"
#include "planner/scene/json_reader.h"

namespace stride {
namespace {

template <typename V>
nlohmann::ordered_json arr(const V& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

/// A fixed-size vector of finite numbers.
template <int Rows>
Eigen::Matrix<double, Rows, 1> vec(const JsonField& f) {
  if (f.arraySize() != Rows) f.fail("expected " + std::to_string(Rows) + " numbers");
  Eigen::Matrix<double, Rows, 1> v;
  for (int i = 0; i < Rows; ++i) v(i) = f[i].number();
  return v;
}

/// The enum value whose toString() is the field's string.
template <typename E>
E enumValue(const JsonField& f, std::initializer_list<E> values) {
  const std::string s = f.string();
  std::string names;
  for (E e : values) {
    if (s == toString(e)) return e;
    names += std::string(names.empty() ? "" : ", ") + toString(e);
  }
  f.fail("'" + s + "' is not one of " + names);
}

/// Runs a validate() that throws std::invalid_argument and reports its message at `f`.
template <typename F>
void validated(const JsonField& f, F&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    f.fail(e.what());
  }
}

/// One kind of clearance as "min_<kind>_clearance" (m, null without obstacles of the kind) and
/// "min_<kind>_clearance_at": {"t", "obstacle"}.
void clearanceToJson(const Clearance& c, const std::string& kind, nlohmann::ordered_json& j) {
  const std::string key = "min_" + kind + "_clearance";
  if (c.obstacle < 0) {
    j[key] = nullptr;
    return;
  }
  j[key] = c.value;
  j[key + "_at"] = {{"t", c.t}, {"obstacle", c.obstacle}};
}

Clearance parseClearance(const JsonField& root, const std::string& kind) {
  const std::string key = "min_" + kind + "_clearance";
  Clearance c;
  if (!root.has(key) || root[key].value().is_null()) return c;  // optional: older files had none
  c.value = root[key].number();
  c.t = root[key + "_at"]["t"].number();
  c.obstacle = root[key + "_at"]["obstacle"].integer(0, 1000000000);
  return c;
}

}  // namespace

void clearanceToJson(const PathClearance& c, nlohmann::ordered_json& j) {
  clearanceToJson(c.statics, "static", j);
  clearanceToJson(c.moving, "moving", j);
}

PathClearance parseClearance(const JsonField& root) {
  return {parseClearance(root, "static"), parseClearance(root, "moving")};
}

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
                 {"moving_barriers", toString(m.moving_barriers)},
                 {"input_weights_in_heading_frame", m.input_weights_in_heading_frame},
                 {"path_safety", m.path_safety},
                 {"dcm_safety", m.dcm_safety},
                 {"dcm_gamma", m.dcm_gamma},
                 {"dcm_margin", m.dcm_margin},
                 {"capture_lookahead", m.capture_lookahead},
                 {"swept_lookahead", m.swept_lookahead},
                 {"moving_lead", m.moving_lead},
                 {"desired_speed", m.desired_speed},
                 {"desired_speed_taper", m.desired_speed_taper},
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
  clearanceToJson(plan.clearance, j);
  // online re-planning (replanning.h); "corridor" above is the first one
  if (!plan.replans.empty()) j["replans"] = replansToJson(plan.replans);
  return j;
}

nlohmann::ordered_json replansToJson(const std::vector<ReplanEvent>& replans) {
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const ReplanEvent& e : replans) {
    nlohmann::ordered_json ej = {{"t", e.t}, {"from", {e.from.x(), e.from.y()}}, {"kind", toString(e.kind)},
                                 {"cause", e.cause}, {"polytopes", e.polytopes}, {"ms", e.ms}};
    if (!e.reason.empty()) ej["reason"] = e.reason;
    events.push_back(ej);
  }
  return events;
}

PlanFile parsePlan(const std::string& text, const std::string& file) {
  nlohmann::json j = JsonField::parse(text, file);
  JsonField root(j, file, "");
  root.requireFormat(kPlanFormat);
  PlanFile out;
  out.scene = root["scene"].string();
  SequentialMpcOptions& o = out.options;
  MpcParams& m = o.mpc;
  JsonField p = root["params"];
  o.lip.T = p["T"].number(), o.lip.H = p["H"].number(), o.lip.g = p["g"].number();
  validated(p, [&] { validate(o.lip); });
  m.N = p["N"].integer(1, 100);
  o.solver = enumValue(p["solver"], {SolverKind::Fast, SolverKind::Ipopt});
  o.first_foot = enumValue(p["first_foot"], {Foot::Left, Foot::Right});
  const Vec2 rx = p["reach_x"].point(), ry = p["reach_y_left"].point();
  m.reach_x_min = rx.x(), m.reach_x_max = rx.y(), m.reach_y_inner = ry.x(), m.reach_y_outer = ry.y();
  m.delta_min = p["delta_min"].number(), m.delta_max = p["delta_max"].number();
  m.utheta_max = p["utheta_max"].number();
  m.W1 = vec<5>(p["W1"]), m.W2 = vec<5>(p["W2"]), m.W3 = vec<3>(p["W3"]);
  m.gamma = p["gamma"].number(), m.gamma_nu = p["gamma_nu"].number();
  m.recovery_gamma = p["recovery_gamma"].number();
  m.moving_inclusion_distance = p["moving_inclusion_distance"].number();
  // Optional: plan files written before the field existed used the paper's (10).
  m.moving_barriers = p.has("moving_barriers")
                          ? enumValue(p["moving_barriers"], {MovingBarriers::Swept, MovingBarriers::Discrete})
                          : MovingBarriers::Discrete;
  // Optional: plan files written before the field existed used the world frame.
  m.input_weights_in_heading_frame =
      p.has("input_weights_in_heading_frame") && p["input_weights_in_heading_frame"].boolean();
  m.path_safety = p.has("path_safety") && p["path_safety"].boolean();  // optional: older files had none
  m.dcm_safety = p.has("dcm_safety") && p["dcm_safety"].boolean();
  if (p.has("dcm_gamma")) m.dcm_gamma = p["dcm_gamma"].number();
  if (p.has("dcm_margin")) m.dcm_margin = p["dcm_margin"].number();
  // Optional: absent, the defaults.
  if (p.has("capture_lookahead")) m.capture_lookahead = p["capture_lookahead"].number();
  if (p.has("swept_lookahead")) m.swept_lookahead = p["swept_lookahead"].number();
  if (p.has("moving_lead")) m.moving_lead = p["moving_lead"].number();
  if (p.has("desired_speed")) m.desired_speed = p["desired_speed"].number();
  if (p.has("desired_speed_taper")) m.desired_speed_taper = p["desired_speed_taper"].number();
  validated(p, [&] { validate(m); });
  o.goal_tolerance = p["goal_tolerance"].number();
  if (!(o.goal_tolerance >= 0)) p["goal_tolerance"].fail("must be >= 0");

  out.corridor = parseCorridor(root["corridor"]);
  PlanResult& plan = out.plan;
  plan.status = enumValue(root["status"], {PlanStatus::Reached, PlanStatus::Collided, PlanStatus::Stuck,
                                           PlanStatus::Infeasible});
  if (root.has("reason")) plan.reason = root["reason"].string();
  JsonField steps = root["steps"];
  const int polytopes = static_cast<int>(out.corridor.size());
  for (size_t i = 0, n = steps.arraySize(); i < n; ++i) {
    JsonField sj = steps[i];
    PlanStep s;
    s.k = sj["k"].integer(0, 100000000);
    if (i > 0 && s.k != plan.steps.back().k + 1)
      sj["k"].fail("steps must be numbered consecutively (previous k = " + std::to_string(plan.steps.back().k) + ")");
    s.t = sj["t"].number();
    s.x = vec<5>(sj["x"]), s.u = vec<3>(sj["u"]), s.foot = vec<3>(sj["foot"]);
    s.side = enumValue(sj["side"], {Foot::Left, Foot::Right});
    s.mpc_index = sj["mpc_index"].integer(0, std::max(0, polytopes - 1));
    s.solve_ms = sj["solve_ms"].number();
    s.solver_status = enumValue(sj["solver_status"], {SolveStatus::Optimal, SolveStatus::Infeasible,
                                                      SolveStatus::IterationLimit, SolveStatus::TimeLimit,
                                                      SolveStatus::Failed});
    s.recovery = enumValue(sj["recovery"], {Recovery::None, Recovery::RaisedGamma, Recovery::RaisedGammaNoDeltaMin,
                                            Recovery::LooserTravelBound, Recovery::FirstStepOnly,
                                            Recovery::PreviousPlan, Recovery::EscapeStep, Recovery::Failed});
    s.iterations = sj["iterations"].integer(0, 1000000000);
    JsonField pred = sj["predicted"];
    for (size_t q = 0, nq = pred.arraySize(); q < nq; ++q) s.predicted.push_back(pred[q].point());
    plan.steps.push_back(std::move(s));
  }
  plan.final_state = vec<5>(root["final_state"]);
  plan.distance = root["distance"].number();
  plan.clearance = parseClearance(root);
  if (root.has("replans")) {
    JsonField ev = root["replans"];
    for (size_t i = 0, n = ev.arraySize(); i < n; ++i) {
      ReplanEvent e;
      e.t = ev[i]["t"].number();
      e.from = ev[i]["from"].point();
      e.kind = enumValue(ev[i]["kind"], {ReplanKind::Rewired, ReplanKind::Rebuilt, ReplanKind::Failed});
      e.cause = ev[i]["cause"].string();
      if (ev[i].has("reason")) e.reason = ev[i]["reason"].string();
      e.polytopes = ev[i]["polytopes"].integer(0, 1000000);
      e.ms = ev[i]["ms"].number();
      plan.replans.push_back(std::move(e));
    }
  }
  plan.final_corridor = out.corridor;
  return out;
}

PlanFile loadPlan(const std::string& path) { return parsePlan(readFile(path), path); }

}  // namespace stride
