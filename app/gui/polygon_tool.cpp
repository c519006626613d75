#include "app/gui/polygon_tool.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

#include "app/gui/overlay_style.h"
#include "planner/geometry/polygon.h"

namespace stride::app::gui {

namespace {

std::string vertices(int n) { return std::to_string(n) + (n == 1 ? " vertex" : " vertices"); }

}  // namespace

PolygonTool::PolygonTool(const Document& doc, std::string& status, Edit edit)
    : doc_(doc), status_(status), edit_(std::move(edit)) {}

std::string PolygonTool::draftStatus() const {
  std::string s = "polygon: " + vertices(draft_.size());
  if (draft_.size() >= 3 && !draft_.convex()) s += " (not convex: Finish adds its convex hull)";
  return s + "; click the first vertex, press Enter or Finish to add it, Escape cancels";
}

bool PolygonTool::click(const Vec2& p) {
  by_clicks_ = true;
  switch (draft_.click(p, kHandleRadius)) {
    case PolygonDraft::Click::Closes:
      return finish();
    case PolygonDraft::Click::Duplicate: {
      char buf[96];
      std::snprintf(buf, sizeof buf, "polygon: (%.2f, %.2f) is a vertex already; ", p.x(), p.y());
      status_ = buf + draftStatus();
      return true;
    }
    case PolygonDraft::Click::Added:
      status_ = draftStatus();
      return true;
  }
  return true;
}

bool PolygonTool::finish() {
  try {
    edit_(draft_.finish(doc_.scene()), "add polygon");
  } catch (const EditRefused& e) {
    status_ = std::string("add polygon refused: ") + e.what();
    return false;
  }
  draft_.clear();
  return true;
}

void PolygonTool::cancel() {
  if (draft_.empty()) return;
  status_ = "polygon cancelled (" + vertices(draft_.size()) + " dropped)";
  draft_.clear();
}

void PolygonTool::keys() {
  if (!by_clicks_ || draft_.empty() || ImGui::GetIO().WantCaptureKeyboard) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false))
    finish();
  else if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false))
    cancel();
  else if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Backspace))) {
    draft_.removeLast();
    status_ = draftStatus();
  }
}

void PolygonTool::panel() {
  int by_clicks = by_clicks_ ? 1 : 0;
  ImGui::RadioButton("regular", &by_clicks, 0);
  ImGui::SameLine();
  ImGui::RadioButton("click its vertices", &by_clicks, 1);
  by_clicks_ = by_clicks == 1;
  if (!by_clicks_) {
    ImGui::InputDouble("radius", &radius_);
    ImGui::SliderInt("sides", &sides_, 3, 12);
    return;
  }
  ImGui::TextDisabled("close: first vertex or Enter; cancel: Esc");
  ImGui::Text("%s%s", vertices(draft_.size()).c_str(),
              draft_.size() >= 3 && !draft_.convex() ? " (not convex: its hull)" : "");
  ImGui::BeginDisabled(draft_.empty());
  if (ImGui::Button("Finish")) finish();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) cancel();
  ImGui::SameLine();
  if (ImGui::Button("Remove last")) draft_.removeLast(), status_ = draftStatus();
  ImGui::EndDisabled();
}

void PolygonTool::overlay(render::FrameSnapshot& snap, const std::optional<Vec2>& hover) const {
  if (!by_clicks_ || draft_.empty()) return;
  const std::vector<Vec2>& v = draft_.vertices();
  const bool closes = hover && (*hover - v.front()).norm() <= kHandleRadius;
  std::vector<Vec2> next = v;  // the outline with the hovered point as the next vertex (as clicked when it closes)
  if (hover && !closes) next.push_back(*hover);
  if (next.size() >= 2) snap.polylines.push_back(outline(next, kDragRgba, "draft_outline"));
  render::OverlayPolyline clicked = outline(v, kSelectedRgba, "draft");
  clicked.closed = false;
  if (v.size() >= 2) snap.polylines.push_back(std::move(clicked));
  if (v.size() >= 3 && !draft_.convex()) {
    render::OverlayPolyline hull = outline(convexHull(v), kHullRgba, "draft_hull");
    hull.width = 0.02;
    snap.polylines.push_back(std::move(hull));
  }
  // the first vertex shows where a click closes the outline; brighter when the mouse is there
  std::array<float, 4> close_rgba = kCloseRgba;
  if (closes) close_rgba[3] = 0.8f;
  snap.discs.push_back({v.front(), kHandleRadius, true, close_rgba, 0.825, "draft_close"});
  for (const Vec2& p : v) snap.discs.push_back({p, 0.08, true, kHandleRgba, 0.83, "draft_vertex"});
}

}  // namespace stride::app::gui
