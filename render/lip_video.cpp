#include "render/lip_video.h"

#include <cmath>

#include "render/lip_snapshot.h"
#include "render/scene_model.h"
#include "render/video_encoder.h"

namespace stride::render {

int writeLipVideo(const Scene& scene, const Corridor& corridor, const PlanResult& plan,
                  const SequentialMpcOptions& options, const std::string& path, int width, int height, int fps,
                  const ViewOptions& view, const std::function<void(int frame, int frames)>& on_frame) {
  SceneModelOptions mopt;
  mopt.offscreen_width = width, mopt.offscreen_height = height;
  mopt.com_height = options.lip.H;
  SceneModel model(scene, &corridor, mopt);
  FrameRenderer renderer(model, width, height);
  VideoOptions vopt;
  vopt.fps = fps;
  VideoEncoder enc(path, width, height, vopt);
  const double duration = planDuration(plan, options.lip) + 1.0;  // hold the last frame for 1 s
  const int frames = static_cast<int>(std::ceil(duration * fps));
  for (int f = 0; f < frames; ++f) {
    enc.addFrame(renderer.render(lipSnapshot(scene, corridor, plan, options, f / double(fps)), view));
    if (on_frame) on_frame(f + 1, frames);
  }
  enc.finish();
  return frames;
}

}  // namespace stride::render
