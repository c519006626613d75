#include "render/digit_snapshot.h"

#include <cstdio>

#include "planner/geometry/polyline.h"

namespace stride::render {

namespace {

/// m: the drawn COM path's largest deviation from the 50 Hz samples.
constexpr double kPathTolerance = 0.005;

}  // namespace

FrameSnapshot digitSnapshot(const control::DigitSimulation& sim, const std::string& title, double chart_window) {
  FrameSnapshot s;
  const mjData* d = sim.data();
  const control::WalkingController& c = sim.controller();
  const control::DigitTrace& tr = sim.trace();
  s.t = sim.time();
  const Eigen::Vector3d com = sim.lastTick().com;
  s.com = Vec2(com.x(), com.y());
  s.robot_qpos.assign(d->qpos, d->qpos + sim.model().model()->nq);
  // The COM path at 50 Hz, simplified to within 5 mm (a pixel is 1-2 cm in the views): a long walk draws hundreds
  // of segments, not thousands of capsules (the software renderer's cost grew with the path).
  std::vector<Vec2> path;
  for (size_t i = 0; i < tr.com.size(); i += 8) path.push_back(Vec2(tr.com[i].x(), tr.com[i].y()));
  s.executed_path = simplifyPolyline(path, kPathTolerance);
  for (Foot f : {Foot::Left, Foot::Right}) {
    const Eigen::Vector3d p = c.footPose(f);
    s.footsteps.push_back(Footprint{Vec2(p.x(), p.y()), p.z(), f == Foot::Left});
  }
  if (c.phase() == control::GaitPhase::Single) {
    const Eigen::Vector3d t = c.swingTarget();
    s.footsteps.push_back(Footprint{Vec2(t.x(), t.y()), t.z(), c.swing() == Foot::Left});
  }
  for (size_t i = 0; i < tr.t.size(); i += 4) {
    if (tr.t[i] < s.t - chart_window) continue;
    s.tracking_error_t.push_back(static_cast<float>(tr.t[i]));
    s.tracking_error.push_back(static_cast<float>((tr.com[i] - tr.com_reference[i]).norm()));
  }
  char buf[64];
  s.hud_left = {title, "time", "phase", "steps", "tracking error", "QP solve"};
  s.hud_right.push_back(sim.fell() ? "FELL" : "");
  std::snprintf(buf, sizeof buf, "%.2f s", s.t);
  s.hud_right.push_back(buf);
  s.hud_right.push_back(control::toString(c.phase()));
  s.hud_right.push_back(std::to_string(c.steps()));
  std::snprintf(buf, sizeof buf, "%.1f mm", 1000 * (com - sim.lastTick().com_reference.position).norm());
  s.hud_right.push_back(buf);
  std::snprintf(buf, sizeof buf, "%.0f us", sim.lastTick().solve_us);
  s.hud_right.push_back(buf);
  return s;
}

}  // namespace stride::render
