#include "planner/mpc/mpc_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride {

const char* toString(MovingBarriers m) { return m == MovingBarriers::Swept ? "swept" : "discrete"; }

MovingBarriers movingBarriersFromString(const std::string& s) {
  if (s == "swept") return MovingBarriers::Swept;
  if (s == "discrete") return MovingBarriers::Discrete;
  throw std::invalid_argument("moving barriers: '" + s + "' is not one of swept, discrete");
}

void validate(const MpcParams& p) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("MPC parameter " + m); };
  if (p.N <= 0) fail("N (horizon) must be >= 1, got " + std::to_string(p.N));
  auto rate = [&](double g, const char* name) {
    if (!(g > 0 && g <= 1)) fail(std::string(name) + " must be in (0, 1], got " + std::to_string(g));
  };
  rate(p.gamma, "gamma");
  rate(p.gamma_nu, "gamma_nu");
  rate(p.recovery_gamma, "recovery_gamma");
  rate(p.dcm_gamma, "dcm_gamma");
  rate(p.dcm_return_gamma, "dcm_return_gamma");
  if (!(p.reach_x_min < p.reach_x_max)) fail("reach_x_min must be < reach_x_max");
  if (!(p.reach_y_inner >= 0 && p.reach_y_inner < p.reach_y_outer)) fail("need 0 <= reach_y_inner < reach_y_outer");
  if (!(p.delta_min >= 0 && p.delta_min < p.delta_max)) fail("need 0 <= delta_min < delta_max");
  if (!(p.recovery_delta_max >= p.delta_max)) fail("recovery_delta_max must be >= delta_max");
  if (!(p.utheta_max > 0 && p.utheta_max < M_PI)) fail("utheta_max must be in (0, pi)");
  if ((p.W1.array() < 0).any() || (p.W2.array() < 0).any() || !(p.W3.array() > 0).all())
    fail("weights: W1, W2 must be >= 0 and W3 > 0");
  if (!(p.desired_speed >= 0 && p.desired_speed <= 5)) fail("desired_speed must be in [0, 5] m/s");
  if (!(p.desired_speed_taper > 0)) fail("desired_speed_taper must be > 0 s");
  if (!(p.moving_inclusion_distance >= 0)) fail("moving_inclusion_distance must be >= 0");
  if (!(p.dcm_margin >= 0 && p.dcm_margin < 1)) fail("dcm_margin must be in [0, 1) m");
  if (!(p.capture_lookahead >= 0 && p.capture_lookahead <= 60)) fail("capture_lookahead must be in [0, 60] s");
  if (!(p.swept_lookahead >= 0 && p.swept_lookahead <= 60)) fail("swept_lookahead must be in [0, 60] s");
  if (!(p.moving_lead >= 0 && p.moving_lead <= 60)) fail("moving_lead must be in [0, 60] s");
}

}  // namespace stride
