// The view's mouse (GuiApp): the ground point under the cursor; the tools' clicks (select, add a rectangle or a
// polygon, draw a polygon, set the start or the goal, add a moving obstacle and its path points); dragging an
// obstacle, a vertex or a path point; Ctrl + drag during a Digit run, a push of its torso; the camera's orbit, pan
// and zoom.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <optional>

#include "app/gui/gui_app.h"
#include "app/gui/run_edit.h"
#include "app/gui/view_camera.h"

namespace stride::app::gui {

std::optional<Vec2> GuiApp::mouseGround() const {
  if (!renderer_) return std::nullopt;
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  double mx = 0, my = 0;
  glfwGetCursorPos(window_, &mx, &my);
  const double sx = static_cast<double>(fw) / std::max(1, ww), sy = static_cast<double>(fh) / std::max(1, wh);
  const mjrRect vp = viewport();
  return groundPoint(renderer_->lastCamera(), model_->model()->vis.global.fovy, vp.width, vp.height,
                     mx * sx - vp.left, my * sy - (fh - vp.bottom - vp.height));
}

std::optional<Vec2> GuiApp::hoverGround() const {
  if (ImGui::GetIO().WantCaptureMouse || !glfwGetWindowAttrib(window_, GLFW_HOVERED)) return std::nullopt;
  double mx = 0, my = 0;
  glfwGetCursorPos(window_, &mx, &my);
  int ww = 1, wh = 1;
  glfwGetWindowSize(window_, &ww, &wh);
  if (mx < kPanelWidth || mx >= ww || my < 0 || my >= wh) return std::nullopt;
  return mouseGround();
}

void GuiApp::handleMouse() {
  ImGuiIO& io = ImGui::GetIO();
  double mx = 0, my = 0;
  glfwGetCursorPos(window_, &mx, &my);
  const double dx = mx - last_mouse_x_, dy = my - last_mouse_y_;
  last_mouse_x_ = mx, last_mouse_y_ = my;
  if (drag_.active) {
    if (auto p = mouseGround()) drag_.to = *p;
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      drag_.active = false;
      const Vec2 delta = drag_.to - drag_.from, to = drag_.to;
      if (delta.norm() > 1e-6) {
        const bool moving = drag_.kind == DragKind::PathPoint || drag_.kind == DragKind::MovingPath;
        const int i = moving ? sel_.moving : sel_.obstacle, k = drag_.index;
        const std::string n = std::to_string(i);
        if (drag_.kind == DragKind::Obstacle)
          tryEdit([&] { return moveObstacle(doc_.scene(), i, delta); }, "move obstacle " + n);
        else if (drag_.kind == DragKind::Vertex)
          tryEdit([&] { return dragVertex(doc_.scene(), i, k, to); },
                  "drag vertex " + std::to_string(k) + " of obstacle " + n);
        else if (drag_.kind == DragKind::PathPoint)
          tryEdit([&] { return moveMovingPoint(doc_.scene(), i, k, to); },
                  "move path point " + std::to_string(k) + " of moving obstacle " + n);
        else if (drag_.kind == DragKind::MovingPath)
          tryEdit([&] { return moveMoving(doc_.scene(), i, delta); }, "move the path of moving obstacle " + n);
        else if (drag_.kind == DragKind::Push && digit_.pushable())
          digit_.pushByDrag(delta);
      }
      drag_.kind = DragKind::None;
    }
    return;
  }
  if (io.WantCaptureMouse || !renderer_) return;
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const auto p = mouseGround();
    if (!p) return;
    const Scene& s = doc_.scene();
    auto startDrag = [&](DragKind kind, int index) {
      drag_.active = true, drag_.kind = kind, drag_.index = index, drag_.from = drag_.to = *p;
    };
    if (mode_ == ViewMode::Run && io.KeyCtrl && digit_.pushable()) {  // Ctrl + drag: push Digit's torso
      startDrag(DragKind::Push, -1);
      return;
    }
    auto nearest = [&](const std::vector<Vec2>& pts) {
      int best = -1;
      double bd = kHandleRadius;
      for (int k = 0; k < static_cast<int>(pts.size()); ++k)
        if ((pts[k] - *p).norm() <= bd) bd = (pts[k] - *p).norm(), best = k;
      return best;
    };
    switch (tool_) {
      case Tool::Select: {
        // In the run view only static obstacles are picked and dragged (their edits re-plan the run).
        const bool run_view = mode_ == ViewMode::Run;
        if (!run_view) mode_ = ViewMode::Edit;
        // a handle of the selection first: a vertex of the static obstacle, a path point of the moving one
        if (sel_.obstacle >= 0) {
          const int k = nearest(s.static_obstacles[sel_.obstacle].vertices);
          if (k >= 0) {
            startDrag(DragKind::Vertex, k);
            break;
          }
        }
        if (sel_.moving >= 0 && !run_view) {
          std::vector<Vec2> pts;
          for (const PathPoint& pp : s.moving_obstacles[sel_.moving].path) pts.push_back(pp.p);
          const int k = nearest(pts);
          if (k >= 0) {
            startDrag(DragKind::PathPoint, k);
            break;
          }
        }
        sel_.obstacle = obstacleAt(s, *p);
        sel_.moving = sel_.obstacle >= 0 || run_view ? -1 : movingAt(s, *p, preview_t_);
        if (sel_.obstacle >= 0) startDrag(DragKind::Obstacle, sel_.obstacle);
        if (sel_.moving >= 0) startDrag(DragKind::MovingPath, sel_.moving);  // its ellipse drags the whole path
        break;
      }
      case Tool::AddRectangle:
        tryEdit([&] { return addRectangle(s, *p, fields_.rect_size); }, "add rectangle");
        break;
      case Tool::AddPolygon:
        tryEdit([&] { return addRegularPolygon(s, *p, polygons_.radius(), polygons_.sides()); }, "add polygon");
        break;
      case Tool::DrawPolygon:
        polygonClick(*p);
        break;
      case Tool::SetStart:
        tryEdit([&] { return setStart(s, *p); }, "set start");
        break;
      case Tool::SetGoal:
        tryEdit([&] { return setGoal(s, *p); }, "set goal");
        break;
      case Tool::AddMoving: {
        const size_t before = s.moving_obstacles.size();
        tryEdit([&] { return addMoving(s, fields_.moving_axes, {*p}, fields_.moving_speed); }, "add moving obstacle");
        if (doc_.scene().moving_obstacles.size() > before) {
          sel_.moving = static_cast<int>(before), sel_.obstacle = -1;
          tool_ = Tool::AddPathPoint;  // the next clicks add its path
        }
        break;
      }
      case Tool::AddPathPoint:
        if (sel_.moving < 0) {
          status_ = "select a moving obstacle first (or add one)";
          break;
        }
        {
          // on a segment of its path: a point inserted there; elsewhere: appended, reached at the panel's speed
          const int i = sel_.moving, before = movingSegmentAt(s, i, *p, kHandleRadius);
          const double v = fields_.moving_speed;
          const std::string n = std::to_string(i);
          if (before > 0)
            tryEdit([&] { return insertMovingPoint(s, i, before, *p); }, "insert path point into moving obstacle " + n);
          else
            tryEdit([&] { return addMovingPoint(s, i, *p, v); }, "add path point to moving obstacle " + n);
        }
        break;
    }
  }
  const bool orbiting = ImGui::IsMouseDown(ImGuiMouseButton_Right) && !io.KeyShift;
  const bool panning = ImGui::IsMouseDown(ImGuiMouseButton_Middle) ||
                       (ImGui::IsMouseDown(ImGuiMouseButton_Right) && io.KeyShift);
  if ((orbiting || panning || io.MouseWheel != 0) && !view_.orbit) view_.orbit = renderer_->lastCamera();
  if (orbiting) orbit(*view_.orbit, dx, dy);
  if (panning) pan(*view_.orbit, dx, dy, viewport().height, model_->model()->vis.global.fovy);
  if (io.MouseWheel != 0) zoom(*view_.orbit, io.MouseWheel);
}

bool GuiApp::polygonClick(const Vec2& p) {
  tool_ = Tool::DrawPolygon;
  if (mode_ == ViewMode::Corridor) mode_ = ViewMode::Edit;  // the draft is drawn in the edit and run views
  return polygons_.click(p);
}

}  // namespace stride::app::gui
