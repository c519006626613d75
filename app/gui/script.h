#pragma once
// GUI scripts (`stride gui --script actions.json`): a JSON array of actions, executed one per frame, so tests can
// drive the GUI under Xvfb. Reference: docs/gui.md. Reading checks every action's fields; errors are InputErrors
// naming the file, the action (`actions[3]`, `actions[3].center`) and the problem.
#include <string>
#include <utility>
#include <vector>

#include "planner/geometry/vec2.h"

namespace stride::app::gui {

enum class ActionKind {
  Open, Save, SaveAs, AddObstacle, MoveObstacle, DeleteObstacle, DuplicateObstacle, SetStart, SetGoal,
  SetRobotRadius, SetWorkspace, Undo, Redo, BuildCorridor, Step, Run, Camera, Screenshot, DragVertex, RotateObstacle,
  AddMoving, DeleteMoving, SetMovingLoop, SetMovingSpeed, SetMovingTimes, SetMovingSemiAxes, AddMovingPoint,
  MoveMovingPoint, DeleteMovingPoint, InsertMovingPoint, SetMovingYaw, MoveMoving, PreviewTime, OpenRecent, SavePlan, PolygonClick, PolygonFinish, PolygonCancel,
  Play, PlayCorridor, Show, Robot, StepRun, ResetRun, Wait, OpenDialog, DialogPick, ConfirmDiscard, ConfirmOverwrite,
  Push, SaveReport
};

/// What `show` switches on or off: the View panel's overlays and the run's plot window.
enum class Shown { Polytopes, Paths, Footsteps, Predictions, Hud, Chart, Plots };

/// One action; which fields matter depends on the kind (docs/gui.md).
struct Action {
  ActionKind kind = ActionKind::Undo;
  std::string name;          ///< as written ("add_obstacle")
  std::string path;          ///< open, save_as, screenshot, save_plan, save_report; open_dialog: folder;
                             ///< dialog_pick: name
  std::string shape;         ///< add_obstacle: "rectangle" | "polygon" | "vertices"
  std::string camera;        ///< camera: "top" | "follow"
  Vec2 point{0, 0};          ///< center (add_obstacle), point (set_start/goal), delta / offset, workspace min, at
  Vec2 point2{0, 0};         ///< size (rectangle), workspace max
  double value = 0;          ///< radius (polygon, set_robot_radius), seconds (run, play, play_corridor, wait,
                             ///< push)
  double rate = 0;           ///< play: speed (run s per s), play_corridor: events per s, add_moving_point: m/s;
                             ///< 0: the panel's
  double rotation = 0;       ///< polygon: rad
  int index = 0;             ///< obstacle index (static or moving), open_recent: list index
  int count = 1;             ///< sides (polygon), n (step, step_run), vertex (drag_vertex), point (moving path point)
  std::string mode;          ///< set_moving_loop: "once" | "repeat" | "pingpong"; robot: "lip" | "digit";
                             ///< build_corridor: "rrtstar" (default) | "thetastar";
                             ///< open_dialog: "open" | "save_as"
  bool discard = false;      ///< confirm_discard; confirm_overwrite: replace
  double margin = -1;        ///< robot: the Digit run's safety margin (m); < 0: unchanged
  std::vector<double> times; ///< set_moving_times; push: the force (N, [x, y, z])
  unsigned seed = 1;         ///< build_corridor: RRT* seed
  std::vector<Vec2> vertices;  ///< add_obstacle with shape "vertices"; add_moving: path points
  std::vector<std::pair<Shown, bool>> shown;  ///< show: what, and whether it is shown
};

/// Reads and checks a script file; throws InputError (file, `actions[i]...`, problem).
std::vector<Action> loadScript(const std::string& path);
/// The same from text (`file` names it in errors).
std::vector<Action> parseScript(const std::string& text, const std::string& file);

}  // namespace stride::app::gui
