#include "render/lip_video.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "render/lip_snapshot.h"
#include "render/video_encoder.h"

namespace stride::render {

LipVideoTimes writeLipVideo(const Scene& scene, const Corridor& corridor, const PlanResult& plan,
                            const SequentialMpcOptions& options, const std::string& path, int fps,
                            const RenderPoolOptions& pool_options, ProgressSink* progress) {
  LipVideoTimes times;
  VideoOptions vopt;
  vopt.fps = fps;
  VideoEncoder enc(path, pool_options.width, pool_options.height, vopt);
  times.frames = static_cast<int>(std::ceil((planDuration(plan, options.lip) + 1.0) * fps));  // last held 1 s
  int encoded = 0;
  RenderPool pool(scene, pool_options, [&](const Image& frame) {
    const auto t0 = std::chrono::steady_clock::now();
    enc.addFrame(frame);
    times.encode_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    reportProgress(progress, "run: frames", ++encoded, times.frames);
  });
  const auto shared = std::make_shared<const Corridor>(corridor);
  for (int f = 0; f < times.frames; ++f)
    pool.submit({lipSnapshot(scene, corridor, plan, options, f / double(fps)), shared, 1});
  pool.finish();
  enc.finish();
  for (double ms : pool.renderMilliseconds()) times.render_ms += ms;
  if (times.frames) times.render_ms /= times.frames, times.encode_ms /= times.frames;
  return times;
}

}  // namespace stride::render
