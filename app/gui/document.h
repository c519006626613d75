#pragma once
// The scene being edited in the GUI: the Scene value, the file it came from, whether it has unsaved changes, and
// the undo/redo history. Every edit goes through apply(), so every edit can be undone.
#include <string>

#include "app/gui/edit_history.h"
#include "app/gui/scene_edits.h"

namespace stride::app::gui {

class Document {
 public:
  /// A new, unnamed document: the default Scene (10 m x 10 m, no obstacles).
  Document();

  const Scene& scene() const { return scene_; }
  /// The file the scene was opened from or last saved to; empty for a new document.
  const std::string& path() const { return path_; }
  bool dirty() const { return dirty_; }
  /// Increases with every change of the scene (edits, undo, redo, open): views rebuild when it changes.
  long revision() const { return revision_; }

  /// Replaces the document with the scene in `path` (loadScene: throws InputError, the document is then unchanged).
  /// Clears the history.
  void open(const std::string& path);
  /// Saves atomically to path() (saveScene); throws std::logic_error if there is none.
  void save();
  /// Saves atomically to `path`, which becomes path().
  void saveAs(const std::string& path);

  /// Makes the result of an edit current (undoable) and returns its note (empty if none).
  std::string apply(const EditResult& edit);
  bool canUndo() const { return history_.canUndo(); }
  bool canRedo() const { return history_.canRedo(); }
  void undo();
  void redo();

 private:
  void changed();
  Scene scene_;
  std::string path_;
  bool dirty_ = false;
  long revision_ = 0;
  EditHistory history_;
};

}  // namespace stride::app::gui
