// The render pool (render/render_pool.h): the sink receives the same images, in order, for any number of render
// threads (across a change of the scene model's corridor, and with Digit drawn), held frames repeat, memory stays
// bounded, and an error stops the pool without a hang.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "control/digit/digit_model.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene_io.h"
#include "render/lip_snapshot.h"
#include "render/render_pool.h"

using namespace stride;

namespace {

constexpr int kW = 160, kH = 90;

std::string sourcePath(const std::string& rel) { return std::string(STRIDE_SOURCE_DIR) + "/" + rel; }

struct Fig7Run {
  Scene scene = loadScene(sourcePath("scenes/fig7.json"));
  CorridorPipelineResult corridor = buildCorridorForScene(scene, CorridorPipelineOptions{});
  SequentialMpcOptions opt;
  PlanResult plan = runSequentialMpc(scene, corridor.corridor.corridor, opt);
  render::FrameSnapshot at(double fraction) const {
    return render::lipSnapshot(scene, corridor.corridor.corridor, plan, opt,
                               fraction * render::planDuration(plan, opt.lip));
  }
};

render::RenderPoolOptions small(int threads) {
  render::RenderPoolOptions o;
  o.width = kW, o.height = kH, o.threads = threads;
  return o;
}

/// 12 frames: 4 with the corridor, 4 without, 4 with a new copy of it (each change rebuilds the scene models).
std::vector<render::Image> renderFrames(const Fig7Run& run, int threads) {
  std::vector<render::Image> got;
  render::RenderPool pool(run.scene, small(threads), [&](const render::Image& img) { got.push_back(img); });
  auto a = std::make_shared<const Corridor>(run.corridor.corridor.corridor);
  auto b = std::make_shared<const Corridor>(run.corridor.corridor.corridor);
  for (int f = 0; f < 12; ++f) pool.submit({run.at(f / 12.0), f < 4 ? a : f < 8 ? nullptr : b, 1});
  pool.finish();
  return got;
}

}  // namespace

TEST(RenderPool, TheSameImagesInOrderForAnyNumberOfThreadsAcrossCorridorChanges) {
  const Fig7Run run;
  ASSERT_TRUE(run.corridor.ok);
  const std::vector<render::Image> one = renderFrames(run, 1), three = renderFrames(run, 3);
  ASSERT_EQ(one.size(), 12u);
  ASSERT_EQ(three.size(), 12u);
  for (size_t f = 0; f < one.size(); ++f) EXPECT_TRUE(one[f].rgb == three[f].rgb) << "frame " << f;
  // The frames differ from each other (the robot moves, the corridor comes and goes): order is checked.
  EXPECT_FALSE(one[3].rgb == one[4].rgb);
  EXPECT_FALSE(one[0].rgb == one[1].rgb);
}

TEST(RenderPool, DigitFramesAreTheSameForAnyNumberOfThreads) {
  // The robot model is shared read-only by the threads; each poses its own copy from the snapshot.
  const Scene s = loadScene(sourcePath("scenes/empty.json"));
  const control::DigitModel digit = control::loadDigitModel(control::defaultDigitModelPath());
  const mjModel* m = digit.model();
  auto frames = [&](int threads) {
    std::vector<render::Image> got;
    render::RenderPoolOptions o = small(threads);
    o.robot = m;
    o.view.camera = render::CameraPreset::Follow;
    render::RenderPool pool(s, o, [&](const render::Image& img) { got.push_back(img); });
    for (int f = 0; f < 8; ++f) {
      render::FrameSnapshot snap;
      snap.robot_qpos.assign(m->qpos0, m->qpos0 + m->nq);
      snap.robot_qpos[0] = s.start.x() + 0.1 * f, snap.robot_qpos[1] = s.start.y();  // the floating base
      snap.com = Vec2(snap.robot_qpos[0], snap.robot_qpos[1]);
      pool.submit({snap, nullptr, 1});
    }
    pool.finish();
    return got;
  };
  const std::vector<render::Image> one = frames(1), two = frames(2);
  ASSERT_EQ(one.size(), 8u);
  ASSERT_EQ(two.size(), 8u);
  for (size_t f = 0; f < one.size(); ++f) EXPECT_TRUE(one[f].rgb == two[f].rgb) << "frame " << f;
  EXPECT_FALSE(one[0].rgb == one[1].rgb);
}

TEST(RenderPool, AHeldFrameReachesTheSinkAsOftenAsAsked) {
  const Scene s = loadScene(sourcePath("scenes/empty.json"));
  int calls = 0;
  render::RenderPool pool(s, small(2), [&](const render::Image&) { ++calls; });
  pool.submit({render::FrameSnapshot{}, nullptr, 3});
  pool.submit({render::FrameSnapshot{}, nullptr, 2});
  pool.finish();
  EXPECT_EQ(calls, 5);
}

TEST(RenderPool, FramesInFlightStayWithinTheWindow) {
  // The encoder holds back its first frame until the producer has run as far ahead as it can (or 10 s passed):
  // the producer must stop at the window, never beyond it.
  const Scene s = loadScene(sourcePath("scenes/empty.json"));
  const size_t window = render::RenderPool::window(2);
  std::atomic<size_t> submitted{0}, delivered{0}, most{0};
  render::RenderPool pool(s, small(2), [&](const render::Image&) {
    const auto t0 = std::chrono::steady_clock::now();
    while (delivered == 0 && submitted < window && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    // Without the bound, the producer would run further ahead meanwhile.
    std::this_thread::sleep_for(std::chrono::milliseconds(delivered == 0 ? 200 : 0));
    most = std::max<size_t>(most, submitted - delivered);
    ++delivered;
  });
  for (size_t f = 0; f < 3 * window; ++f) {
    render::FrameSnapshot snap;
    snap.com = s.start + Vec2(0.05 * f, 0);
    pool.submit({snap, nullptr, 1});
    ++submitted;
  }
  pool.finish();
  EXPECT_EQ(delivered, 3 * window);
  EXPECT_EQ(most, window) << "frames submitted and not yet encoded, at most";
}

TEST(RenderPool, AnErrorOfTheSinkStopsThePoolAndIsRethrown) {
  const Scene s = loadScene(sourcePath("scenes/empty.json"));
  int calls = 0;
  auto run = [&] {
    render::RenderPool pool(s, small(2), [&](const render::Image&) {
      if (++calls == 3) throw std::runtime_error("encoder failed");
    });
    for (int f = 0; f < 200; ++f) pool.submit({render::FrameSnapshot{}, nullptr, 1});
    pool.finish();
  };
  EXPECT_THROW(run(), std::runtime_error);
  EXPECT_EQ(calls, 3);
}
