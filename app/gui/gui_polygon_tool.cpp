// The click-to-place polygon tool of `stride gui` (Tool::DrawPolygon): clicks in the view add vertices to a
// PolygonDraft (drawn in the view, GuiApp::draftOverlay); a click on the first vertex, Enter or Finish adds the
// polygon as one undoable edit (its convex hull, with a message, if the outline is not convex); Escape or Cancel drop
// the draft; Backspace or "Remove last" forget the last vertex. Scripts drive it with polygon_click, polygon_finish
// and polygon_cancel, through the same functions.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

#include "app/gui/gui_app.h"

namespace stride::app::gui {

namespace {

std::string vertices(int n) { return std::to_string(n) + (n == 1 ? " vertex" : " vertices"); }

}  // namespace

std::string GuiApp::draftStatus() const {
  std::string s = "polygon: " + vertices(draft_.size());
  if (draft_.size() >= 3 && !draft_.convex()) s += " (not convex: Finish adds its convex hull)";
  return s + "; click the first vertex, press Enter or Finish to add it, Escape cancels";
}

bool GuiApp::polygonClick(const Vec2& p) {
  tool_ = Tool::DrawPolygon;
  polygon_by_clicks_ = true;
  if (mode_ == ViewMode::Corridor) mode_ = ViewMode::Edit;  // the draft is drawn in the edit and run views
  switch (draft_.click(p, kHandleRadius)) {
    case PolygonDraft::Click::Closes:
      return finishPolygon();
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

bool GuiApp::finishPolygon() {
  try {
    edit(draft_.finish(doc_.scene()), "add polygon");
  } catch (const EditRefused& e) {
    status_ = std::string("add polygon refused: ") + e.what();
    return false;
  }
  draft_.clear();
  return true;
}

void GuiApp::cancelPolygon() {
  if (draft_.empty()) return;
  status_ = "polygon cancelled (" + vertices(draft_.size()) + " dropped)";
  draft_.clear();
}

void GuiApp::polygonKeys() {
  if (tool_ != Tool::DrawPolygon || draft_.empty() || ImGui::GetIO().WantCaptureKeyboard) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false))
    finishPolygon();
  else if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false))
    cancelPolygon();
  else if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Backspace))) {
    draft_.removeLast();
    status_ = draftStatus();
  }
}

void GuiApp::polygonPanel() {
  int by_clicks = polygon_by_clicks_ ? 1 : 0;
  ImGui::RadioButton("regular", &by_clicks, 0);
  ImGui::SameLine();
  ImGui::RadioButton("click its vertices", &by_clicks, 1);
  polygon_by_clicks_ = by_clicks == 1;
  tool_ = polygon_by_clicks_ ? Tool::DrawPolygon : Tool::AddPolygon;
  if (!polygon_by_clicks_) {
    ImGui::InputDouble("radius", &poly_radius_);
    ImGui::SliderInt("sides", &poly_sides_, 3, 12);
    return;
  }
  ImGui::TextDisabled("close: first vertex or Enter; cancel: Esc");
  ImGui::Text("%s%s", vertices(draft_.size()).c_str(),
              draft_.size() >= 3 && !draft_.convex() ? " (not convex: its hull)" : "");
  ImGui::BeginDisabled(draft_.empty());
  if (ImGui::Button("Finish")) finishPolygon();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) cancelPolygon();
  ImGui::SameLine();
  if (ImGui::Button("Remove last")) draft_.removeLast(), status_ = draftStatus();
  ImGui::EndDisabled();
}

}  // namespace stride::app::gui
