// stride bench render SCENE.json [--frames N] [--size WxH] [--camera top|follow] [--jobs N] [--gl osmesa|egl|auto]
//                                [--shard K/N] [--items DIR] [-q]
// ms per frame of the headless video path on the LIP run of the scene, through the render pool
// (render/render_pool.h) with 1, 2, 4, ... up to --jobs render threads: each frame's render time on its thread
// (MuJoCo scene update + rasterization + read-back), its encode time (RGB->yuv420p + libx264), the wall time per
// frame and the speed-up over one thread. Each thread count is one item (--shard, --items: bench/items.h).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <unistd.h>

#include "bench/items.h"
#include "app/bench_merge.h"
#include "app/cli_common.h"
#include "app/commands.h"
#include "app/shared_options.h"
#include "planner/core/atomic_file.h"
#include "planner/core/stats.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene_io.h"
#include "render/lip_snapshot.h"
#include "render/render_pool.h"
#include "render/video_encoder.h"
#include "render/view.h"

namespace stride::app {
namespace {

/// 1, 2, 4, ... below `jobs`, then `jobs`.
std::vector<int> threadCounts(int jobs) {
  std::vector<int> n;
  for (int k = 1; k < jobs; k *= 2) n.push_back(k);
  n.push_back(jobs);
  return n;
}

nlohmann::json quantiles(const std::vector<double>& v) {
  return {quantile(v, 0.5), quantile(v, 0.9), quantile(v, 0.99)};
}

/// The frames rendered and encoded with `threads` render threads: the item's stored result.
nlohmann::json measure(const Scene& scene, const std::vector<render::FrameSnapshot>& frames,
                       const render::RenderPoolOptions& base, int threads,
                       const std::shared_ptr<const Corridor>& corridor) {
  using clock = std::chrono::steady_clock;
  const std::string path = std::filesystem::temp_directory_path().string() + "/stride_bench_render_" +
                           std::to_string(::getpid()) + "_" + std::to_string(threads) + ".mp4";
  std::vector<double> encode_ms;
  const auto t0 = clock::now();
  render::VideoEncoder enc(path, base.width, base.height);
  render::RenderPoolOptions popt = base;
  popt.threads = threads;
  render::RenderPool pool(scene, popt, [&](const render::Image& img) {
    const auto e0 = clock::now();
    enc.addFrame(img);
    encode_ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - e0).count());
  });
  for (const render::FrameSnapshot& f : frames) pool.submit(render::RenderJob{f, corridor, 1});
  pool.finish();
  enc.finish();  // the encoder's flush is in the wall time
  const double wall_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  std::filesystem::remove(path);
  return {{"threads", threads}, {"render_ms", quantiles(pool.renderMilliseconds())},
          {"encode_ms", quantiles(encode_ms)}, {"wall_ms_per_frame", wall_ms / frames.size()}};
}

void printTable(int w, int h, size_t frames, const std::vector<std::optional<nlohmann::json>>& done) {
  std::printf("| %dx%d, %zu frames: render threads | render ms median | p90 | p99 | encode ms median | p90 | p99 | "
              "wall ms per frame | speed-up |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
              w, h, frames);
  const double one = done.front() ? (*done.front())["wall_ms_per_frame"].get<double>() : 0.0;
  for (const auto& d : done) {
    if (!d) continue;  // another shard's, not done yet
    const auto& r = (*d)["render_ms"];
    const auto& e = (*d)["encode_ms"];
    const double wall = (*d)["wall_ms_per_frame"].get<double>();
    std::printf("| %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | ", (*d)["threads"].get<int>(),
                r[0].get<double>(), r[1].get<double>(), r[2].get<double>(), e[0].get<double>(), e[1].get<double>(),
                e[2].get<double>(), wall);
    if (one > 0) std::printf("%.2f |\n", one / wall);
    else std::printf("- |\n");
  }
}

}  // namespace

int assembleBenchRender(const bench::BenchItemSet& set, const BenchOutputs& outputs) {
  const auto [w, h] = parseSize(set.key["size"].get<std::string>());
  printTable(w, h, set.key["frames"].get<size_t>(), set.results);  // the table is the bench's output: always printed
  return static_cast<int>(kOk);
}

Runner addBenchRender(CLI::App& cmd) {
  struct Args {
    std::string scene, size = "1280x720", camera = "top", gl = "auto", shard, items;
    int frames = 150, jobs = 2;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file")->required();
  cmd.add_option("--frames", args->frames, "frames to render and encode per thread count")
      ->check(CLI::Range(1, 100000));
  addSizeOption(cmd, args->size, "frame");
  cmd.add_option("--camera", args->camera, "top | follow | track (from above, following the robot, 20 m high)");
  addJobsOption(cmd, args->jobs, "the most render threads measured (rows for 1, 2, 4, ... up to it)");
  addGlOption(cmd, args->gl);
  addShardOption(cmd, args->shard);
  addItemsOption(cmd, args->items, "thread count");
  addQuietFlag(cmd, args->quiet, "nothing on stderr (the OpenGL backend line, the items' count); the table prints");
  return [args]() {
    Scene scene = loadScene(args->scene);
    auto [w, h] = parseSize(args->size);
    render::ViewOptions view;
    view.camera = parseCameraOption(args->camera);
    const render::GlChoice gl = chooseGlOption(args->gl, args->quiet);
    const std::vector<int> counts = threadCounts(args->jobs);
    const nlohmann::json key = {{"bench", "render"}, {"items", counts.size()}, {"scene", readFile(args->scene)},
                                {"frames", args->frames},
                                {"size", args->size}, {"camera", args->camera}, {"gl", render::toString(gl.backend)},
                                {"threads", counts}};
    const bench::BenchItems items(args->items, key);
    std::vector<std::optional<nlohmann::json>> done(counts.size());
    for (size_t i = 0; i < counts.size(); ++i) done[i] = items.load(i);
    const std::vector<size_t> todo = bench::pendingItems(done, args->shard);
    if (!todo.empty()) {
      auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
      if (!cres.ok) return static_cast<int>(kNoResult);
      const Corridor& corridor = cres.corridor.corridor;
      SequentialMpcOptions opt;
      const PlanResult plan = runSequentialMpc(scene, corridor, opt);
      const double duration = render::planDuration(plan, opt.lip);
      std::vector<render::FrameSnapshot> frames;
      for (int f = 0; f < args->frames; ++f)
        frames.push_back(render::lipSnapshot(scene, corridor, plan, opt, duration * f / std::max(1, args->frames - 1)));
      render::RenderPoolOptions popt;
      popt.width = w, popt.height = h, popt.view = view;
      // The corridor is drawn through the scene model: every frame's job carries it.
      const auto shared = std::make_shared<const Corridor>(corridor);
      for (size_t i : todo) {
        nlohmann::json item = measure(scene, frames, popt, counts[i], shared);
        items.store(i, item);
        done[i] = std::move(item);
      }
    }
    bench::reportItemsTaken("bench render", "thread counts", todo.size(), done, args->items, args->quiet);
    return assembleBenchRender(bench::BenchItemSet{key, std::move(done), {args->items}}, BenchOutputs{});
  };
}

}  // namespace stride::app
