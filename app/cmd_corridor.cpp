// stride corridor SCENE.json [--method iris|liu] [-o corridor.json] [--seed N] [--seed-path rrtstar|thetastar]
//                 [--trace trace.json] [--video build.mp4] [--fps 30] [--size 1280x720] [--png-at T --png frame.png]
//                 [--jobs 1] [--gl osmesa|egl|auto]
// stride corridor SCENE.json --from-trace trace.json [--video ...] [--png ...]: animate a saved trace again.
#include <chrono>
#include <cstdio>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/shared_options.h"
#include "planner/core/progress.h"
#include "planner/core/atomic_file.h"
#include "planner/corridor/pipeline.h"
#include "planner/corridor/trace.h"
#include "planner/corridor/trace_io.h"
#include "planner/scene/scene_io.h"
#include "render/offscreen_context.h"
#include "render/trace_animation.h"
#include "render/view.h"

namespace stride::app {

Runner addCorridor(CLI::App& cmd) {
  struct Args {
    std::string scene, out, trace, video, png, size = "1280x720", method = "iris", from_trace, seed_path;
    std::string gl = "auto";
    int fps = 30, jobs = 1;
    double png_at = -1;
    unsigned seed = 1;
    int iterations = SeedPathOptions{}.iterations;
    double min_overlap = CorridorOptions{}.min_overlap_radius;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file (sc-scene/1)")->required();
  cmd.add_option("--method", args->method, "corridor method: iris (Algorithm 1, default) or liu (Liu et al. 2017, "
                 "the comparison of Fig. 4; docs/corridor.md)")
      ->check(CLI::IsMember({"iris", "liu"}));
  cmd.add_option("-o,--output", args->out, "write the corridor (sc-corridor/1) here")->check(writableOutput());
  addSeedOption(cmd, args->seed);
  addSeedPathOption(cmd, args->seed_path);
  cmd.add_option("--trace", args->trace, "write the construction trace (sc-trace/1) here")->check(writableOutput());
  cmd.add_option("--video", args->video, "write an MP4 animation of the construction (from the trace) here")
      ->check(writableOutput());
  cmd.add_option("--fps", args->fps, "video frames per second")->check(CLI::Range(1, 120));
  addSizeOption(cmd, args->size, "video frame");
  cmd.add_option("--png-at", args->png_at, "also write the animation's frame at this time (s; default: the last) ...");
  cmd.add_option("--png", args->png, "... to this PNG (--size)")->check(writableOutput());
  cmd.add_option("--rrt-iterations", args->iterations, "RRT* iterations");
  cmd.add_option("--min-overlap", args->min_overlap, "minimum Chebyshev radius (m) of consecutive overlaps");
  cmd.add_option("--from-trace", args->from_trace,
                 "animate this saved trace (sc-trace/1) with --video / --png instead of building the corridor");
  addQuietFlag(cmd, args->quiet, "no summary line, no OpenGL backend line");
  addJobsOption(cmd, args->jobs, "render threads of --video, each with its own OpenGL context (the video does not "
                "depend on it)");
  addGlOption(cmd, args->gl);
  return [args]() {
    Scene scene = loadScene(args->scene);
    const auto [w, h] = parseSize(args->size);
    if (!args->video.empty() || !args->png.empty()) chooseGlOption(args->gl, args->quiet);  // before any output
    // The construction animation (--video, --png) of the trace `events`.
    auto animate = [&](const std::vector<nlohmann::ordered_json>& events) {
      const auto t0 = std::chrono::steady_clock::now();
      render::TraceVideoOptions vopt;
      vopt.width = w, vopt.height = h, vopt.threads = args->jobs;
      vopt.animation.fps = args->fps;
      if (!args->png.empty()) {
        render::OffscreenContext gl(w, h);
        render::TraceAnimation anim(scene, events, vopt.animation);
        render::SceneModelOptions mopt;
        mopt.offscreen_width = w, mopt.offscreen_height = h;
        render::SceneModel model(scene, nullptr, mopt);
        render::FrameRenderer renderer(model, w, h);
        const int f = args->png_at >= 0 ? static_cast<int>(args->png_at * args->fps) : anim.frames() - 1;
        render::writePng(renderer.render(anim.snapshotAtFrame(f), render::ViewOptions{}), args->png);
      }
      if (!args->video.empty()) {
        Progress progress(args->quiet);
        const int frames = render::writeTraceVideo(scene, events, args->video, vopt, &progress);
        progress.finish();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!args->quiet)
          std::printf("%s: %d frames (%zu trace events, %.1f s at %d fps) in %.1f s\n", args->video.c_str(), frames,
                      events.size(), frames / double(args->fps), args->fps, wall);
      }
    };
    if (!args->from_trace.empty()) {
      if (args->video.empty() && args->png.empty())
        throw InputError("", "--from-trace", "nothing to write: give --video and/or --png");
      if (!args->out.empty() || !args->trace.empty())
        throw InputError("", "--from-trace", "a saved trace is only animated: leave out -o and --trace");
      const TraceFile saved = loadTrace(args->from_trace);
      if (saved.scene != scene.name)
        throw InputError(args->from_trace, "scene",
                         "the trace was recorded on scene '" + saved.scene + "', not '" + scene.name + "'");
      animate(saved.events);
      return static_cast<int>(kOk);
    }
    CorridorPipelineOptions opt;
    opt.seed_path.seed = args->seed;
    opt.seed_path.method = parseSeedPathOption(args->seed_path);
    opt.seed_path.iterations = args->iterations;
    opt.corridor.min_overlap_radius = args->min_overlap;
    if (args->method == "liu") opt.method = CorridorMethod::Liu;
    TraceRecorder trace;
    const bool record = !args->trace.empty() || !args->video.empty() || !args->png.empty();
    auto res = buildCorridorForScene(scene, opt, record ? &trace : nullptr);
    if (!args->trace.empty()) writeFileAtomic(args->trace, trace.document(scene.name).dump(1) + "\n");
    if (!args->video.empty() || !args->png.empty()) animate(trace.events());  // also on failure: how far it got
    if (!res.ok) {
      std::fprintf(stderr, "%s: %s\n", args->scene.c_str(), res.reason.c_str());
      return static_cast<int>(kNoResult);
    }
    const Corridor& c = res.corridor.corridor;
    if (!args->out.empty()) writeFileAtomic(args->out, corridorToJson(c, scene.name, res.timing).dump(1) + "\n");
    if (!args->quiet) {
      double min_r = 1e9;
      for (double r : c.overlap_radius) min_r = std::min(min_r, r);
      std::printf("%s: %scorridor of %d polytopes (%d %s), seed path %zu points %.2f m, min overlap radius "
                  "%.3f m; seed path %.2f ms, corridor %.3f ms\n",
                  scene.name.c_str(), args->method == "liu" ? "Liu et al. " : "", c.size(), res.corridor.iris_calls,
                  args->method == "liu" ? "segment decompositions" : "IRIS calls", res.seed_path.path.size(),
                  res.seed_path.length(), c.overlap_radius.empty() ? 0.0 : min_r, res.timing.seed_path_ms,
                  res.timing.corridor_ms);
    }
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
