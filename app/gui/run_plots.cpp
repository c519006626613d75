#include "app/gui/run_plots.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace stride::app::gui {
namespace {

int argMax(const std::vector<float>& v) {
  return v.empty() ? -1 : static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin());
}

float maxOf(const std::vector<float>& v) { return v.empty() ? 0.0f : v[argMax(v)]; }

/// A vertical line over the last item (a PlotLines graph of n values) at value index i.
void markIndex(int i, int n) {
  if (n < 2 || i < 0) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const ImVec2 pad = ImGui::GetStyle().FramePadding;
  const float x = lo.x + pad.x + (hi.x - lo.x - 2 * pad.x) * static_cast<float>(i) / static_cast<float>(n - 1);
  ImGui::GetWindowDrawList()->AddLine(ImVec2(x, lo.y + pad.y), ImVec2(x, hi.y - pad.y), IM_COL32(255, 140, 25, 255),
                                      2.0f);
}

}  // namespace

RunPlots runPlots(const PlanResult& plan, const render::FrameSnapshot& frame, int step) {
  RunPlots p;
  p.tracking_error = frame.tracking_error;
  if (!frame.tracking_error_t.empty()) {
    p.t_first = frame.tracking_error_t.front();
    p.t_last = frame.tracking_error_t.back();
  }
  for (const PlanStep& s : plan.steps) p.solve_ms.push_back(static_cast<float>(s.solve_ms));
  p.step = step;
  p.error_note = "zero: the LIP is its own reference";
  return p;
}

RunPlots runPlots(const DigitFrame& frame) {
  RunPlots p;
  p.tracking_error = frame.error;
  if (!frame.error_t.empty()) {
    p.t_first = frame.error_t.front();
    p.t_last = frame.error_t.back();
  }
  p.solve_ms = frame.solve_ms;
  p.step = static_cast<int>(frame.solve_ms.size()) - 1;
  p.solve_unit = "solve";
  return p;
}

std::string describe(const RunPlots& p) {
  char buf[256];
  const int worst = argMax(p.solve_ms);
  std::snprintf(buf, sizeof buf,
                "tracking error: %zu samples, t = %.2f .. %.2f s, max %.3f m; MPC solve time: %zu %ss, max %.3f ms "
                "at %s %d, %s %d marked",
                p.tracking_error.size(), p.t_first, p.t_last, maxOf(p.tracking_error), p.solve_ms.size(),
                p.solve_unit.c_str(), maxOf(p.solve_ms), p.solve_unit.c_str(), worst, p.solve_unit.c_str(), p.step);
  return buf;
}

void drawRunPlots(const std::optional<RunPlots>& plots, bool* open, float view_x, float view_y, float view_w,
                  float view_h) {
  const float w = std::clamp(view_w - 20, 200.0f, 440.0f), h = 250;
  ImGui::SetNextWindowPos(ImVec2(view_x + view_w - w - 10, view_y + view_h - h - 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Run plots", open)) {
    ImGui::End();
    return;
  }
  if (!plots) {
    ImGui::TextDisabled("no run yet: Plan run in the panel");
    ImGui::End();
    return;
  }
  const RunPlots& p = *plots;
  // PlotLines takes its size as given (no "-1: to the right edge")
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 graph(avail.x, std::max(40.0f, (avail.y - 4 * ImGui::GetTextLineHeightWithSpacing()) / 2));
  char overlay[96];
  const float err_max = maxOf(p.tracking_error);
  ImGui::Text("COM tracking error (m), t = %.2f .. %.2f s", p.t_first, p.t_last);
  const float err_now = p.tracking_error.empty() ? 0.0f : p.tracking_error.back();
  std::snprintf(overlay, sizeof overlay, "now %.3f m, max %.3f m", err_now, err_max);
  ImGui::PlotLines("##tracking", p.tracking_error.data(), static_cast<int>(p.tracking_error.size()), 0, overlay, 0.0f,
                   std::max(1.2f * err_max, 0.01f), graph);
  if (!p.error_note.empty()) ImGui::TextDisabled("%s", p.error_note.c_str());
  const int worst = argMax(p.solve_ms);
  const float solve_max = maxOf(p.solve_ms);
  const char* unit = p.solve_unit.c_str();
  ImGui::Text("MPC solve time per %s (ms), %zu %ss", unit, p.solve_ms.size(), unit);
  std::snprintf(overlay, sizeof overlay, "%s %d: %.2f ms; max %.2f ms (%s %d)", unit, p.step,
                p.step >= 0 && p.step < static_cast<int>(p.solve_ms.size()) ? p.solve_ms[p.step] : 0.0f, solve_max,
                unit, worst);
  ImGui::PlotLines("##solve", p.solve_ms.data(), static_cast<int>(p.solve_ms.size()), 0, overlay, 0.0f,
                   std::max(1.1f * solve_max, 0.01f), graph);
  markIndex(p.step, static_cast<int>(p.solve_ms.size()));
  ImGui::End();
}

}  // namespace stride::app::gui
