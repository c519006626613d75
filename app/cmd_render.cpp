// stride render SCENE.json [--corridor | --plan plan.json [--at T]] --png out.png [--size WxH] [--camera top|follow]
//               [--seed N] [--gl osmesa|egl|auto] [-q]
#include <cstdio>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/shared_options.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene_io.h"
#include "render/lip_snapshot.h"
#include "render/offscreen_context.h"
#include "render/view.h"

namespace stride::app {

Runner addRender(CLI::App& cmd) {
  struct Args {
    std::string scene, png, size = "1280x720", camera = "top", plan, gl = "auto";
    double at = -1;
    bool corridor = false, quiet = false;
    unsigned seed = 1;
    std::string seed_path;  // addSeedPathOption sets the default
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file (sc-scene/1)")->required();
  cmd.add_option("--png", args->png, "output PNG")->required()->check(writableOutput());
  cmd.add_flag("--corridor", args->corridor, "plan and draw the seed path and the safe corridor");
  addSizeOption(cmd, args->size, "image");
  cmd.add_option("--camera", args->camera, "top | follow | track (from above, following the robot, 20 m high)");
  addSeedOption(cmd, args->seed, "RRT* (with --corridor)");
  addSeedPathOption(cmd, args->seed_path);
  cmd.add_option("--plan", args->plan, "draw this plan file (sc-plan/1, from stride plan -o) instead of planning");
  cmd.add_option("--at", args->at, "with --plan: the time (s) of the frame (default: the end of the plan)");
  addGlOption(cmd, args->gl);
  addQuietFlag(cmd, args->quiet, "nothing on stderr (the OpenGL backend line)");
  return [args]() {
    Scene scene = loadScene(args->scene);
    auto [w, h] = parseSize(args->size);
    render::ViewOptions view;
    view.camera = parseCameraOption(args->camera);
    if (!args->plan.empty() && args->corridor)
      throw InputError("", "--plan", "--plan draws the plan's own corridor: leave out --corridor");
    if (args->at >= 0 && args->plan.empty()) throw InputError("", "--at", "needs --plan");
    Corridor corridor;
    std::optional<PlanFile> plan;
    if (!args->plan.empty()) {
      plan = loadPlanFor(scene, args->plan);
      corridor = plan->corridor;
    } else if (args->corridor) {
      auto res = corridorOrReport(scene, args->scene, corridorPipelineOptions(args->seed, args->seed_path));
      if (!res) return static_cast<int>(kNoResult);
      corridor = res->corridor.corridor;
    }
    chooseGlOption(args->gl, args->quiet);
    render::OffscreenContext gl(w, h);
    render::SceneModelOptions mopt;
    mopt.offscreen_width = w, mopt.offscreen_height = h;
    if (plan) mopt.com_height = plan->options.lip.H;
    render::SceneModel model(scene, args->corridor || plan ? &corridor : nullptr, mopt);
    render::FrameRenderer renderer(model, w, h);
    render::FrameSnapshot snap;
    if (plan) {
      const double end = render::planDuration(plan->plan, plan->options.lip);
      snap = render::lipSnapshot(scene, corridor, plan->plan, plan->options,
                                 args->at >= 0 ? std::min(args->at, end) : end);
    } else {
      snap.com = scene.start;
      snap.hud_left = {"scene", "polytopes"};
      snap.hud_right = {scene.name, std::to_string(corridor.size())};
    }
    render::writePng(renderer.render(snap, view), args->png);
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
