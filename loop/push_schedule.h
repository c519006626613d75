#pragma once
// The random pushes of the paper's Fig. 7(c) (`stride bench push`): forces with x, y, z components uniform in
// [-F, F] N, each for `duration` s, at instants at most `max_gap` s apart.
#include <vector>

#include "loop/corridor_run.h"

namespace stride::loop {

struct PushScheduleOptions {
  double max_force = 50;   ///< N, the paper's bound on each component
  double duration = 0.1;   ///< s, the paper's 100 ms
  double max_gap = 2.0;    ///< s between pushes, at most (the paper); at least 0.2 s (ours)
  double first_after = 1.5;  ///< s, the first push comes this long plus one gap after the start
  double until = 600;      ///< s, pushes are drawn up to here
};

/// `trials` schedules from one seed, drawn in trial order, so that trial k's pushes do not depend on how many
/// trials run or in which order (std::mt19937 and libstdc++'s uniform_real_distribution).
std::vector<std::vector<Push>> pushSchedules(unsigned seed, int trials, const PushScheduleOptions& options = {});

}  // namespace stride::loop
