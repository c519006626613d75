#pragma once
// Snapshots of a running Digit simulation for the renderer: the robot's pose (drawn from the Digit model through
// FrameRenderer::setRobotModel), the COM path so far, the feet and the swing target, the tracking-error chart and
// a HUD. Reads the simulation; never changes it.
#include <string>

#include "control/sim/digit_simulation.h"
#include "render/snapshot.h"

namespace stride::render {

/// `title` heads the HUD (e.g. the command). The chart shows |COM - LIP reference| over the last `chart_window` s.
FrameSnapshot digitSnapshot(const control::DigitSimulation& sim, const std::string& title,
                            double chart_window = 10.0);

}  // namespace stride::render
