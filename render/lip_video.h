#pragma once
// The video of a LIP plan (`stride run --robot lip --video`, stride.render_plan_video): a frame every 1 / fps s of
// the plan (lipSnapshot), the last held for 1 s, H.264 MP4 written atomically.
#include <functional>
#include <string>

#include "planner/mpc/sequential_mpc.h"
#include "render/view.h"

namespace stride::render {

/// Renders and encodes the plan's video to `path` at width x height; needs a current OpenGL context of at least
/// that size (OffscreenContext). `on_frame(f, frames)` is called after each frame (progress). Returns the number
/// of frames written.
int writeLipVideo(const Scene& scene, const Corridor& corridor, const PlanResult& plan,
                  const SequentialMpcOptions& options, const std::string& path, int width, int height, int fps,
                  const ViewOptions& view, const std::function<void(int frame, int frames)>& on_frame = {});

}  // namespace stride::render
