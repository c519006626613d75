// The command line of rendering: `--gl osmesa|egl|auto` says which backend renders (and -q silences it), `--gl egl`
// fails clearly where EGL is unavailable while `auto` falls back to OSMesa; `--jobs N` render threads give the
// same video file as one (a replayed LIP plan, a corridor's construction); `bench render --shard/--items`.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "image_compare.h"
#include "render/gl_backend.h"
#include "render/image.h"
#include "tests/run_stride.h"

namespace {

using test::runStride;

const std::string kEmpty = std::string(STRIDE_SOURCE_DIR) + "/scenes/empty.json";
const std::string kFig7 = std::string(STRIDE_SOURCE_DIR) + "/scenes/fig7.json";

std::string tempDir(const std::string& name) {
  const std::string dir = testing::TempDir() + name + "_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Sets an environment variable for the commands run in this scope.
struct ScopedEnv {
  std::string name;
  ScopedEnv(const std::string& n, const std::string& value) : name(n) { setenv(n.c_str(), value.c_str(), 1); }
  ~ScopedEnv() { unsetenv(name.c_str()); }
};

}  // namespace

TEST(CliGl, EveryCommandThatRendersTakesTheOneGlOption) {
  for (const char* c : {"render", "run", "corridor", "walk", "bench render"}) {
    const auto help = runStride(std::string(c) + " --help");
    EXPECT_NE(help.output.find("--gl TEXT:{osmesa,egl,auto}=auto"), std::string::npos) << c << ":\n" << help.output;
  }
}

TEST(CliGl, EachBackendIsNamedOnStderrAndQuietSilencesIt) {
  const std::string dir = tempDir("stride_cli_gl");
  const auto osmesa = runStride("render " + kEmpty + " --png " + dir + "/o.png --size 160x90 --gl osmesa");
  ASSERT_EQ(osmesa.code, 0) << osmesa.output;
  EXPECT_NE(osmesa.output.find("render: OSMesa"), std::string::npos) << osmesa.output;
  const auto quiet = runStride("render " + kEmpty + " --png " + dir + "/q.png --size 160x90 --gl auto -q");
  ASSERT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("render:"), std::string::npos) << quiet.output;
  EXPECT_EQ(runStride("render " + kEmpty + " --png " + dir + "/x.png --gl vulkan").code, 2);
  const std::string why = stride::render::eglUnavailableReason();
  if (why.empty()) {
    const auto egl = runStride("render " + kEmpty + " --png " + dir + "/e.png --size 160x90 --gl egl");
    ASSERT_EQ(egl.code, 0) << egl.output;
    EXPECT_NE(egl.output.find("render: EGL on"), std::string::npos) << egl.output;
    const auto d = stride::test::compareImages(stride::render::readPng(dir + "/e.png"),
                                               stride::render::readPng(dir + "/o.png"), stride::test::kGoldenChannel);
    EXPECT_LE(d.fraction, stride::test::kGoldenFraction);
  } else {
    std::printf("[ gl ] EGL unavailable, --gl egl not run: %s\n", why.c_str());
  }
  std::filesystem::remove_all(dir);
}

TEST(CliGl, WithoutEglTheEglRequestFailsClearlyAndAutoFallsBackToOSMesa) {
  // glvnd with no vendor library: libEGL loads but has no device.
  const ScopedEnv no_vendor("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent-stride-egl-vendor.json");
  const std::string dir = tempDir("stride_cli_no_egl");
  const auto egl = runStride("render " + kEmpty + " --png " + dir + "/e.png --size 160x90 --gl egl");
  EXPECT_EQ(egl.code, 1) << egl.output;
  EXPECT_NE(egl.output.find("--gl egl: EGL is unavailable"), std::string::npos) << egl.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/e.png"));
  const auto any = runStride("render " + kEmpty + " --png " + dir + "/a.png --size 160x90 --gl auto");
  EXPECT_EQ(any.code, 0) << any.output;
  EXPECT_NE(any.output.find("render: OSMesa (software; EGL not used:"), std::string::npos) << any.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/a.png"));
  std::filesystem::remove_all(dir);
}

TEST(CliRenderJobs, TwoRenderThreadsWriteTheSameVideoFilesAsOne) {
  // Videos whose frames hold no wall-clock time: a replayed LIP plan (its solve times come from the file) and a
  // corridor's construction. (A Digit frame's HUD shows the QP's wall-clock solve time, so two Digit runs differ
  // whatever the threads; RenderPool.DigitFramesAreTheSameForAnyNumberOfThreads checks its frames.)
  const std::string dir = tempDir("stride_cli_jobs");
  const auto plan = runStride("plan " + kEmpty + " -q -o " + dir + "/plan.json");
  ASSERT_EQ(plan.code, 0) << plan.output;
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"lip", "run " + kEmpty + " --plan " + dir + "/plan.json --fps 5 --size 320x180 -q --video "},
      {"corridor", "corridor " + kFig7 + " --fps 4 --size 320x180 -q --video "}};
  for (const auto& [name, cmd] : runs) {
    const std::string one = dir + "/" + name + "1.mp4", two = dir + "/" + name + "2.mp4";
    const auto r1 = runStride(cmd + one + " --jobs 1");
    const auto r2 = runStride(cmd + two + " --jobs 2");
    ASSERT_TRUE(r1.code == 0 && r2.code == 0) << name << ":\n" << r1.output << r2.output;
    const std::string a = bytes(one), b = bytes(two);
    EXPECT_GT(a.size(), 1000u) << name;
    EXPECT_TRUE(a == b) << name << ": " << a.size() << " vs " << b.size() << " bytes";
  }
  std::filesystem::remove_all(dir);
}

TEST(CliBenchRender, TwoShardsIntoOneItemsFolderGiveEveryThreadCountsRowAndMerge) {
  const std::string dir = tempDir("stride_bench_render_items");
  const std::string cmd = "bench render " + kEmpty + " --frames 3 --size 160x90 --jobs 2 --items " + dir + "/items";
  const auto s1 = runStride(cmd + " --shard 1/2");
  ASSERT_EQ(s1.code, 0) << s1.output;
  EXPECT_NE(s1.output.find("\n| 1 |"), std::string::npos) << s1.output;
  EXPECT_EQ(s1.output.find("\n| 2 |"), std::string::npos) << s1.output;
  const auto s2 = runStride(cmd + " --shard 2/2");
  ASSERT_EQ(s2.code, 0) << s2.output;
  EXPECT_NE(s2.output.find("\n| 2 |"), std::string::npos) << s2.output;
  const auto all = runStride(cmd);
  ASSERT_EQ(all.code, 0) << all.output;
  EXPECT_NE(all.output.find("0 thread counts run, 2 taken"), std::string::npos) << all.output;
  EXPECT_NE(all.output.find("\n| 1 |"), std::string::npos) << all.output;
  EXPECT_NE(all.output.find("\n| 2 |"), std::string::npos) << all.output;
  const auto merged = runStride("bench merge " + dir + "/items");  // the same table from the folder alone
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_NE(all.output.find(merged.output), std::string::npos) << merged.output << "\n" << all.output;
  std::filesystem::remove_all(dir);
}
