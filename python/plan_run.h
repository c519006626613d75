#pragma once
// What stride.plan returns (stride.PlanResult): the LIP plan with the options it ran with and the corridor build it
// ran in (for the plan file and the renders).
#include <string>

#include "planner/mpc/sequential_mpc.h"
#include "python/corridor_build.h"

namespace stride::py {

struct PlanRun {
  PlanResult plan;
  SequentialMpcOptions options;  ///< as run: pipeline = the corridor's options
  CorridorBuild corridor;
  Scene scene;
};

}  // namespace stride::py
