#pragma once
// Undo/redo for the GUI's scene edits: a stack of Scene value snapshots. Every edit pushes the scene as it was
// before; undo and redo move the current scene between the two stacks.
#include <vector>

#include "planner/scene/scene.h"

namespace stride::app::gui {

class EditHistory {
 public:
  /// Records `before` (the scene the edit replaced) and forgets the redo stack.
  void push(const Scene& before);
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  /// Returns the scene before the last edit; `current` goes onto the redo stack. Requires canUndo().
  Scene undo(const Scene& current);
  /// Returns the scene the last undo left; `current` goes onto the undo stack. Requires canRedo().
  Scene redo(const Scene& current);
  void clear();
  int undoDepth() const { return static_cast<int>(undo_.size()); }

 private:
  std::vector<Scene> undo_, redo_;
};

}  // namespace stride::app::gui
