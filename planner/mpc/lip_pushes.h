#pragma once
// Random pushes on the LIP, for the re-planning tests and `stride bench mpc --push`: the LIP-level counterpart of
// `stride bench push` (Fig. 7(c)). A push is an instantaneous change of the COM velocity (xdot, ydot) at a step
// instant: a force F for dt on the mass m changes it by F dt / m (50 N for 0.1 s on Digit's 47.9 kg: 0.10 m/s).
#include <functional>

#include "planner/lip/lip_model.h"

namespace stride {

struct LipPushOptions {
  double max_speed_change = 0.1;  ///< m/s, magnitude uniform in [0, max]; direction uniform
  int min_gap_steps = 3;          ///< steps between pushes, uniform in [min, max] (1.05-2.1 s at T = 0.35 s)
  int max_gap_steps = 6;
  unsigned seed = 1;
};

/// A disturbance for SequentialMpcOptions::disturb. `count`, if given, counts the pushes applied.
std::function<void(int k, LipState& x)> randomLipPushes(const LipPushOptions& options, int* count = nullptr);

}  // namespace stride
