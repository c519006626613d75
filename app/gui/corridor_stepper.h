#pragma once
// The corridor of the current scene and the step-through of its construction: builds the seed path and the
// corridor (buildCorridorForScene) with a TraceRecorder attached, and walks the recorded sc-trace/1 events one by
// one, by hand or played back at a rate of events per second. The frames come from TraceAnimation
// (render/trace_animation.h), the same as `stride corridor --video`.
#include <memory>
#include <string>
#include <vector>

#include "planner/corridor/pipeline.h"
#include "render/trace_animation.h"

namespace stride::app::gui {

class CorridorStepper {
 public:
  /// Builds the corridor for `scene` with `options` (the RRT* seed is options.seed_path.seed) and shows the first
  /// event. A failed construction keeps its trace (it shows how far it got); ok() is then false.
  void build(const Scene& scene, const CorridorPipelineOptions& options);
  void clear();

  bool built() const { return animation_ != nullptr; }
  bool ok() const { return result_.ok; }
  const std::string& reason() const { return result_.reason; }
  const Corridor& corridor() const { return result_.corridor.corridor; }
  const CorridorPipelineResult& result() const { return result_; }
  /// The options of the last build.
  const CorridorPipelineOptions& options() const { return options_; }

  int events() const { return static_cast<int>(events_.size()); }
  int current() const { return current_; }
  /// Shows event i, clamped to 0..events()-1 (playback goes on from there).
  void show(int i);
  void next() { show(current_ + 1); }
  void previous() { show(current_ - 1); }
  /// The event's type (seed_path, seed, iris_iteration, ...) and its sentence naming the step of Algorithm 1.
  std::string eventType() const;
  std::string eventStep() const;
  /// The animation frame of the current event (the state after events 0..current()).
  render::FrameSnapshot snapshot() const;

  /// Playback: from the current event (from the first one when at the last), `rate` events per second.
  void play();
  void pause() { playing_ = false; }
  bool playing() const { return playing_; }
  /// Advances by dt x rate events when playing (fractions carry over to the next tick); stops at the last event.
  void tick(double dt);
  double rate = 10;  ///< events per second of playback

 private:
  CorridorPipelineResult result_;
  CorridorPipelineOptions options_;
  std::vector<nlohmann::ordered_json> events_;
  std::unique_ptr<render::TraceAnimation> animation_;
  int current_ = 0;
  double position_ = 0;  ///< events, current_ plus the fraction played towards the next one
  bool playing_ = false;
};

}  // namespace stride::app::gui
