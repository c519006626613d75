// stride bench render SCENE.json [--frames N] [--size WxH]: ms per frame of the headless video path, split into
// render (MuJoCo scene update + OSMesa rasterization + read-back) and encode (RGB->yuv420p + libx264), on the LIP
// run of the scene.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/shared_options.h"
#include "app/stats.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene_io.h"
#include "render/lip_snapshot.h"
#include "render/offscreen_context.h"
#include "render/video_encoder.h"
#include "render/view.h"

namespace stride::app {

Runner addBenchRender(CLI::App& cmd) {
  struct Args {
    std::string scene, size = "1280x720", camera = "top";
    int frames = 150;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file")->required();
  cmd.add_option("--frames", args->frames, "frames to render and encode")->check(CLI::Range(1, 100000));
  addSizeOption(cmd, args->size, "frame");
  cmd.add_option("--camera", args->camera, "top | follow | track (from above, following the robot, 20 m high)");
  return [args]() {
    Scene scene = loadScene(args->scene);
    auto [w, h] = parseSize(args->size);
    render::ViewOptions view;
    view.camera = parseCameraOption(args->camera);
    auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
    if (!cres.ok) return static_cast<int>(kNoResult);
    SequentialMpcOptions opt;
    PlanResult plan = runSequentialMpc(scene, cres.corridor.corridor, opt);
    render::OffscreenContext gl(w, h);
    render::SceneModelOptions mopt;
    mopt.offscreen_width = w, mopt.offscreen_height = h;
    render::SceneModel model(scene, &cres.corridor.corridor, mopt);
    render::FrameRenderer renderer(model, w, h);
    const std::string path = std::filesystem::temp_directory_path().string() + "/stride_bench_render_" +
                             std::to_string(::getpid()) + ".mp4";
    render::VideoEncoder enc(path, w, h);
    std::vector<double> render_ms, encode_ms, total_ms;
    const double duration = render::planDuration(plan, opt.lip);
    using clock = std::chrono::steady_clock;
    for (int f = 0; f < args->frames; ++f) {
      const double t = duration * f / std::max(1, args->frames - 1);
      auto t0 = clock::now();
      render::Image img = renderer.render(render::lipSnapshot(scene, cres.corridor.corridor, plan, opt, t), view);
      auto t1 = clock::now();
      enc.addFrame(img);
      auto t2 = clock::now();
      render_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      encode_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      total_ms.push_back(render_ms.back() + encode_ms.back());
    }
    auto t3 = clock::now();
    enc.finish();
    const double flush_ms = std::chrono::duration<double, std::milli>(clock::now() - t3).count();
    std::filesystem::remove(path);
    std::printf("| %dx%d, %d frames | median | p90 | p99 |\n|---|---:|---:|---:|\n", w, h, args->frames);
    std::printf("| render + read-back ms | %.1f | %.1f | %.1f |\n", quantile(render_ms, 0.5), quantile(render_ms, 0.9),
                quantile(render_ms, 0.99));
    std::printf("| encode ms | %.1f | %.1f | %.1f |\n", quantile(encode_ms, 0.5), quantile(encode_ms, 0.9),
                quantile(encode_ms, 0.99));
    std::printf("| total ms per frame | %.1f | %.1f | %.1f |\n", quantile(total_ms, 0.5), quantile(total_ms, 0.9),
                quantile(total_ms, 0.99));
    std::printf("encoder flush at the end: %.1f ms\n", flush_ms);
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
