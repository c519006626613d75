#include "planner/mpc/lip_pushes.h"

#include <cmath>
#include <memory>
#include <random>

namespace stride {

std::function<void(int k, LipState& x)> randomLipPushes(const LipPushOptions& o, int* count) {
  struct State {
    std::mt19937 rng;
    int next = 0;
  };
  auto s = std::make_shared<State>();
  s->rng.seed(o.seed);
  std::uniform_int_distribution<int> gap(o.min_gap_steps, std::max(o.min_gap_steps, o.max_gap_steps));
  s->next = gap(s->rng);
  return [s, o, count, gap](int k, LipState& x) mutable {
    if (k < s->next) return;
    std::uniform_real_distribution<double> U(0, 1);
    const double a = 2 * M_PI * U(s->rng), v = o.max_speed_change * U(s->rng);
    x(1) += v * std::cos(a);
    x(3) += v * std::sin(a);
    s->next = k + gap(s->rng);
    if (count) ++*count;
  };
}

}  // namespace stride
