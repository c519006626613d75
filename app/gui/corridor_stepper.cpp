#include "app/gui/corridor_stepper.h"

#include <algorithm>

#include "planner/corridor/trace.h"

namespace stride::gui {

void CorridorStepper::build(const Scene& scene, const CorridorPipelineOptions& options) {
  TraceRecorder trace;
  result_ = buildCorridorForScene(scene, options, &trace);
  events_ = trace.events();
  animation_ = std::make_unique<TraceAnimation>(scene, events_);
  current_ = 0;
}

void CorridorStepper::clear() {
  result_ = CorridorPipelineResult{};
  events_.clear();
  animation_.reset();
  current_ = 0;
}

void CorridorStepper::show(int i) { current_ = std::clamp(i, 0, std::max(0, events() - 1)); }

std::string CorridorStepper::eventType() const {
  return events_.empty() ? std::string() : events_[current_].value("type", std::string());
}

std::string CorridorStepper::eventStep() const {
  return events_.empty() ? std::string() : events_[current_].value("step", std::string());
}

FrameSnapshot CorridorStepper::snapshot() const {
  return animation_ && !events_.empty() ? animation_->snapshotAtEvent(current_) : FrameSnapshot{};
}

}  // namespace stride::gui
