#pragma once
// What an edit of the scene does to the LIP run in progress (GuiApp::sceneEdited). Edits of the obstacles (static
// or moving) and of the goal re-plan the rest of the run from the robot's position at the current step
// (LipPlayer::replan: a new corridor to the scene's goal, and the MPC reads the moving obstacles from the new scene
// on the run's clock). A moved start restarts the run from the new start. Edits of what the whole plan was made for
// (robot radius, workspace, the scene's name) stop it.
#include <string>

#include "planner/scene/scene.h"

namespace stride::app::gui {

enum class RunEditEffect { Replan, Restart, Stop };

struct RunEdit {
  RunEditEffect effect = RunEditEffect::Stop;
  std::string what;  ///< what changed, for the status line: "the goal moved", "the robot radius changed", ...
};

/// The effect on a run of the edit that turned `before` into `after`; several changes at once (an undo of several
/// fields) take the strongest effect: Stop over Restart over Replan.
RunEdit runEditOf(const Scene& before, const Scene& after);

}  // namespace stride::app::gui
