// stride gui [SCENE.json] [--script actions.json] [--screenshot out.png] [--exit] [--size 1280x720]
// The interactive GUI (app/gui/, docs/gui.md): needs a display (under Xvfb: xvfb-run -a stride gui ...).
#include "app/commands.h"
#include "app/gui/gui_app.h"
#include "app/shared_options.h"

namespace stride::app {

Runner addGui(CLI::App& cmd) {
  struct Args {
    std::string scene, script, screenshot, size = "1280x720";
    bool exit_after = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file to open (sc-scene/1); default: a new 10 m x 10 m scene");
  cmd.add_option("--script", args->script, "run these actions (JSON array, docs/gui.md), one per frame");
  cmd.add_option("--screenshot", args->screenshot, "write a PNG of the window after the script (or the first frames)")
      ->check(writableOutput());
  cmd.add_flag("--exit", args->exit_after, "quit after the script and the screenshot");
  addSizeOption(cmd, args->size, "window");
  return [args]() {
    gui::GuiOptions opt;
    opt.scene = args->scene;
    opt.script = args->script;
    opt.screenshot = args->screenshot;
    opt.exit_after = args->exit_after;
    std::tie(opt.width, opt.height) = parseSize(args->size);
    gui::GuiApp app(opt);
    return app.run();
  };
}

}  // namespace stride::app
