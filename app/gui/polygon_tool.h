#pragma once
// The polygon tools of `stride gui`: a regular polygon at a click (Tool::AddPolygon: radius and sides from the
// panel), or one drawn vertex by vertex (Tool::DrawPolygon): clicks in the view add vertices to a PolygonDraft,
// drawn in the view (overlay()); a click on the first vertex, Enter or Finish adds the polygon as one undoable edit
// (its convex hull, with a message, if the outline is not convex); Escape or Cancel drop the draft; Backspace or
// "Remove last" forget the last vertex. Scripts drive it with polygon_click, polygon_finish and polygon_cancel,
// through the same functions.
#include <functional>
#include <optional>
#include <string>

#include "app/gui/document.h"
#include "app/gui/polygon_draft.h"
#include "app/gui/scene_edits.h"
#include "render/snapshot.h"

namespace stride::app::gui {

/// Grab radius (m) of vertex and path-point handles in the view (a click this close to the first vertex closes).
inline constexpr double kHandleRadius = 0.2;

class PolygonTool {
 public:
  /// Applies an edit to the document (the window's edit(): undoable, re-plans or stops a run).
  using Edit = std::function<void(const EditResult&, const std::string& what)>;
  /// `doc` and `status` (the window's status line) must outlive the tool.
  PolygonTool(const Document& doc, std::string& status, Edit edit);

  /// A click at p (it selects drawing by clicks): the next vertex, or on the first vertex finish(). False when that
  /// finish was refused (the message in the status line).
  bool click(const Vec2& p);
  /// Adds the polygon drawn so far (one undoable edit) and clears the draft. False when refused (fewer than 3
  /// points, an invalid scene): the message is in the status line and the draft is kept.
  bool finish();
  /// Drops the draft (with a message when there was one).
  void cancel();
  /// Enter finishes, Escape cancels, Backspace removes the last vertex (when no text field has the keyboard).
  void keys();
  /// The tool's fields: regular (radius, sides) or by clicks (Finish, Cancel, Remove last); drawing() tells which.
  void panel();
  /// The draft in the view: its outline with the hovered point as the next vertex, the vertices, the first vertex
  /// as the closing handle, and the convex hull it will become when not convex.
  void overlay(render::FrameSnapshot& snap, const std::optional<Vec2>& hover) const;

  bool drawing() const { return by_clicks_; }
  void setDrawing(bool by_clicks) { by_clicks_ = by_clicks; }
  const PolygonDraft& draft() const { return draft_; }
  double radius() const { return radius_; }
  int sides() const { return sides_; }

 private:
  std::string draftStatus() const;

  const Document& doc_;
  std::string& status_;
  Edit edit_;
  PolygonDraft draft_;
  double radius_ = 0.6;    ///< m, of the regular polygon
  int sides_ = 6;
  bool by_clicks_ = false;  ///< DrawPolygon rather than AddPolygon
};

}  // namespace stride::app::gui
