#include "loop/step_timing.h"

#include <algorithm>
#include <cmath>

namespace stride::loop {

double latestSafeStepEnd(const LipState& x, const Vec2& pivot, double omega, double t_now, double t_earliest,
                         double t_nominal, const HPolytope& H, double margin) {
  const Vec2 d = dcmOf(x, omega) - pivot;  // xi(t) = pivot + d e^{omega (t - t_now)}
  double t_end = t_nominal;
  for (int j = 0; j < H.faces(); ++j) {
    const Vec2 a = H.P.row(j).transpose();
    const double rate = a.dot(d);                  // h_j(xi(t)) = room - rate e^{omega (t - t_now)}
    if (rate <= 0) continue;                       // the distance to face j does not shrink
    const double room = H.b(j) - a.dot(pivot) - margin;
    if (room <= rate) return t_earliest;           // at or below the margin now, and shrinking
    t_end = std::min(t_end, t_now + std::log(room / rate) / omega);
  }
  return std::clamp(t_end, t_earliest, t_nominal);
}

}  // namespace stride::loop
