#pragma once
// The construction trace of a corridor: every step of Algorithm 1 and of IRIS goes to an observer, so the GUI can
// step through it and the CLI can dump it (format sc-trace/1, docs/corridor-format.md).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/chebyshev.h"
#include "planner/geometry/ellipse.h"
#include "planner/geometry/hpolytope.h"

namespace stride {

/// Receives the steps of corridor construction. Every method has an empty default.
class CorridorObserver {
 public:
  virtual ~CorridorObserver() = default;
  /// The seed path Π, with y0 first and the goal last.
  virtual void seedPath(const std::vector<Vec2>& path) {}
  /// A seed for Generate_Polytopes: `why` names the line of Algorithm 1 that chose it.
  virtual void seedChosen(const Vec2& seed, const std::string& why) {}
  /// One IRIS alternation: the ellipse used for the hyperplanes, the polytope they bound (with the workspace),
  /// the polytope's MVIE (if computed) and whether the polytope kept the seed strictly inside.
  virtual void irisIteration(int iteration, const Ellipse& ellipse, const HPolytope& polytope,
                             const std::optional<Ellipse>& next, bool contains_seed) {}
  /// Generate_Polytopes returned polytope number `id` (numbered in generation order).
  virtual void polytopeGenerated(int id, const Vec2& seed, const HPolytope& polytope, const Ellipse& ellipse) {}
  /// Chebyshev_Center(H_id1, H_id2): the ball, or nullopt if the polytopes do not overlap enough.
  virtual void chebyshevCenter(int id1, int id2, const std::optional<ChebyshevBall>& ball) {}
  /// Poly_Line_Intersect: the segment from `from` towards `to` leaves polytope `id` at `point`.
  virtual void lineIntersect(int id, const Vec2& from, const Vec2& to, const Vec2& point) {}
  /// The corridor gained H_index = polytope `id`, entered through waypoint w_index (none for H_0).
  virtual void chainAppended(int index, int id, const std::optional<Vec2>& waypoint) {}
  /// Construction ended.
  virtual void finished(bool ok, const std::string& message) {}
};

/// Records every event as JSON, in order.
class TraceRecorder : public CorridorObserver {
 public:
  void seedPath(const std::vector<Vec2>& path) override;
  void seedChosen(const Vec2& seed, const std::string& why) override;
  void irisIteration(int iteration, const Ellipse& ellipse, const HPolytope& polytope,
                     const std::optional<Ellipse>& next, bool contains_seed) override;
  void polytopeGenerated(int id, const Vec2& seed, const HPolytope& polytope, const Ellipse& ellipse) override;
  void chebyshevCenter(int id1, int id2, const std::optional<ChebyshevBall>& ball) override;
  void lineIntersect(int id, const Vec2& from, const Vec2& to, const Vec2& point) override;
  void chainAppended(int index, int id, const std::optional<Vec2>& waypoint) override;
  void finished(bool ok, const std::string& message) override;

  const std::vector<nlohmann::ordered_json>& events() const { return events_; }
  /// {"format": "sc-trace/1", "scene": ..., "events": [...]}
  nlohmann::ordered_json document(const std::string& scene_name) const;

 private:
  std::vector<nlohmann::ordered_json> events_;
};

/// JSON helpers shared by the corridor and trace files.
nlohmann::ordered_json toJson(const Vec2& p);
nlohmann::ordered_json toJson(const HPolytope& h);  ///< {"P": [[px,py],...], "b": [...], "vertices": [...]}
nlohmann::ordered_json toJson(const Ellipse& e);    ///< {"C": [[c11,c12],[c21,c22]], "d": [x,y]}

}  // namespace stride
