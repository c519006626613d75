#include "loop/push_schedule.h"

#include <random>

namespace stride::loop {

std::vector<std::vector<Push>> pushSchedules(unsigned seed, int trials, const PushScheduleOptions& o) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> force(-o.max_force, o.max_force), gap(0.2, o.max_gap);
  std::vector<std::vector<Push>> schedules(trials);
  for (auto& sched : schedules)
    for (double t = o.first_after + gap(rng); t < o.until; t += gap(rng)) {
      // z, y, x: the order GCC evaluated the three draws in when they were constructor arguments (the schedules
      // of every bench in docs/RESULTS.md); now explicit, so that no compiler can change them.
      const double fz = force(rng), fy = force(rng), fx = force(rng);
      sched.push_back(Push{t, o.duration, Eigen::Vector3d(fx, fy, fz)});
    }
  return schedules;
}

}  // namespace stride::loop
