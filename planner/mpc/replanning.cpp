#include "planner/mpc/replanning.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "planner/corridor/rewire.h"

namespace stride {

const char* toString(ReplanKind k) {
  switch (k) {
    case ReplanKind::Rewired: return "rewired";
    case ReplanKind::Rebuilt: return "rebuilt";
    case ReplanKind::Failed: return "failed";
  }
  return "?";
}

ReplanningMpc::ReplanningMpc(const Scene& scene, Corridor corridor, const SequentialMpcOptions& options,
                             ReplanOptions replan)
    : scene_(scene), opt_(options), replan_(std::move(replan)) {
  install(std::move(corridor));
}

void ReplanningMpc::install(Corridor corridor) {
  auto c = std::make_unique<Corridor>(std::move(corridor));
  auto m = std::make_unique<CorridorMpc>(scene_, *c, opt_);  // validates before anything is replaced
  mpc_ = std::move(m);
  corridor_ = std::move(c);
}

int ReplanningMpc::parkedOnCorridor(double t) {
  parked_seen_.resize(scene_.moving_obstacles.size(), false);
  for (size_t j = 0; j < scene_.moving_obstacles.size(); ++j) {
    const MovingObstacle& o = scene_.moving_obstacles[j];
    if (parked_seen_[j] || !parkedFrom(o, t)) continue;
    parked_seen_[j] = true;
    const Vec2 c = o.poseAt(t).center;
    const double reach = o.semi_axes.maxCoeff() + scene_.robot_radius + opt_.pipeline.safety_margin;
    for (int i = mpc_->index(); i < corridor_->size(); ++i)
      if (corridor_->polytopes[i].polytope.margin(c) > -reach) return static_cast<int>(j);
  }
  return -1;
}

std::optional<ReplanEvent> ReplanningMpc::check(const LipState& x, double t) {
  if (attempts_ >= replan_.max_replans) return std::nullopt;
  const Vec2 y = outputOf(x);
  mpc_->advance(x);
  if (replan_.on_parked)
    if (const int j = parkedOnCorridor(t); j >= 0) {
      ++attempts_;
      return rebuild(y, goal(), t, "obstacle " + std::to_string(j) + " parked", opt_.pipeline);
    }
  if (!replan_.enabled) return std::nullopt;
  if (corridor_->polytopes[mpc_->index()].polytope.contains(y, replan_.outside_tolerance)) return std::nullopt;
  ++attempts_;
  auto t0 = std::chrono::steady_clock::now();
  if (std::optional<Corridor> sub = rewire(*corridor_, y, goal())) {  // Remark 1
    ReplanEvent e;
    e.t = t;
    e.from = y;
    e.kind = ReplanKind::Rewired;
    e.cause = "left H_" + std::to_string(mpc_->index());
    install(std::move(*sub));
    e.polytopes = corridor_->size();
    e.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    events_.push_back(e);
    return e;
  }
  return rebuild(y, goal(), t, "left the corridor", opt_.pipeline);
}

ReplanEvent ReplanningMpc::sceneChanged(const Vec2& y, double t) {
  ++attempts_;
  return rebuild(y, scene_.goal, t, "scene changed", opt_.pipeline);
}

ReplanEvent ReplanningMpc::stalled(const Vec2& y, double t, double min_overlap) {
  ++attempts_;
  CorridorPipelineOptions pipeline = opt_.pipeline;
  pipeline.corridor.min_overlap_radius = std::max(pipeline.corridor.min_overlap_radius, min_overlap);
  return rebuild(y, goal(), t, "stalled", pipeline);
}

ReplanEvent ReplanningMpc::rebuild(const Vec2& y, const Vec2& goal, double t, const std::string& cause,
                                   const CorridorPipelineOptions& pipeline) {
  auto t0 = std::chrono::steady_clock::now();
  ReplanEvent e;
  e.t = t;
  e.from = y;
  e.cause = cause;
  Scene from_here = withParkedObstacles(scene_, t);  // a disc at rest on the old corridor's passage blocks it
  parked_seen_.assign(scene_.moving_obstacles.size(), false);
  for (size_t j = 0; j < scene_.moving_obstacles.size(); ++j)
    parked_seen_[j] = parkedFrom(scene_.moving_obstacles[j], t);  // looked at, whether or not the rebuild succeeds
  from_here.start = y;
  from_here.goal = goal;
  CorridorPipelineResult r = buildCorridorForScene(from_here, pipeline);
  if (r.ok) {
    install(std::move(r.corridor.corridor));
    e.kind = ReplanKind::Rebuilt;
  } else {
    e.kind = ReplanKind::Failed;
    e.reason = r.reason;
    e.no_path = !r.seed_path.found;
  }
  e.polytopes = corridor_->size();
  e.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  events_.push_back(e);
  return e;
}

std::string ReplanningMpc::unscheduledNote() const {
  if (unscheduled_since_ < 0) return "";
  char buf[120];
  std::snprintf(buf, sizeof buf, "; no schedule along the corridor clears the moving obstacles since t = %.1f s "
                "(path timing)", unscheduled_since_);
  return buf;
}

}  // namespace stride
