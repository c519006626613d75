// Pictures and videos, headless (OSMesa), through the CLI's render path: stride.render_png (`stride render`, also
// of a plan at time t), stride.render_plan_video (`stride run --robot lip --video`), stride.render_corridor_video
// (`stride corridor --video`, from a traced build). Without the GIL; renders on several threads at once each draw in
// contexts of their own (render/offscreen_context.h), MuJoCo's model loads taking turns (control/digit/mujoco_xml.h).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"
#include "python/bindings.h"
#include "python/plan_run.h"
#include "python/render_args.h"
#include "python/work_hook.h"
#include "render/lip_snapshot.h"
#include "render/lip_video.h"
#include "render/offscreen_context.h"
#include "render/scene_model.h"
#include "render/trace_animation.h"

namespace stride::py {

namespace pyb = pybind11;

render::ViewOptions RenderArgs::view() const {
  if (width < 16 || height < 16 || width > 8192 || height > 8192 || width % 2 || height % 2)
    throw InputError(
        "", "size",
        "expected even width and height in 16..8192, got " + std::to_string(width) + "x" + std::to_string(height));
  if (fps < 1 || fps > 120) throw InputError("", "--fps", "must be in [1, 120], got " + std::to_string(fps));
  render::ViewOptions v;
  try {
    v.camera = render::cameraFromString(camera);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--camera", e.what());
  }
  return v;
}

namespace {

/// The picture of `stride render`: the scene (with `corridor`), or the frame of `plan` at time `at` (default: its
/// end); written to `path` when given; returned as (height, width, 3) uint8.
pyb::array_t<std::uint8_t> renderPng(const Scene& scene, const std::string& path, const CorridorBuild* corridor,
                                     const PlanRun* plan, double at, const RenderArgs& a) {
  const render::ViewOptions view = a.view();
  if (plan && corridor) throw InputError("", "corridor", "a plan draws its own corridor: leave out corridor");
  if (at >= 0 && !plan) throw InputError("", "at", "needs plan");
  if (!path.empty()) checkWritable(path);
  const Corridor* drawn = plan ? &plan->corridor.corridor() : corridor ? &corridor->corridor() : nullptr;
  const render::Image image = withoutGil([&] {
    render::OffscreenContext gl(a.width, a.height);
    render::SceneModelOptions mopt;
    mopt.offscreen_width = a.width, mopt.offscreen_height = a.height;
    if (plan) mopt.com_height = plan->options.lip.H;
    render::SceneModel model(scene, drawn, mopt);
    render::FrameRenderer renderer(model, a.width, a.height);
    render::FrameSnapshot snap;
    if (plan) {
      const double end = render::planDuration(plan->plan, plan->options.lip);
      snap = render::lipSnapshot(scene, *drawn, plan->plan, plan->options, at >= 0 ? std::min(at, end) : end);
    } else {
      snap.com = scene.start;
      snap.hud_left = {"scene", "polytopes"};
      snap.hud_right = {scene.name, std::to_string(drawn ? drawn->size() : 0)};
    }
    render::Image img = renderer.render(snap, view);
    if (!path.empty()) render::writePng(img, path);
    return img;
  });
  pyb::array_t<std::uint8_t> out({image.height, image.width, 3});
  std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
  return out;
}

int renderPlanVideo(const PlanRun& plan, const std::string& path, const RenderArgs& a, pyb::object progress) {
  const render::ViewOptions view = a.view();
  checkWritable(path);
  WorkHook hook(std::move(progress));
  return withoutGil([&] {
    render::RenderPoolOptions popt;  // one render thread with its own context
    popt.width = a.width, popt.height = a.height, popt.view = view;
    popt.model.offscreen_width = a.width, popt.model.offscreen_height = a.height;
    popt.model.com_height = plan.options.lip.H;
    return render::writeLipVideo(plan.scene, plan.corridor.corridor(), plan.plan, plan.options, path, a.fps, popt,
                                 &hook)
        .frames;
  });
}

int renderCorridorVideo(const Scene& scene, const CorridorBuild& corridor, const std::string& path, const RenderArgs& a,
                        pyb::object progress) {
  a.view();
  if (!corridor.traced) throw InputError("", "corridor", "no trace: build it with build_corridor(..., trace=True)");
  checkWritable(path);
  WorkHook hook(std::move(progress));
  return withoutGil([&] {
    render::TraceVideoOptions vopt;  // its render pool makes its own context
    vopt.width = a.width, vopt.height = a.height;
    vopt.animation.fps = a.fps;
    return render::writeTraceVideo(scene, corridor.trace, path, vopt, &hook);
  });
}

}  // namespace

void bindRender(pyb::module_& m) {
  pyb::class_<RenderArgs>(m, "RenderOptions",
                          "Image / frame size, frame rate and camera of a render (the CLI's "
                          "--size, --fps, --camera).")
      .def(pyb::init([](int width, int height, int fps, const std::string& camera) {
             return RenderArgs{width, height, fps, camera};
           }),
           pyb::arg("width") = 1280, pyb::arg("height") = 720, pyb::arg("fps") = 30, pyb::arg("camera") = "top")
      .def_readwrite("width", &RenderArgs::width)
      .def_readwrite("height", &RenderArgs::height)
      .def_readwrite("fps", &RenderArgs::fps)
      .def_readwrite("camera", &RenderArgs::camera)
      .def("__repr__", [](const RenderArgs& a) {
        return "RenderOptions(width=" + std::to_string(a.width) + ", height=" + std::to_string(a.height) +
               ", fps=" + std::to_string(a.fps) + ", camera='" + a.camera + "')";
      });
  m.def("render_png", &renderPng, pyb::arg("scene"), pyb::arg("path") = "", pyb::arg("corridor") = nullptr,
        pyb::arg("plan") = nullptr, pyb::arg("at") = -1.0, pyb::arg("render") = RenderArgs{},
        "The picture of `stride render`: the scene, with `corridor` (a CorridorResult) drawn, or the frame of `plan` "
        "(a PlanResult) at time `at` s (default: its end). Written to `path` (PNG) when given; returned as a "
        "(height, width, 3) uint8 array.");
  m.def("render_plan_video", &renderPlanVideo, pyb::arg("plan"), pyb::arg("path"), pyb::arg("render") = RenderArgs{},
        pyb::arg("progress") = pyb::none(),
        "The LIP plan's MP4 (`stride run --robot lip --video`); returns the number of frames.");
  m.def("render_corridor_video", &renderCorridorVideo, pyb::arg("scene"), pyb::arg("corridor"), pyb::arg("path"),
        pyb::arg("render") = RenderArgs{}, pyb::arg("progress") = pyb::none(),
        "The construction's MP4 (`stride corridor --video`) from a build with trace=True; returns the number of "
        "frames.");
}

}  // namespace stride::py
