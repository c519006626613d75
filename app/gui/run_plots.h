#pragma once
// The run's plot window (Dear ImGui): the COM tracking error over time and the MPC solve times, the one at the
// clock's time marked. For the LIP run: the snapshot's series (the same as the renderer's strip chart; zero, the LIP
// is its own reference) and the solve time of every step of the finished plan. For the Digit run: |COM - LIP
// reference| since walking began and every MPC solve so far (15 Hz), from the latest DigitFrame.
#include <optional>
#include <string>
#include <vector>

#include "app/gui/digit_player.h"
#include "planner/mpc/sequential_mpc.h"
#include "render/snapshot.h"

namespace stride::app::gui {

struct RunPlots {
  std::vector<float> tracking_error;  ///< m, FrameSnapshot::tracking_error (samples up to the clock's time)
  double t_first = 0, t_last = 0;     ///< s, the times of its first and last samples
  std::vector<float> solve_ms;        ///< ms, PlanStep::solve_ms of each step of the plan, or each Digit MPC solve
  int step = 0;                       ///< the step (solve) at the clock's time (marked)
  std::string solve_unit = "step";    ///< what solve_ms counts: "step" (LIP plan) or "solve" (Digit)
  std::string error_note;             ///< shown under the tracking error (the LIP's: why it is zero)
};

/// The plots of `plan` at the frame `frame` of its step `step`.
RunPlots runPlots(const PlanResult& plan, const render::FrameSnapshot& frame, int step);
/// The plots of a Digit run at its latest frame (the last solve marked).
RunPlots runPlots(const DigitFrame& frame);
/// What the plots show, in one line (script output): sample counts, time range, maxima, the marked step.
std::string describe(const RunPlots& plots);
/// Draws the window "Run plots" (first placed at the bottom right of the view, whose top-left corner is at
/// (view_x, view_y) pixels and size view_w x view_h); `open` is its close button. Without plots (no run yet) the
/// window says so.
void drawRunPlots(const std::optional<RunPlots>& plots, bool* open, float view_x, float view_y, float view_w,
                  float view_h);

}  // namespace stride::app::gui
