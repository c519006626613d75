// Screenshot-diff tests of the headless render path, on OSMesa and (RenderGoldenEgl: this binary run again with
// STRIDE_TEST_GL=egl) on EGL, and the MP4 writer decoded back with libavformat.
// Regenerate the goldens after an intended visual change with:
//   STRIDE_UPDATE_GOLDENS=1 ./build/tests/stride_tests --gtest_filter='RenderGolden.*'
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>

#include "image_compare.h"
#include "test_gl.h"
#include "render/gl_backend.h"
#include "render/lip_snapshot.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene_io.h"
#include "render/offscreen_context.h"
#include "render/video_encoder.h"
#include "render/view.h"

using namespace stride;

namespace {

constexpr int kW = 480, kH = 270;

std::string sourcePath(const std::string& rel) { return std::string(STRIDE_SOURCE_DIR) + "/" + rel; }

using test::expectMatchesGolden;

struct Gl {
  render::GlBackend backend = test::testGlBackend();  // chosen before the context is made
  render::OffscreenContext ctx{kW, kH};
};

render::SceneModelOptions small() {
  render::SceneModelOptions o;
  o.offscreen_width = kW, o.offscreen_height = kH;
  return o;
}

}  // namespace

TEST(RenderGolden, EmptyMap) {
  Gl gl;
  Scene s = loadScene(sourcePath("scenes/empty.json"));
  render::SceneModel model(s, nullptr, small());
  render::FrameRenderer r(model, kW, kH);
  render::FrameSnapshot snap;
  snap.com = s.start;
  expectMatchesGolden(r.render(snap, render::ViewOptions{}), "empty_top");
}

TEST(RenderGolden, Fig7WithCorridor) {
  Gl gl;
  Scene s = loadScene(sourcePath("scenes/fig7.json"));
  auto res = buildCorridorForScene(s, CorridorPipelineOptions{});
  ASSERT_TRUE(res.ok) << res.reason;
  render::SceneModel model(s, &res.corridor.corridor, small());
  render::FrameRenderer r(model, kW, kH);
  render::FrameSnapshot snap;
  snap.com = s.start;
  expectMatchesGolden(r.render(snap, render::ViewOptions{}), "fig7_corridor_top");
}

TEST(RenderGolden, LipRunMidFrame) {
  Gl gl;
  Scene s = loadScene(sourcePath("scenes/fig7.json"));
  auto res = buildCorridorForScene(s, CorridorPipelineOptions{});
  ASSERT_TRUE(res.ok) << res.reason;
  SequentialMpcOptions opt;
  PlanResult plan = runSequentialMpc(s, res.corridor.corridor, opt);
  ASSERT_GT(plan.steps.size(), 20u);
  render::SceneModel model(s, &res.corridor.corridor, small());
  render::FrameRenderer r(model, kW, kH);
  const double t = 0.5 * render::planDuration(plan, opt.lip);
  render::ViewOptions view;
  view.camera = render::CameraPreset::Follow;
  render::FrameSnapshot snap = render::lipSnapshot(s, res.corridor.corridor, plan, opt, t);
  for (size_t i = 0; i < snap.hud_left.size(); ++i)
    if (snap.hud_left[i] == "solve") snap.hud_right[i] = "-";  // wall-clock time: not reproducible
  expectMatchesGolden(r.render(snap, view), "fig7_lip_mid_follow");
}

// The track camera looks straight down at the robot from the height that shows track_window m of ground, wherever
// the robot is: frames at the start and at the goal differ, and neither is the whole-map top view.
TEST(RenderGolden, TrackCameraFollowsTheRobotFromAbove) {
  Gl gl;
  Scene s = loadScene(sourcePath("scenes/fig7.json"));
  render::SceneModel model(s, nullptr, small());
  render::FrameRenderer r(model, kW, kH);
  render::ViewOptions view;
  view.camera = render::CameraPreset::Track;
  view.track_window = 6;
  std::vector<render::Image> frames;
  for (const Vec2& p : {s.start, s.goal}) {
    render::FrameSnapshot snap;
    snap.com = p;
    frames.push_back(r.render(snap, view));
    const render::OrbitCamera cam = r.lastCamera();
    EXPECT_DOUBLE_EQ(cam.lookat[0], p.x());
    EXPECT_DOUBLE_EQ(cam.lookat[1], p.y());
    EXPECT_DOUBLE_EQ(cam.elevation, -90);
    const double fovy = model.model()->vis.global.fovy * M_PI / 180.0;
    EXPECT_NEAR(2 * cam.distance * std::tan(fovy / 2), 6.0, 1e-9);
  }
  render::FrameSnapshot snap;
  snap.com = s.start;
  const render::Image top = r.render(snap, render::ViewOptions{});
  EXPECT_NE(frames[0].rgb, frames[1].rgb);
  EXPECT_NE(frames[0].rgb, top.rgb);
}

// On a map of more geoms than the overlay budget the model's geoms and the overlays all fit (a 4500-obstacle map
// used to fill the renderer's 4000 geoms before any overlay); overlays beyond the budget are counted, not drawn.
TEST(RenderGolden, OverlaysOfAMapOfManyObstaclesAreDrawnOrCounted) {
  Gl gl;
  Scene s;
  s.name = "many";
  s.workspace = {{0, 0}, {100, 100}};
  s.robot_radius = 0.5;
  s.start = {0.75, 0.75}, s.goal = {99, 99};
  for (int i = 0; i < 4500; ++i) {
    const Vec2 c(2 + 1.4 * (i % 68), 2 + 1.4 * (i / 68));
    s.static_obstacles.push_back(ConvexPolygon{{c, c + Vec2(0.3, 0), c + Vec2(0.3, 0.3), c + Vec2(0, 0.3)}});
  }
  render::SceneModel model(s, nullptr, small());
  ASSERT_GE(model.model()->ngeom, 4500);
  render::FrameRenderer r(model, kW, kH);
  render::FrameSnapshot snap;
  snap.com = s.start;
  for (int k = 0; k <= 100; ++k) snap.executed_path.push_back(Vec2(1 + 0.9 * k, 1 + 0.9 * k));
  const render::Image with_path = r.render(snap, render::ViewOptions{});
  EXPECT_EQ(r.droppedGeoms(), 0);
  const render::Image without = r.render(render::FrameSnapshot{}, render::ViewOptions{});
  EXPECT_NE(with_path.rgb, without.rgb);  // the path is drawn
  snap.executed_path.clear();
  for (int k = 0; k <= render::FrameRenderer::kOverlayGeoms + 50; ++k)
    snap.executed_path.push_back(Vec2(1 + 0.01 * k, 1 + 0.01 * (k % 2)));
  r.render(snap, render::ViewOptions{});
  EXPECT_EQ(r.droppedGeoms(), 50);
}

// The tolerance catches small real changes: fig7's corridor frame with one obstacle moved by 0.1 m, or with one
// polytope face moved out by 0.05 m, must fail against the golden.
TEST(RenderGolden, AnObstacleMovedByATenthOfAMetreOrAFaceByFiveCentimetresFails) {
  Gl gl;
  Scene s = loadScene(sourcePath("scenes/fig7.json"));
  auto res = buildCorridorForScene(s, CorridorPipelineOptions{});
  ASSERT_TRUE(res.ok) << res.reason;
  const Corridor& corridor = res.corridor.corridor;
  auto render = [&](const Scene& scene, const Corridor& c) {
    render::SceneModel model(scene, &c, small());
    render::FrameSnapshot snap;
    snap.com = scene.start;
    return render::FrameRenderer(model, kW, kH).render(snap, render::ViewOptions{});
  };
  const render::Image ref = expectMatchesGolden(render(s, corridor), "fig7_corridor_top");
  if (ref.width == 0) GTEST_SKIP() << "golden rewritten";
  const double limit = test::kGoldenFraction;
  for (size_t k = 0; k < s.static_obstacles.size(); k += 3) {
    Scene moved = s;
    for (Vec2& v : moved.static_obstacles[k].vertices) v.x() += 0.1;
    const auto d = test::compareImages(render(moved, corridor), ref, test::kGoldenChannel);
    std::printf("[ golden ] obstacle %zu moved 0.1 m: %.0f pixels differ\n", k, d.fraction * kW * kH);
    EXPECT_GT(d.fraction, limit) << "obstacle " << k;
  }
  for (int i = 0; i < corridor.size(); i += 4) {
    Corridor moved = corridor;
    moved.polytopes[i].polytope.b(0) += 0.05;
    const auto d = test::compareImages(render(s, moved), ref, test::kGoldenChannel);
    std::printf("[ golden ] polytope %d face 0 moved 0.05 m: %.0f pixels differ\n", i, d.fraction * kW * kH);
    EXPECT_GT(d.fraction, limit) << "polytope " << i;
  }
}

TEST(RenderGolden, DetectsAChange) {
  // The comparison itself must be able to fail: a frame with an extra obstacle differs from the empty map.
  Gl gl;
  Scene s = loadScene(sourcePath("scenes/empty.json"));
  render::SceneModel empty(s, nullptr, small());
  render::Image a = render::FrameRenderer(empty, kW, kH).render(render::FrameSnapshot{}, render::ViewOptions{});
  s.static_obstacles.push_back(ConvexPolygon{{{4, 4}, {6, 4}, {6, 6}, {4, 6}}});
  render::SceneModel one(s, nullptr, small());
  render::Image b = render::FrameRenderer(one, kW, kH).render(render::FrameSnapshot{}, render::ViewOptions{});
  auto d = test::compareImages(a, b, 24);
  EXPECT_GT(d.fraction, 0.01);
}

// The same offscreen goldens on EGL (Mesa's software device here; a GPU's driver where there is one): RenderGolden.*
// and the construction animation's golden run again in a child process with STRIDE_TEST_GL=egl, since a process
// renders with one backend.
TEST(RenderGoldenEgl, TheGoldensPassOnEglToo) {
  if (std::getenv("STRIDE_UPDATE_GOLDENS")) GTEST_SKIP() << "goldens are being rewritten";
  const std::string why = render::eglUnavailableReason();
  if (!why.empty()) GTEST_SKIP() << "EGL is unavailable on this machine: " << why;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string cmd =
      "STRIDE_TEST_GL=egl '" + self + "' --gtest_filter='RenderGolden.*:TraceAnimation.MidConstructionGolden' 2>&1";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  EXPECT_NE(out.find("[ gl ] EGL on"), std::string::npos) << out;
  auto count = [&out](const std::string& tag) {
    size_t n = 0;
    for (size_t at = out.find(tag); at != std::string::npos; at = out.find(tag, at + 1)) ++n;
    return n;
  };
  EXPECT_GE(count("[ RUN      ]"), 7u) << out;  // every golden of test_render.cpp and the construction's
  EXPECT_EQ(count("[       OK ]"), count("[ RUN      ]")) << out;
  EXPECT_EQ(out.find("SKIPPED"), std::string::npos) << out;
}

// One backend per process: the first choice is final (MuJoCo resolves the OpenGL functions once).
TEST(GlBackend, TheProcessKeepsItsFirstChoice) {
  const render::GlBackend b = test::testGlBackend();
  EXPECT_EQ(render::selectGl(render::GlRequest::Auto).backend, b);
  EXPECT_THROW(render::selectGl(b == render::GlBackend::Egl ? render::GlRequest::OSMesa : render::GlRequest::Egl),
               std::runtime_error);
  EXPECT_EQ(render::glRequestFromString("egl"), render::GlRequest::Egl);
  EXPECT_THROW(render::glRequestFromString("vulkan"), std::invalid_argument);
}

TEST(Video, DecodesToTheRequestedFramesSizeAndDuration) {
  Gl gl;
  Scene s = loadScene(sourcePath("scenes/fig7.json"));
  render::SceneModel model(s, nullptr, small());
  render::FrameRenderer r(model, kW, kH);
  const std::string path = std::filesystem::temp_directory_path().string() + "/stride_video_test_" +
                           std::to_string(::getpid()) + ".mp4";
  render::VideoOptions vo;
  vo.fps = 15;
  {
    render::VideoEncoder enc(path, kW, kH, vo);
    for (int f = 0; f < 45; ++f) {
      render::FrameSnapshot snap;
      snap.t = f / 15.0;
      snap.com = s.start + Vec2(0.1 * f, 0.1 * f);
      enc.addFrame(r.render(snap, render::ViewOptions{}));
    }
    EXPECT_FALSE(std::filesystem::exists(path)) << "the target must not exist before finish()";
    enc.finish();
  }
  render::VideoInfo info = render::probeVideo(path);
  EXPECT_EQ(info.frames, 45);
  EXPECT_EQ(info.width, kW);
  EXPECT_EQ(info.height, kH);
  EXPECT_NEAR(info.duration, 3.0, 1.0 / 15 + 1e-6);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  std::filesystem::remove(path);
}

TEST(Video, AnUnfinishedVideoLeavesNothingBehind) {
  const auto dir = std::filesystem::temp_directory_path() / ("stride_video_abort_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    render::VideoEncoder enc((dir / "out.mp4").string(), 64, 64);
    render::Image img;
    img.width = img.height = 64;
    img.rgb.assign(64 * 64 * 3, 128);
    enc.addFrame(img);
  }  // destroyed without finish(), as when rendering fails midway
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_THROW(render::VideoEncoder((dir / "no/such/folder/out.mp4").string(), 64, 64), std::runtime_error);
  std::filesystem::remove_all(dir);
}
