// stride render SCENE.json [--corridor] --png out.png [--size WxH] [--camera top|follow] [--seed N]
#include <cstdio>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/size_option.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene_io.h"
#include "render/offscreen_context.h"
#include "render/view.h"

namespace stride::app {

Runner addRender(CLI::App& cmd) {
  struct Args {
    std::string scene, png, size = "1280x720", camera = "top";
    bool corridor = false;
    unsigned seed = 1;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file (sc-scene/1)")->required();
  cmd.add_option("--png", args->png, "output PNG")->required();
  cmd.add_flag("--corridor", args->corridor, "plan and draw the seed path and the safe corridor");
  cmd.add_option("--size", args->size, "image size WxH");
  cmd.add_option("--camera", args->camera, "top | follow");
  cmd.add_option("--seed", args->seed, "RRT* random seed (with --corridor)");
  return [args]() {
    Scene scene = loadScene(args->scene);
    auto [w, h] = parseSize(args->size);
    ViewOptions view;
    view.camera = parseCameraOption(args->camera);
    Corridor corridor;
    if (args->corridor) {
      auto res = corridorOrReport(scene, args->scene, args->seed);
      if (!res) return static_cast<int>(kNoResult);
      corridor = res->corridor.corridor;
    }
    OffscreenContext gl(w, h);
    SceneModelOptions mopt;
    mopt.offscreen_width = w, mopt.offscreen_height = h;
    SceneModel model(scene, args->corridor ? &corridor : nullptr, mopt);
    FrameRenderer renderer(model, w, h);
    FrameSnapshot snap;
    snap.com = scene.start;
    snap.hud_left = {"scene", "polytopes"};
    snap.hud_right = {scene.name, std::to_string(corridor.size())};
    writePng(renderer.render(snap, view), args->png);
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
