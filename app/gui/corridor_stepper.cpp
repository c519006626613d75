#include "app/gui/corridor_stepper.h"

#include <algorithm>
#include <cmath>

#include "planner/corridor/trace.h"

namespace stride::app::gui {

void CorridorStepper::build(const Scene& scene, const CorridorPipelineOptions& options) {
  TraceRecorder trace;
  options_ = options;
  result_ = buildCorridorForScene(scene, options, &trace);
  events_ = trace.events();
  animation_ = std::make_unique<render::TraceAnimation>(scene, events_);
  show(0);
  playing_ = false;
}

void CorridorStepper::clear() {
  result_ = CorridorPipelineResult{};
  events_.clear();
  animation_.reset();
  show(0);
  playing_ = false;
}

void CorridorStepper::show(int i) {
  current_ = std::clamp(i, 0, std::max(0, events() - 1));
  position_ = current_;
}

void CorridorStepper::play() {
  if (current_ >= events() - 1) show(0);
  playing_ = events() > 1;
}

void CorridorStepper::tick(double dt) {
  if (!playing_) return;
  position_ += dt * rate;
  // The tolerance keeps whole numbers of events whole despite rounding (10 ticks of 0.1 s at 10 events/s: 10).
  current_ = std::min(static_cast<int>(std::floor(position_ + 1e-9)), events() - 1);
  if (current_ == events() - 1) playing_ = false;
}

std::string CorridorStepper::eventType() const {
  return events_.empty() ? std::string() : events_[current_].value("type", std::string());
}

std::string CorridorStepper::eventStep() const {
  return events_.empty() ? std::string() : events_[current_].value("step", std::string());
}

render::FrameSnapshot CorridorStepper::snapshot() const {
  return animation_ && !events_.empty() ? animation_->snapshotAtEvent(current_) : render::FrameSnapshot{};
}

}  // namespace stride::app::gui
