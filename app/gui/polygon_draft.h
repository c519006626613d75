#pragma once
// The click-to-place polygon tool's draft: the vertices clicked so far in the view, before they become a static
// obstacle. A click on the first vertex closes the outline; finishing adds it with addPolygon as one undoable edit,
// taken counter-clockwise (clicks may go either way round), so a non-convex outline becomes its convex hull with a
// note saying so. Fewer than 3 points are refused (the draft is kept, to go on clicking).
#include <vector>

#include "app/gui/scene_edits.h"

namespace stride::app::gui {

class PolygonDraft {
 public:
  /// What a click did.
  enum class Click { Added, Duplicate, Closes };
  /// A click within this distance (m) of a vertex already clicked adds nothing (a double click, a slip).
  static constexpr double kSamePoint = 1e-3;

  /// A click at p: on the last vertex (within kSamePoint) it adds nothing (Duplicate); else on the first vertex
  /// (within `close_radius` m) it closes the outline (Closes: the caller finishes); else on another vertex (within
  /// kSamePoint) it adds nothing (Duplicate); else p becomes the next vertex (Added).
  Click click(const Vec2& p, double close_radius);
  /// Forgets the last vertex (nothing if there is none).
  void removeLast();
  void clear() { vertices_.clear(); }
  bool empty() const { return vertices_.empty(); }
  int size() const { return static_cast<int>(vertices_.size()); }
  const std::vector<Vec2>& vertices() const { return vertices_; }
  /// The outline as finish() takes it: the vertices in click order, reversed if they go clockwise.
  std::vector<Vec2> counterClockwise() const;
  /// True when finish() would add the outline as clicked, false when it gives the convex hull (or is refused).
  bool convex() const;
  /// `s` with the outline added (addPolygon on counterClockwise(): the convex hull with a note if it is not
  /// convex). Throws EditRefused with fewer than 3 points, all points on one line, or an invalid result scene.
  EditResult finish(const Scene& s) const;

 private:
  std::vector<Vec2> vertices_;
};

}  // namespace stride::app::gui
