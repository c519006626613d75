#pragma once
// The animation of a corridor's construction from its trace (sc-trace/1 events, planner/corridor/trace.h): every
// event is held for a few frames and shown with what came before it: the seed path, the accepted polytopes (closed
// outlines in their corridor colours), the polytopes generated but not yet in the chain, the current seed, the
// current IRIS polytope with its separating hyperplanes (its faces, drawn as lines across the workspace) and its
// ellipse, Chebyshev balls and Poly_Line_Intersect points at their events, the waypoints so far, and a HUD naming the
// step of Algorithm 1. Frames are FrameSnapshots for a SceneModel built without the corridor (the polytopes appear
// through the overlays).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/core/progress_sink.h"
#include "planner/scene/scene.h"
#include "render/snapshot.h"

namespace stride::render {

struct TraceAnimationOptions {
  int fps = 30;
  double seed_path_hold = 0.5;   ///< s, per event type
  double seed_hold = 0.25;
  double iris_hold = 0.25;
  double polytope_hold = 0.25;
  double chebyshev_hold = 0.25;
  double line_intersect_hold = 0.25;
  double chain_hold = 0.5;
  double final_hold = 2.0;       ///< the `finished` event (the final state)
};

/// Overlay tags of the animation's snapshots (OverlayPolyline::tag, OverlayDisc::tag).
namespace trace_tag {
inline const std::string kSeedPath = "seed_path", kChain = "chain", kCandidate = "candidate", kIris = "iris",
                         kHyperplane = "hyperplane", kEllipse = "ellipse", kMvie = "mvie", kSeed = "seed",
                         kWaypoint = "waypoint", kChebyshev = "chebyshev", kIntersect = "line_intersect";
}

class TraceAnimation {
 public:
  /// `events`: a TraceRecorder's events (or a trace file's "events"); throws std::invalid_argument on a malformed
  /// event (naming its index).
  TraceAnimation(const Scene& scene, const std::vector<nlohmann::ordered_json>& events,
                 const TraceAnimationOptions& options = {});
  ~TraceAnimation();
  TraceAnimation(TraceAnimation&&) noexcept;

  int frames() const;
  int events() const;
  /// The event frame f shows (frames of one event are consecutive, in event order).
  int eventAtFrame(int frame) const;
  int firstFrameOfEvent(int event) const;
  /// The state after events 0..event.
  FrameSnapshot snapshotAtEvent(int event) const;
  FrameSnapshot snapshotAtFrame(int frame) const { return snapshotAtEvent(eventAtFrame(frame)); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct TraceVideoOptions {
  int width = 1280, height = 720;
  int threads = 1;  ///< render threads (render/render_pool.h; the video does not depend on it)
  TraceAnimationOptions animation;
};

/// Renders the animation to an H.264 MP4 (atomically, render/video_encoder.h) with a top camera, on
/// `options.threads` render threads with their own contexts (render/render_pool.h). Reports "corridor video:
/// frames" to `progress` after each frame is encoded (from a render thread). Returns the number of frames written.
int writeTraceVideo(const Scene& scene, const std::vector<nlohmann::ordered_json>& events, const std::string& path,
                    const TraceVideoOptions& options, ProgressSink* progress = nullptr);

}  // namespace stride::render
