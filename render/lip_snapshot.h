#pragma once
// Snapshots of a planned LIP run at any time t, for the renderer: the LIP is the robot until Digit walks.
#include "planner/corridor/corridor.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/scene.h"
#include "render/snapshot.h"

namespace stride::render {

/// The frame at time t of `plan` (continuous-time LIP motion (1) within each step). `horizon` sets how many
/// upcoming footsteps and moving-obstacle positions are drawn as the prediction.
FrameSnapshot lipSnapshot(const Scene& scene, const Corridor& corridor, const PlanResult& plan,
                          const SequentialMpcOptions& options, double t);

/// Duration of the run: steps x T.
double planDuration(const PlanResult& plan, const LipParams& lip);

}  // namespace stride::render
