// The animation of a corridor's construction from its trace (render/trace_animation.h): what the frames show, the
// MP4 decoded back, and one golden frame mid-construction. Regenerate the golden with:
//   STRIDE_UPDATE_GOLDENS=1 ./build/tests/stride_tests --gtest_filter='TraceAnimation*Golden*'
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "image_compare.h"
#include "test_gl.h"
#include "planner/corridor/pipeline.h"
#include "planner/corridor/trace.h"
#include "planner/scene/scene_io.h"
#include "render/offscreen_context.h"
#include "render/trace_animation.h"
#include "render/video_encoder.h"
#include "render/view.h"

using namespace stride;

namespace {

constexpr int kW = 480, kH = 270;

std::string sourcePath(const std::string& rel) { return std::string(STRIDE_SOURCE_DIR) + "/" + rel; }

using test::expectMatchesGolden;

struct Fig7 {
  Scene scene = loadScene(sourcePath("scenes/fig7.json"));
  TraceRecorder trace;
  CorridorPipelineResult result;
  Fig7() { result = buildCorridorForScene(scene, CorridorPipelineOptions{}, &trace); }
  int count(const std::string& type) const {
    return static_cast<int>(std::count_if(trace.events().begin(), trace.events().end(),
                                          [&](const auto& e) { return e.at("type") == type; }));
  }
  /// The index of the nth event (0-based) of this type, -1 if none.
  int find(const std::string& type, int nth) const {
    int seen = 0;
    for (size_t i = 0; i < trace.events().size(); ++i)
      if (trace.events()[i].at("type") == type && seen++ == nth) return static_cast<int>(i);
    return -1;
  }
};

template <class T>
int tagged(const std::vector<T>& v, const std::string& tag) {
  return static_cast<int>(std::count_if(v.begin(), v.end(), [&](const T& x) { return x.tag == tag; }));
}

}  // namespace

TEST(TraceAnimation, ShowsEveryEventAndEndsWithTheWholeCorridor) {
  Fig7 f;
  ASSERT_TRUE(f.result.ok) << f.result.reason;
  const Corridor& c = f.result.corridor.corridor;
  render::TraceAnimationOptions opt;
  render::TraceAnimation anim(f.scene, f.trace.events(), opt);
  ASSERT_EQ(anim.events(), static_cast<int>(f.trace.events().size()));
  // Every event gets its frames, in order; the holds add up.
  int expected = 0;
  for (int e = 0; e < anim.events(); ++e) {
    EXPECT_EQ(anim.firstFrameOfEvent(e), expected);
    EXPECT_EQ(anim.eventAtFrame(expected), e);
    const std::string type = f.trace.events()[e].at("type");
    const double hold = type == "iris_iteration" ? opt.iris_hold
                        : type == "chain"        ? opt.chain_hold
                        : type == "finished"     ? opt.final_hold
                        : type == "seed_path"    ? opt.seed_path_hold
                                                 : 0.25;
    expected += static_cast<int>(std::lround(hold * opt.fps));
  }
  EXPECT_EQ(anim.frames(), expected);
  EXPECT_EQ(f.trace.events().back().at("type"), "finished");
  EXPECT_EQ(anim.eventAtFrame(anim.frames() - 1), anim.events() - 1);
  EXPECT_GE(anim.frames() - anim.firstFrameOfEvent(anim.events() - 1), 2 * opt.fps);  // the final state for 2 s

  // The last frame: every polytope of the corridor as an accepted outline, every waypoint, nothing in progress.
  render::FrameSnapshot last = anim.snapshotAtFrame(anim.frames() - 1);
  EXPECT_EQ(f.count("chain"), c.size());
  EXPECT_EQ(f.count("polytope"), f.result.corridor.iris_calls);
  EXPECT_EQ(tagged(last.polylines, render::trace_tag::kChain), c.size());
  EXPECT_EQ(tagged(last.discs, render::trace_tag::kWaypoint), static_cast<int>(c.waypoints.size()));
  EXPECT_EQ(tagged(last.polylines, render::trace_tag::kIris), 0);
  EXPECT_EQ(tagged(last.polylines, render::trace_tag::kSeedPath), 1);
  std::vector<Vec2> shown;
  for (const auto& d : last.discs)
    if (d.tag == render::trace_tag::kWaypoint) shown.push_back(d.center);
  ASSERT_EQ(shown.size(), c.waypoints.size());
  for (size_t i = 0; i < shown.size(); ++i) EXPECT_LT((shown[i] - c.waypoints[i]).norm(), 1e-9) << "waypoint " << i;
  // The accepted outlines are the corridor's polytopes, in corridor order.
  int k = 0;
  for (const auto& p : last.polylines)
    if (p.tag == render::trace_tag::kChain) {
      const auto v = vertices(c.polytopes[k].polytope);
      ASSERT_EQ(p.points.size(), v.size()) << "polytope " << k;
      for (size_t i = 0; i < v.size(); ++i) EXPECT_LT((p.points[i] - v[i]).norm(), 1e-6);
      ++k;
    }

  // The chain grows one polytope per chain event; an IRIS iteration shows its polytope, faces and ellipse.
  for (int n = 0; n < c.size(); ++n) {
    render::FrameSnapshot s = anim.snapshotAtEvent(f.find("chain", n));
    EXPECT_EQ(tagged(s.polylines, render::trace_tag::kChain), n + 1);
  }
  const int iris = f.find("iris_iteration", 1);
  render::FrameSnapshot s = anim.snapshotAtEvent(iris);
  EXPECT_EQ(tagged(s.polylines, render::trace_tag::kIris), 1);
  EXPECT_EQ(tagged(s.polylines, render::trace_tag::kEllipse), 1);
  EXPECT_EQ(tagged(s.discs, render::trace_tag::kSeed), 1);
  EXPECT_GE(tagged(s.polylines, render::trace_tag::kHyperplane), 3);
  ASSERT_EQ(s.hud_right.size(), 3u);
  EXPECT_EQ(s.hud_right[0], f.trace.events()[iris].at("step").get<std::string>());
}

TEST(TraceAnimation, RejectsAMalformedEvent) {
  Scene s = loadScene(sourcePath("scenes/fig7.json"));
  std::vector<nlohmann::ordered_json> ev = {{{"type", "seed"}, {"step", "x"}}};
  EXPECT_THROW(render::TraceAnimation(s, ev), std::invalid_argument);
}

TEST(TraceAnimation, VideoDecodesWithTheExpectedFrameCount) {
  Fig7 f;
  ASSERT_TRUE(f.result.ok);
  render::TraceVideoOptions vo;
  vo.width = kW, vo.height = kH;
  vo.animation.fps = 8;  // fewer frames: the test stays quick
  const std::string path = std::filesystem::temp_directory_path().string() + "/stride_trace_video_" +
                           std::to_string(::getpid()) + ".mp4";
  struct Frames : ProgressSink {
    std::vector<std::pair<double, double>> reports;
    void report(const char* label, double done, double total) override {
      EXPECT_STREQ(label, "corridor video: frames");
      reports.emplace_back(done, total);
    }
  } sink;
  const int frames = render::writeTraceVideo(f.scene, f.trace.events(), path, vo, &sink);
  EXPECT_EQ(frames, render::TraceAnimation(f.scene, f.trace.events(), vo.animation).frames());
  ASSERT_EQ(sink.reports.size(), static_cast<size_t>(frames));
  EXPECT_EQ(sink.reports.back(), std::make_pair(double(frames), double(frames)));
  render::VideoInfo info = render::probeVideo(path);
  EXPECT_EQ(info.frames, frames);
  EXPECT_EQ(info.width, kW);
  EXPECT_EQ(info.height, kH);
  EXPECT_NEAR(info.duration, frames / 8.0, 1.0 / 8 + 1e-6);
  std::filesystem::remove(path);
}

TEST(TraceAnimation, MidConstructionGolden) {
  Fig7 f;
  ASSERT_TRUE(f.result.ok);
  test::testGlBackend();  // OSMesa, or EGL under RenderGoldenEgl
  render::OffscreenContext gl(kW, kH);
  render::SceneModelOptions mo;
  mo.offscreen_width = kW, mo.offscreen_height = kH;
  render::SceneModel model(f.scene, nullptr, mo);
  render::FrameRenderer r(model, kW, kH);
  render::TraceAnimation anim(f.scene, f.trace.events());
  // An IRIS iteration after half of the corridor is in the chain.
  const int e = f.find("iris_iteration", f.count("iris_iteration") / 2 + 1);
  ASSERT_GE(e, 0);
  expectMatchesGolden(r.render(anim.snapshotAtEvent(e), render::ViewOptions{}), "fig7_trace_mid_top");
}
