#pragma once
// `stride gui`: a GLFW window with Dear ImGui panels around the MuJoCo 3-D view. The view is drawn by the same
// FrameRenderer and SceneModel as the headless pictures (render/view.h), into the window's framebuffer. The panels
// open and save scenes (through the file dialog, file_dialog.h), edit a Document (undoable scene edits; polygons
// also by clicking their vertices, PolygonDraft), build the corridor and step through or play back its construction
// (CorridorStepper), and run the robot through it with a plot window (run_plots.h): the LIP run (LipPlayer: planned
// on a worker thread, then played back) or the Digit run (DigitPlayer: MuJoCo on a worker thread, drawn from its
// latest frame). An edit of the obstacles or the goal mid-run re-plans the rest of the LIP run from the robot's
// position, a moved start restarts it, other edits (and any edit during a Digit run) stop the run (run_edit.h). A
// script (script.h) can drive it frame by frame.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/corridor_stepper.h"
#include "app/gui/digit_run.h"
#include "app/gui/document.h"
#include "app/gui/editor_state.h"
#include "app/gui/file_controller.h"
#include "app/gui/lip_player.h"
#include "app/gui/polygon_tool.h"
#include "app/gui/run_plots.h"
#include "app/gui/script_runner.h"
#include "render/scene_model.h"
#include "render/view.h"

#include <chrono>

struct GLFWwindow;

namespace stride::app::gui {

struct GuiOptions {
  std::string scene;        ///< opened at start (empty: a new scene)
  std::string script;       ///< actions to run, one per frame (empty: none)
  std::string screenshot;   ///< PNG of the whole window after the script (or the first frame without one)
  bool exit_after = false;  ///< quit after the script (and the screenshot)
  int width = 1280, height = 720;  ///< window size (pixels)
};

/// Width of the panel column at the window's left (pixels); the 3-D view takes the rest.
inline constexpr int kPanelWidth = 360;

/// What the view shows.
enum class ViewMode { Edit, Corridor, Run };
/// The robot of the run: the LIP plan played back, or Digit simulated in MuJoCo.
enum class Robot { Lip, Digit };

class GuiApp {
 public:
  /// Opens the window (throws std::runtime_error without a display) and the scene (InputError).
  explicit GuiApp(const GuiOptions& options);
  ~GuiApp();
  GuiApp(const GuiApp&) = delete;
  GuiApp& operator=(const GuiApp&) = delete;
  /// The event loop; returns the exit code (a script error throws InputError naming the script and the action).
  int run();

 private:
  // gui_app.cpp: window, view, mouse
  void frame();
  /// The scene model and renderer for the view, rebuilt when the scene or its corridor changes; the renderer draws
  /// Digit's model in the Digit run.
  void ensureModel();
  void rebuildModel(const Corridor* corridor, long run_revision);
  render::FrameSnapshot currentSnapshot();
  mjrRect viewport() const;
  void handleMouse();
  std::optional<Vec2> mouseGround() const;
  /// mouseGround() while the mouse is over the view (not over a panel, nor outside the window).
  std::optional<Vec2> hoverGround() const;
  void edit(const EditResult& result, const std::string& what);
  void tryEdit(const std::function<EditResult()>& make, const std::string& what);
  void undo();
  void redo();
  /// After an edit, undo or redo (`before`: the scene before it; `what`: the status), mid-run (run_edit.h):
  /// re-plans the LIP run from the robot's position for edits of the obstacles or the goal (replanRun), restarts
  /// it from a moved start, else stops it (sceneChanged); a Digit run the same way (digitSceneEdited).
  void sceneEdited(const Scene& before, const std::string& what);
  /// Drops the corridor and the run, back to the edit view.
  void sceneChanged();
  /// Starts re-planning the rest of the run on the current scene (LipPlayer::replan); the view shows the run.
  void replanRun();
  /// Collects the worker's results (call once per frame): the plan's status, a re-plan's outcome (a failed one
  /// stops the run) in the status line.
  void pollPlayer();
  /// The corridor the 3-D view includes (nullptr: none): the built one, or a re-planned run's.
  const Corridor* shownCorridor() const;
  void buildCorridor();
  /// The options the corridor is built with: the panel's, with the Digit run's safety margin (0 for the LIP).
  CorridorPipelineOptions corridorOptions() const;
  /// The stepper holds a corridor built with corridorOptions()' safety margin.
  bool corridorCurrent() const;
  /// Starts the run of the chosen robot (building the corridor if needed); the LIP's is planned, Digit's plays.
  void startRun();
  /// Starts the Digit run on the corridor (built with corridorOptions() if needed), playing or paused; a failure
  /// (no corridor, the model cannot be loaded) is in the status line and no run starts.
  void startDigitRun(bool paused);
  /// Chooses the run's robot; another robot drops the current run.
  void setRobot(Robot robot);
  /// An edit during a Digit run (run_edit.h): obstacles and the goal re-plan the run from Digit's COM
  /// (DigitRunController::replan), a moved start restarts it, the robot radius or the workspace stop it.
  void digitSceneEdited(const Scene& before, const std::string& what);
  void takeScreenshot(const std::string& path);
  /// A click of the polygon tool at p (selects drawing by clicks; the corridor view goes back to the edit view).
  bool polygonClick(const Vec2& p);
  // gui_panels.cpp: ImGui panels
  void drawPanels();
  void editPanel();
  void corridorPanel();
  void runPanel();
  void viewPanel();
  void movingPanel();
  /// The run's plot window, when shown.
  void plotWindow();
  /// What the plot window shows: the run's plots at the clock's time; nullopt without a run.
  std::optional<RunPlots> currentRunPlots() const;
  /// After the document was replaced (FileController: a file opened, or New): drops the corridor and the run; an
  /// opened file also clears the selection, the preview time and the camera's orbit.
  void documentReplaced(bool opened);
  /// The show_... flag that `show` sets.
  bool& shownFlag(Shown s);

  GuiOptions options_;
  GLFWwindow* window_ = nullptr;
  Document doc_;
  CorridorStepper stepper_;
  LipPlayer player_;
  Robot robot_ = Robot::Lip;
  ViewMode mode_ = ViewMode::Edit;

  // the view: rebuilt when the scene or what it includes changes
  std::unique_ptr<render::SceneModel> model_;
  std::unique_ptr<render::FrameRenderer> renderer_;
  long model_revision_ = -1;
  const Corridor* model_corridor_ = nullptr;
  long model_run_revision_ = -1;  ///< LipPlayer::revision() when the model holds the player's corridor
  const mjModel* renderer_robot_ = nullptr;  ///< the robot model the renderer draws (Digit's, in its run)
  render::ViewOptions view_;
  bool follow_camera_ = false;
  bool show_polytopes_ = true, show_paths_ = true, show_footsteps_ = true, show_predictions_ = true, show_hud_ = true,
       show_chart_ = false, show_plots_ = false;

  // editing state (editor_state.h)
  Tool tool_ = Tool::Select;
  Selection sel_;
  Drag drag_;
  ToolFields fields_;
  double preview_t_ = 0;      ///< s: the edit view shows moving obstacles at this time
  double last_mouse_x_ = 0, last_mouse_y_ = 0;
  std::string status_;  ///< the last message for the user (edits refused, files saved, ...)
  std::string replan_edit_;  ///< the status of the edit whose re-plan runs (its outcome is appended)
  DigitRunController digit_{status_};
  PolygonTool polygons_{doc_, status_, [this](const EditResult& r, const std::string& what) { edit(r, what); }};

  // planner parameters
  CorridorPipelineOptions corridor_options_;
  SequentialMpcOptions mpc_options_;
  CorridorTiming run_corridor_timing_;  ///< of the run's first corridor (save_plan)
  int solver_index_ = 0;  ///< 0 fast, 1 ipopt

  FileController files_{doc_, status_, [this](bool opened) { documentReplaced(opened); }};

  bool screenshot_done_ = false;  ///< the options' screenshot was taken
  bool quit_ = false;
  long frames_ = 0;
  std::chrono::steady_clock::time_point last_frame_;
  ScriptRunner script_;  ///< last: it drives the members above
  friend class ScriptRunner;
};

}  // namespace stride::app::gui
