#include "planner/corridor/seed_path.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

namespace stride {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

Vec2 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return Vec2(r->values[0], r->values[1]);
}

// Uniform sampling in the free box from an RNG seeded only by the user's seed, with the goal bias done here so
// that the planner's own (globally seeded) RNG never influences the result.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, const Box2& box, const Vec2& goal, double goal_bias, unsigned seed)
      : ob::StateSampler(space), box_(box), goal_(goal), goal_bias_(goal_bias) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    if (rng_.uniform01() < goal_bias_) {
      r->values[0] = goal_.x(), r->values[1] = goal_.y();
      return;
    }
    r->values[0] = rng_.uniformReal(box_.min.x(), box_.max.x());
    r->values[1] = rng_.uniformReal(box_.min.y(), box_.max.y());
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    Vec2 c = toVec(near);
    r->values[0] = std::clamp(rng_.uniformReal(c.x() - distance, c.x() + distance), box_.min.x(), box_.max.x());
    r->values[1] = std::clamp(rng_.uniformReal(c.y() - distance, c.y() + distance), box_.min.y(), box_.max.y());
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    Vec2 c = toVec(mean);
    r->values[0] = std::clamp(rng_.gaussian(c.x(), stdDev), box_.min.x(), box_.max.x());
    r->values[1] = std::clamp(rng_.gaussian(c.y(), stdDev), box_.min.y(), box_.max.y());
  }

 private:
  Box2 box_;
  Vec2 goal_;
  double goal_bias_;
};

// Exact segment checks against the inflated polygons (no discretization).
class ExactMotionValidator : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const ObstacleIndex* obstacles)
      : ob::MotionValidator(si), obstacles_(obstacles) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    bool ok = obstacles_->segmentFree(toVec(s1), toVec(s2));
    if (!ok) ++invalid_;
    else ++valid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    last.second = 0.0;
    if (last.first) si_->copyState(last.first, s1);
    return false;
  }

 private:
  const ObstacleIndex* obstacles_;
};

// RRT* from start to goal (res.raw_path, res.iterations; res.reason if none).
void rrtStar(const Scene& scene, const ObstacleIndex& index, const SeedPathOptions& opt, ProgressSink* progress,
             SeedPathResult& res) {
  const ObstacleSet& obstacles = index.obstacles();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, obstacles.bounds.min.x());
  bounds.setHigh(0, obstacles.bounds.max.x());
  bounds.setLow(1, obstacles.bounds.min.y());
  bounds.setHigh(1, obstacles.bounds.max.y());
  space->setBounds(bounds);
  const Box2 box = obstacles.bounds;
  const Vec2 goal = scene.goal;
  const double bias = opt.goal_bias;
  const unsigned seed = opt.seed;
  space->setStateSamplerAllocator([box, goal, bias, seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, box, goal, bias, seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&index](const ob::State* s) { return index.pointFree(toVec(s)); });
  si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, &index));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space), goal_state(space);
  start[0] = scene.start.x(), start[1] = scene.start.y();
  goal_state[0] = scene.goal.x(), goal_state[1] = scene.goal.y();
  pdef->setStartAndGoalStates(start, goal_state, 1e-9);

  auto planner = std::make_shared<og::RRTstar>(si);
  planner->setGoalBias(0.0);  // done by SeededSampler
  if (opt.range > 0) planner->setRange(opt.range);
  planner->setProblemDefinition(pdef);
  planner->setup();

  const auto t0 = std::chrono::steady_clock::now();
  bool timed_out = false;
  std::exception_ptr stopped;  // what the progress sink threw: OMPL's solve is stopped, not unwound
  int count = 0;
  int budget = std::max(1, opt.iterations);
  auto makePtc = [&] {
    return ob::PlannerTerminationCondition([&] {
      if (stopped) return true;
      if (++count > budget) return true;
      if ((count & 63) != 0) return false;
      try {
        reportProgress(progress, "corridor: seed path", count, 0);
      } catch (...) {
        stopped = std::current_exception();
        return true;
      }
      if (opt.time_limit > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > opt.time_limit)
        timed_out = true;
      return timed_out;
    });
  };
  while (true) {
    planner->solve(makePtc());  // a fresh condition each round: OMPL latches a condition once it fired
    if (stopped) std::rethrow_exception(stopped);
    if (pdef->hasExactSolution() || timed_out || budget >= opt.max_iterations) break;
    budget = budget > opt.max_iterations / 2 ? opt.max_iterations : budget * 2;  // no overflow
    count = std::min(count, budget);
  }
  res.iterations = std::min(count, budget);
  if (!pdef->hasExactSolution()) {
    res.reason = (timed_out ? "RRT* found no path within the time limit"
                            : "RRT* found no path in " + std::to_string(res.iterations) + " iterations") +
                 std::string(" (the Theta* seed path searches its grid to the end: it finds a path or proves that "
                             "none exists)");
    return;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (size_t i = 0; i < path->getStateCount(); ++i) res.raw_path.push_back(toVec(path->getState(i)));
}

SeedPathResult plan(const Scene& scene, const SeedPathOptions& opt, double margin, double clearance,
                    ProgressSink* progress) {
  SeedPathResult res;
  res.clearance_used = clearance;
  ObstacleSet obstacles = inflateObstacles(scene, margin, {}, clearance);
  const ObstacleIndex index(obstacles);
  if (!index.pointFree(scene.start)) {
    res.reason = "start is inside an inflated obstacle";
    return res;
  }
  if (!index.pointFree(scene.goal)) {
    res.reason = "goal is inside an inflated obstacle";
    return res;
  }
  if (index.segmentFree(scene.start, scene.goal)) {
    res.found = true;
    res.path = res.raw_path = {scene.start, scene.goal};
    return res;
  }
  if (opt.method == SeedPathMethod::ThetaStar) {
    GridSearchResult grid = gridSearch(index, scene.start, scene.goal, opt.grid, progress);
    res.iterations = static_cast<int>(std::min<long>(grid.expansions, std::numeric_limits<int>::max()));
    res.raw_path = std::move(grid.path);
    res.reason = grid.reason;
  } else {
    rrtStar(scene, index, opt, progress, res);
  }
  if (res.raw_path.empty()) return res;
  res.path = shortcut(res.raw_path, index);
  if (opt.method == SeedPathMethod::ThetaStar) res.path = withClearanceMaxima(res.path, index, opt.clearance_seeds);
  res.found = true;
  return res;
}

}  // namespace

SeedPathMethod seedPathMethodFromString(const std::string& s) {
  if (s == "rrtstar") return SeedPathMethod::RrtStar;
  if (s == "thetastar") return SeedPathMethod::ThetaStar;
  throw std::invalid_argument("unknown seed path method \"" + s + "\" (expected rrtstar, thetastar)");
}

const char* toString(SeedPathMethod m) { return m == SeedPathMethod::ThetaStar ? "thetastar" : "rrtstar"; }

std::vector<Vec2> shortcut(const std::vector<Vec2>& path, const ObstacleIndex& obstacles) {
  if (path.size() <= 2) return path;
  std::vector<Vec2> out{path.front()};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t j = path.size() - 1;
    while (j > i + 1 && !obstacles.segmentFree(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

double SeedPathResult::length() const {
  double l = 0;
  for (size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

SeedPathResult planSeedPath(const Scene& scene, const SeedPathOptions& options, double safety_margin,
                            ProgressSink* progress) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  SeedPathResult res = plan(scene, options, safety_margin, options.clearance, progress);
  if (!res.found && options.clearance > 0 && res.reason.find("inside") != std::string::npos)
    res = plan(scene, options, safety_margin, 0.0, progress);
  return res;
}

}  // namespace stride
