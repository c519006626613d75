#include "planner/corridor/trace.h"

#include "planner/corridor/trace_io.h"

namespace stride {

using nlohmann::ordered_json;

ordered_json toJson(const Vec2& p) { return ordered_json::array({p.x(), p.y()}); }

ordered_json toJson(const HPolytope& h) {
  ordered_json P = ordered_json::array(), b = ordered_json::array(), v = ordered_json::array();
  for (int f = 0; f < h.faces(); ++f) {
    P.push_back(ordered_json::array({h.P(f, 0), h.P(f, 1)}));
    b.push_back(h.b(f));
  }
  for (const auto& p : vertices(h)) v.push_back(toJson(p));
  return {{"P", P}, {"b", b}, {"vertices", v}};
}

ordered_json toJson(const Ellipse& e) {
  return {{"C", ordered_json::array({ordered_json::array({e.C(0, 0), e.C(0, 1)}),
                                     ordered_json::array({e.C(1, 0), e.C(1, 1)})})},
          {"d", toJson(e.d)}};
}

void TraceRecorder::seedPath(const std::vector<Vec2>& path) {
  ordered_json pts = ordered_json::array();
  for (const auto& p : path) pts.push_back(toJson(p));
  events_.push_back({{"type", "seed_path"}, {"step", "Given: y0, seed path Pi, goal (Alg. 1 line 1)"}, {"path", pts}});
}

void TraceRecorder::seedChosen(const Vec2& seed, const std::string& why) {
  events_.push_back({{"type", "seed"}, {"step", why}, {"point", toJson(seed)}});
}

void TraceRecorder::irisIteration(int iteration, const Ellipse& ellipse, const HPolytope& polytope,
                                  const std::optional<Ellipse>& next, bool contains_seed) {
  ordered_json ev = {{"type", "iris_iteration"},
                     {"step", "Generate_Polytopes: IRIS alternation " + std::to_string(iteration)},
                     {"iteration", iteration},
                     {"ellipse", toJson(ellipse)},
                     {"polytope", toJson(polytope)},
                     {"contains_seed", contains_seed}};
  if (next) ev["mvie"] = toJson(*next);
  events_.push_back(ev);
}

void TraceRecorder::polytopeGenerated(int id, const Vec2& seed, const HPolytope& polytope, const Ellipse& ellipse) {
  events_.push_back({{"type", "polytope"},
                     {"step", "Generate_Polytopes returned polytope " + std::to_string(id)},
                     {"id", id},
                     {"seed", toJson(seed)},
                     {"polytope", toJson(polytope)},
                     {"ellipse", toJson(ellipse)}});
}

void TraceRecorder::chebyshevCenter(int id1, int id2, const std::optional<ChebyshevBall>& ball) {
  ordered_json ev = {{"type", "chebyshev"},
                     {"step", "Chebyshev_Center of polytopes " + std::to_string(id1) + " and " + std::to_string(id2)},
                     {"ids", ordered_json::array({id1, id2})}};
  if (ball) {
    ev["center"] = toJson(ball->center);
    ev["radius"] = ball->radius;
  } else {
    ev["center"] = nullptr;
  }
  events_.push_back(ev);
}

void TraceRecorder::lineIntersect(int id, const Vec2& from, const Vec2& to, const Vec2& point) {
  events_.push_back({{"type", "line_intersect"},
                     {"step", "Poly_Line_Intersect with polytope " + std::to_string(id) + " (Alg. 1 line 24)"},
                     {"id", id},
                     {"from", toJson(from)},
                     {"to", toJson(to)},
                     {"point", toJson(point)}});
}

void TraceRecorder::chainAppended(int index, int id, const std::optional<Vec2>& waypoint) {
  ordered_json ev = {{"type", "chain"},
                     {"step", "corridor gains H_" + std::to_string(index) + " (polytope " + std::to_string(id) + ")"},
                     {"index", index},
                     {"id", id}};
  ev["waypoint"] = waypoint ? toJson(*waypoint) : ordered_json(nullptr);
  events_.push_back(ev);
}

void TraceRecorder::finished(bool ok, const std::string& message) {
  events_.push_back({{"type", "finished"}, {"step", "return G (Alg. 1 line 17)"}, {"ok", ok}, {"message", message}});
}

ordered_json TraceRecorder::document(const std::string& scene_name) const {
  ordered_json ev = ordered_json::array();
  for (const auto& e : events_) ev.push_back(e);
  return {{"format", kTraceFormat}, {"scene", scene_name}, {"events", ev}};
}

}  // namespace stride
