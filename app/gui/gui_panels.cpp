// The ImGui panels of `stride gui`: scene editing, moving obstacles, corridor step-through, run, view; the run's plot
// window. (The File menu and panel: file_controller.h.)
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

#include "app/gui/gui_app.h"

namespace stride::app::gui {
namespace {

ImVec4 statusColor(PlanStatus s) {
  return s == PlanStatus::Reached ? ImVec4(0.3f, 0.9f, 0.3f, 1) : ImVec4(1.0f, 0.35f, 0.3f, 1);
}

}  // namespace

void GuiApp::editPanel() {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Scene& s = doc_.scene();
  ImGui::BeginDisabled(!doc_.canUndo());
  if (ImGui::Button("Undo")) undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!doc_.canRedo());
  if (ImGui::Button("Redo")) redo();
  ImGui::EndDisabled();
  ImGui::Text("Left click in the view:");
  // one button for both polygon tools (regular at the click, or by clicking its vertices: PolygonTool::panel)
  int tool = static_cast<int>(tool_ == Tool::DrawPolygon ? Tool::AddPolygon : tool_);
  ImGui::RadioButton("select / drag", &tool, 0);
  ImGui::SameLine();
  ImGui::RadioButton("start", &tool, 3);
  ImGui::SameLine();
  ImGui::RadioButton("goal", &tool, 4);
  ImGui::RadioButton("add rectangle", &tool, 1);
  ImGui::SameLine();
  ImGui::RadioButton("add polygon", &tool, 2);
  ImGui::RadioButton("add moving", &tool, 5);
  ImGui::SameLine();
  ImGui::RadioButton("add path point", &tool, 6);
  tool_ = static_cast<Tool>(tool);
  if (tool_ == Tool::Select) ImGui::TextDisabled("drag the orange handles: vertices / path points");
  if (tool_ == Tool::AddRectangle)
    ImGui::InputDouble("width", &fields_.rect_size.x()), ImGui::InputDouble("depth", &fields_.rect_size.y());
  if (tool_ == Tool::AddPolygon) {
    polygons_.panel();
    tool_ = polygons_.drawing() ? Tool::DrawPolygon : Tool::AddPolygon;
  }
  if (tool_ != Tool::DrawPolygon) polygons_.cancel();  // another tool drops the polygon being drawn
  ImGui::Text("%zu static obstacles; selected: %s", s.static_obstacles.size(),
              sel_.obstacle >= 0 ? std::to_string(sel_.obstacle).c_str() : "none");
  ImGui::BeginDisabled(sel_.obstacle < 0);
  if (ImGui::Button("Delete") || (sel_.obstacle >= 0 && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false) &&
                                  !ImGui::GetIO().WantCaptureKeyboard)) {
    const int i = sel_.obstacle;
    sel_.obstacle = -1;
    tryEdit([&] { return deleteObstacle(doc_.scene(), i); }, "delete obstacle " + std::to_string(i));
  }
  ImGui::SameLine();
  if (ImGui::Button("Duplicate")) {
    const int i = sel_.obstacle;
    tryEdit([&] { return duplicateObstacle(doc_.scene(), i, Vec2(0.5, 0.5)); },
            "duplicate obstacle " + std::to_string(i));
    if (status_.rfind("duplicate", 0) == 0 && status_.find("refused") == std::string::npos)
      sel_.obstacle = static_cast<int>(doc_.scene().static_obstacles.size()) - 1;
  }
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("deg", &fields_.rotate_degrees, 0, 0, "%.1f");
  ImGui::SameLine();
  if (ImGui::Button("Rotate")) {
    const int i = sel_.obstacle;
    const double d = fields_.rotate_degrees;
    tryEdit([&] { return rotateObstacle(doc_.scene(), i, d); }, "rotate obstacle " + std::to_string(i));
  }
  ImGui::EndDisabled();
  double radius = s.robot_radius;
  if (ImGui::InputDouble("robot radius", &radius, 0.05, 0.1, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue))
    tryEdit([&] { return setRobotRadius(doc_.scene(), radius); }, "robot radius");
  double ws[4] = {s.workspace.min.x(), s.workspace.min.y(), s.workspace.max.x(), s.workspace.max.y()};
  if (ImGui::InputScalarN("workspace", ImGuiDataType_Double, ws, 4, nullptr, nullptr, "%.2f",
                          ImGuiInputTextFlags_EnterReturnsTrue))
    tryEdit([&] { return setWorkspace(doc_.scene(), Box2{{ws[0], ws[1]}, {ws[2], ws[3]}}); }, "workspace");
  ImGui::TextDisabled("start (%.2f, %.2f)  goal (%.2f, %.2f)", s.start.x(), s.start.y(), s.goal.x(), s.goal.y());
}

void GuiApp::movingPanel() {
  if (!ImGui::CollapsingHeader("Moving obstacles", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Scene& s = doc_.scene();
  double end = 10;
  for (const MovingObstacle& m : s.moving_obstacles) end = std::max(end, 2 * m.path.back().t);
  float t = static_cast<float>(preview_t_);
  if (ImGui::SliderFloat("preview t (s)", &t, 0, static_cast<float>(end), "%.2f"))
    preview_t_ = t, mode_ = mode_ == ViewMode::Run ? mode_ : ViewMode::Edit;
  ImGui::InputScalarN("new semi-axes", ImGuiDataType_Double, fields_.moving_axes.data(), 2, nullptr, nullptr, "%.2f");
  ImGui::InputDouble("speed (m/s)", &fields_.moving_speed, 0.1, 0.5, "%.2f");
  ImGui::Text("%zu moving obstacles; selected: %s", s.moving_obstacles.size(),
              sel_.moving >= 0 ? std::to_string(sel_.moving).c_str() : "none");
  if (sel_.moving < 0) return;
  const int i = sel_.moving;
  const std::string n = std::to_string(i);
  const MovingObstacle& m = s.moving_obstacles[i];
  double axes[2] = {m.semi_axes.x(), m.semi_axes.y()};
  if (ImGui::InputScalarN("semi-axes", ImGuiDataType_Double, axes, 2, nullptr, nullptr, "%.2f",
                          ImGuiInputTextFlags_EnterReturnsTrue))
    tryEdit([&] { return setMovingSemiAxes(doc_.scene(), i, Vec2(axes[0], axes[1])); }, "semi-axes of moving " + n);
  int loop = static_cast<int>(m.loop);
  if (ImGui::Combo("loop", &loop, "once\0repeat\0pingpong\0"))
    tryEdit([&] { return setMovingLoop(doc_.scene(), i, static_cast<LoopMode>(loop)); }, "loop of moving " + n);
  if (ImGui::Button("Constant speed")) {
    const double v = fields_.moving_speed;
    tryEdit([&] { return setMovingSpeed(doc_.scene(), i, v); }, "times of moving " + n + " from the speed");
  }
  ImGui::SameLine();
  const bool delete_key = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false) &&
                          !ImGui::GetIO().WantCaptureKeyboard;
  if (ImGui::Button("Delete moving") || delete_key) {
    sel_.moving = -1;
    tryEdit([&] { return deleteMoving(doc_.scene(), i); }, "delete moving obstacle " + n);
    return;
  }
  for (int k = 0; k < static_cast<int>(m.path.size()); ++k) {
    ImGui::PushID(k);
    double tk = m.path[k].t;
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputDouble("##t", &tk, 0, 0, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue)) {
      std::vector<double> times;
      for (const PathPoint& pp : m.path) times.push_back(pp.t);
      times[k] = tk;
      tryEdit([&] { return setMovingTimes(doc_.scene(), i, times); }, "times of moving " + n);
    }
    ImGui::SameLine();
    double yaw_deg = m.path[k].yaw * 180 / M_PI;
    ImGui::SetNextItemWidth(60);
    if (ImGui::InputDouble("deg##yaw", &yaw_deg, 0, 0, "%.0f", ImGuiInputTextFlags_EnterReturnsTrue)) {
      const double yaw = yaw_deg * M_PI / 180;
      tryEdit([&] { return setMovingYaw(doc_.scene(), i, k, yaw); }, "yaw of path point " + std::to_string(k));
    }
    ImGui::SameLine();
    ImGui::Text("s  (%.2f, %.2f)", m.path[k].p.x(), m.path[k].p.y());
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) {
      tryEdit([&] { return deleteMovingPoint(doc_.scene(), i, k); }, "delete path point " + std::to_string(k));
      ImGui::PopID();
      break;
    }
    ImGui::PopID();
  }
}

void GuiApp::corridorPanel() {
  if (!ImGui::CollapsingHeader("Corridor (Algorithm 1)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int method = corridor_options_.seed_path.method == SeedPathMethod::ThetaStar ? 1 : 0;
  if (ImGui::Combo("seed path", &method, "RRT* (the paper's)\0Theta* (grid, complete)\0"))
    corridor_options_.seed_path.method = method == 1 ? SeedPathMethod::ThetaStar : SeedPathMethod::RrtStar;
  int seed = static_cast<int>(corridor_options_.seed_path.seed);
  if (ImGui::InputInt("RRT* seed", &seed)) corridor_options_.seed_path.seed = static_cast<unsigned>(std::max(0, seed));
  ImGui::InputInt("RRT* iterations", &corridor_options_.seed_path.iterations);
  ImGui::InputDouble("min overlap (m)", &corridor_options_.corridor.min_overlap_radius, 0.01, 0.1, "%.3f");
  if (ImGui::Button("Build corridor")) buildCorridor();
  if (!stepper_.built()) return;
  ImGui::SameLine();
  if (ImGui::Button("<")) stepper_.previous(), mode_ = ViewMode::Corridor;
  ImGui::SameLine();
  if (ImGui::Button(">")) stepper_.next(), mode_ = ViewMode::Corridor;
  ImGui::SameLine();
  if (ImGui::Button(stepper_.playing() ? "Pause##corridor" : "Play##corridor")) {
    mode_ = ViewMode::Corridor;
    if (stepper_.playing()) stepper_.pause();
    else stepper_.play();
  }
  float rate = static_cast<float>(stepper_.rate);
  if (ImGui::SliderFloat("events/s", &rate, 1.0f, 100.0f, "%.0f", ImGuiSliderFlags_Logarithmic)) stepper_.rate = rate;
  int ev = stepper_.current();
  if (ImGui::SliderInt("event", &ev, 0, std::max(0, stepper_.events() - 1)))
    stepper_.show(ev), mode_ = ViewMode::Corridor;
  ImGui::Text("event %d of %d: %s", stepper_.current() + 1, stepper_.events(), stepper_.eventType().c_str());
  ImGui::TextWrapped("%s", stepper_.eventStep().c_str());
  if (stepper_.ok())
    ImGui::Text("corridor: %d polytopes", stepper_.corridor().size());
  else
    ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "no corridor: %s", stepper_.reason().c_str());
}

void GuiApp::runPanel() {
  if (!ImGui::CollapsingHeader("Run (sequential MPC)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int robot = static_cast<int>(robot_);
  if (ImGui::Combo("robot", &robot, "LIP (planned, played back)\0Digit (MuJoCo, OSC-QP)\0"))
    setRobot(static_cast<Robot>(robot));
  ImGui::Combo("solver", &solver_index_, "fast\0ipopt\0");
  if (ImGui::Button(robot_ == Robot::Digit ? "Start run" : "Plan run")) startRun();
  ImGui::SameLine();
  ImGui::Checkbox("plots window", &show_plots_);
  if (robot_ == Robot::Digit) {
    bool shown = false;
    if (digit_.panel(shown, doc_.path().empty() ? doc_.scene().name : doc_.path())) startDigitRun(true);
    if (shown) mode_ = ViewMode::Run;
    return;
  }
  if (player_.planning()) {
    ImGui::SameLine();
    ImGui::TextUnformatted(player_.replanning() ? "re-planning ..." : "planning ...");
  }
  if (!player_.error().empty()) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "failed: %s", player_.error().c_str());
  if (!player_.ready()) return;
  if (ImGui::Button(player_.playing() ? "Pause" : "Play")) {
    mode_ = ViewMode::Run;
    if (player_.playing()) player_.pause();
    else {
      if (player_.time() >= player_.duration()) player_.reset();
      player_.play();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Step")) player_.step(), mode_ = ViewMode::Run;
  ImGui::SameLine();
  if (ImGui::Button("Reset")) player_.reset(), mode_ = ViewMode::Run;
  float speed = static_cast<float>(player_.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 10.0f, "%.1fx", ImGuiSliderFlags_Logarithmic)) player_.speed = speed;
  float t = static_cast<float>(player_.time());
  if (ImGui::SliderFloat("time (s)", &t, 0, static_cast<float>(player_.duration()), "%.2f"))
    player_.advance(t - player_.time()), mode_ = ViewMode::Run;
  const PlanResult& plan = player_.plan();
  ImGui::TextColored(statusColor(plan.status), "STATUS: %s", toString(plan.status));
  if (!plan.reason.empty()) ImGui::TextWrapped("%s", plan.reason.c_str());
  ImGui::Text("%zu steps, %.2f m, %.1f s", plan.steps.size(), plan.distance, player_.duration());
  if (!plan.replans.empty())
    ImGui::Text("%zu re-plans, the last at t = %.2f s (%d polytopes)", plan.replans.size(), plan.replans.back().t,
                plan.replans.back().polytopes);
  if (!plan.steps.empty()) {
    const int k = std::min<int>(static_cast<int>(plan.steps.size()) - 1,
                                static_cast<int>(player_.time() / mpc_options_.lip.T));
    ImGui::Text("MPC solve at step %d: %.2f ms", k, plan.steps[k].solve_ms);
  }
}

void GuiApp::viewPanel() {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (ImGui::Button("Top")) follow_camera_ = false, view_.orbit.reset();
  ImGui::SameLine();
  if (ImGui::Button("Follow")) follow_camera_ = true, view_.orbit.reset();
  ImGui::SameLine();
  ImGui::TextDisabled(view_.orbit ? "(mouse camera)" : "");
  ImGui::TextDisabled("right drag: orbit, middle/shift+right: pan, wheel: zoom");
  ImGui::Checkbox("polytopes", &show_polytopes_);
  ImGui::SameLine();
  ImGui::Checkbox("paths", &show_paths_);
  ImGui::SameLine();
  ImGui::Checkbox("footsteps", &show_footsteps_);
  ImGui::Checkbox("predictions", &show_predictions_);
  ImGui::SameLine();
  ImGui::Checkbox("HUD", &show_hud_);
  ImGui::SameLine();
  ImGui::Checkbox("error chart", &show_chart_);
}

std::optional<RunPlots> GuiApp::currentRunPlots() const {
  if (digit_.active()) return runPlots(digit_.frame());
  if (!player_.ready()) return std::nullopt;
  return runPlots(player_.plan(), player_.snapshot(), player_.plan().steps.empty() ? 0 : player_.currentStep());
}

void GuiApp::plotWindow() {
  if (!show_plots_) return;
  const mjrRect vp = viewport();
  const ImGuiIO& io = ImGui::GetIO();
  drawRunPlots(currentRunPlots(), &show_plots_, static_cast<float>(vp.left) / io.DisplayFramebufferScale.x, 0,
               static_cast<float>(vp.width) / io.DisplayFramebufferScale.x, io.DisplaySize.y);
}

void GuiApp::drawPanels() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && !io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(GLFW_KEY_Z, false) && doc_.canUndo()) undo();
    if (ImGui::IsKeyPressed(GLFW_KEY_Y, false) && doc_.canRedo()) redo();
  }
  polygons_.keys();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kPanelWidth), io.DisplaySize.y));
  ImGui::Begin(
      "stride", nullptr,
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_MenuBar);
  files_.menuBar();
  files_.panel();
  editPanel();
  movingPanel();
  corridorPanel();
  runPanel();
  viewPanel();
  ImGui::Separator();
  ImGui::TextWrapped("%s", status_.c_str());
  files_.popups();
  ImGui::End();
  plotWindow();
}

bool& GuiApp::shownFlag(Shown s) {
  switch (s) {
    case Shown::Polytopes: return show_polytopes_;
    case Shown::Paths: return show_paths_;
    case Shown::Footsteps: return show_footsteps_;
    case Shown::Predictions: return show_predictions_;
    case Shown::Hud: return show_hud_;
    case Shown::Chart: return show_chart_;
    case Shown::Plots: return show_plots_;
  }
  return show_plots_;
}

}  // namespace stride::app::gui
