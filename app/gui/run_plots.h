#pragma once
// The run's plot window (Dear ImGui): the COM tracking error over time, the snapshot's series (the same as the
// renderer's strip chart; zero for the LIP, its own reference), and the MPC solve time of every step of the plan,
// with the step at the clock's time marked. Its data come from the finished plan and the current frame only.
#include <optional>
#include <string>
#include <vector>

#include "planner/mpc/sequential_mpc.h"
#include "render/snapshot.h"

namespace stride::gui {

struct RunPlots {
  std::vector<float> tracking_error;  ///< m, FrameSnapshot::tracking_error (samples up to the clock's time)
  double t_first = 0, t_last = 0;     ///< s, the times of its first and last samples
  std::vector<float> solve_ms;        ///< ms, PlanStep::solve_ms of each step of the plan
  int step = 0;                       ///< the step at the clock's time (marked)
};

/// The plots of `plan` at the frame `frame` of its step `step`.
RunPlots runPlots(const PlanResult& plan, const FrameSnapshot& frame, int step);
/// What the plots show, in one line (script output): sample counts, time range, maxima, the marked step.
std::string describe(const RunPlots& plots);
/// Draws the window "Run plots" (first placed at the bottom right of the view, whose top-left corner is at
/// (view_x, view_y) pixels and size view_w x view_h); `open` is its close button. Without plots (no run yet) the
/// window says so.
void drawRunPlots(const std::optional<RunPlots>& plots, bool* open, float view_x, float view_y, float view_w,
                  float view_h);

}  // namespace stride::gui
