#pragma once
// Executing GUI script actions (script.h), one per frame, through the same functions as the panels. Each action
// prints one line to stdout ("[i] action: result"); a failing action throws InputError naming the script and the
// action. An edit that re-plans the run ends when the re-plan is done (frames are drawn meanwhile), with its outcome.
// play and play_corridor play a clock over several frames, each kScriptFrame of wall time, as the Play buttons do;
// the wall clock is not used, so what a script shows does not depend on the machine's speed. The Digit run is a
// simulation on its worker thread: its run / play / step_run / reset_run wait (drawing frames) until it pauses at
// the target time, exactly; its play is paced by the wall clock, and wait waits wall time.
//
// The runner owns the script and the state of the action under way (the playback left, its frames, a re-plan
// awaited, a screenshot asked for); it drives the window through the same operations as its panels (GuiApp lets it,
// as a friend), in handlers by job, dispatched through a table (action kind -> handler).
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/gui/script.h"

namespace stride::app::gui {

class GuiApp;

class ScriptRunner {
 public:
  /// Loads the script at `path` (empty: none; a bad file throws InputError before any window opens).
  ScriptRunner(GuiApp& app, const std::string& path);
  bool empty() const { return script_.empty(); }
  /// Every action has ended (also without a script).
  bool done() const { return next_action_ >= script_.size(); }
  /// The current action's work for this frame; the next action comes once it has ended.
  void step();
  /// The file a screenshot action asked for in this frame (written at the frame's end), cleared; empty: none.
  std::string takeScreenshot();

 private:
  /// Runs the current action; false while it needs more frames (a run being planned, a play under way).
  bool runAction(const Action& a);
  bool runFileAction(const Action& a);      ///< open, save, save_as, open_recent, save_plan, the file dialog
  bool runCorridorAction(const Action& a);  ///< build_corridor, step, play_corridor
  bool runRunAction(const Action& a);       ///< robot, run, step_run, reset_run, wait
  bool runPlayAction(const Action& a);      ///< play, the LIP run or the Digit run
  bool runViewAction(const Action& a);      ///< preview_time, show, camera, screenshot, undo, redo, the polygon tool
  /// Throws InputError naming the script, the action's index and `problem`.
  [[noreturn]] void failAction(const Action& a, const std::string& problem) const;
  /// The LIP run of run / play / step_run: planned first if there is none; false while it plans.
  bool scriptRunPlanned(const Action& a);
  /// The Digit run of run / play / step_run: `seconds` of simulated time (speed > 0: paced at speed x real time,
  /// 0: as fast as it goes, < 0: the panel's setting), started paused if there is none; false while it simulates.
  bool scriptDigitRun(const Action& a, double seconds, double speed);

  GuiApp& app_;
  std::string path_;
  std::vector<Action> script_;
  size_t next_action_ = 0;
  bool awaiting_replan_ = false;     ///< the current action's edit re-plans the run: it ends when that is done
  std::string pending_screenshot_;   ///< a screenshot action's file, written at the end of the frame
  std::optional<double> play_left_;  ///< play / play_corridor under way: seconds of playback still to go
  int play_frames_ = 0;              ///< frames it has drawn
  std::chrono::steady_clock::time_point play_wall0_;       ///< when it began (wall clock: Digit runs, wait)
  std::pair<double, bool> play_speed_before_{1.0, false};  ///< the Digit run's speed and max before the action
};

}  // namespace stride::app::gui
