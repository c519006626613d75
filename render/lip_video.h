#pragma once
// The video of a LIP plan (`stride run --robot lip --video`, `stride.render_plan_video`): a frame every 1 / fps s of
// the plan (lipSnapshot), the last held for 1 s, rendered on a pool of render threads (render/render_pool.h: each
// with its own context; the frames encoded in order) and written as H.264 MP4 atomically.
#include <string>

#include "planner/core/progress_sink.h"
#include "planner/mpc/sequential_mpc.h"
#include "render/render_pool.h"

namespace stride::render {

/// What a LIP video took, per frame (mean): on its render thread, and in the encoder.
struct LipVideoTimes {
  int frames = 0;
  double render_ms = 0, encode_ms = 0;
};

/// Renders and encodes the plan's video to `path` at pool.width x pool.height on pool.threads render threads (no
/// context is needed on the caller's thread). Reports "run: frames" to `progress` after each encoded frame (from a
/// render thread): the frames encoded of the video's.
LipVideoTimes writeLipVideo(const Scene& scene, const Corridor& corridor, const PlanResult& plan,
                            const SequentialMpcOptions& options, const std::string& path, int fps,
                            const RenderPoolOptions& pool, ProgressSink* progress = nullptr);

}  // namespace stride::render
