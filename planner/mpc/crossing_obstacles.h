#pragma once
// Random moving obstacles for tests and benchmarks: ellipses walking back and forth across a seed path.
#include <random>
#include <vector>

#include "planner/scene/scene.h"

namespace stride {

/// Adds K elliptical obstacles (semi-axes 0.3-0.7 m x 0.2-0.5 m, random yaw) walking back and forth (pingpong)
/// across `seed_path` along its normal, 2-4 m to each side, at 0.10-0.25 m/s: slower than the LIP's 0.3 m/s
/// (delta_max / T), so that evasion is possible. They cross the path at least 4 m from start and goal.
void addCrossingObstacles(Scene& scene, const std::vector<Vec2>& seed_path, int K, std::mt19937& rng);

}  // namespace stride
