#include "app/gui/document.h"

#include <stdexcept>

#include "planner/scene/scene_io.h"

namespace stride::app::gui {

Document::Document() { scene_.name = "untitled"; }

void Document::changed() {
  dirty_ = true;
  ++revision_;
}

void Document::open(const std::string& path) {
  Scene s = loadScene(path);
  scene_ = std::move(s);
  path_ = path;
  history_.clear();
  dirty_ = false;
  ++revision_;
}

void Document::save() {
  if (path_.empty()) throw std::logic_error("the document has no file yet: use Save As");
  saveScene(scene_, path_);
  dirty_ = false;
}

void Document::saveAs(const std::string& path) {
  saveScene(scene_, path);
  path_ = path;
  dirty_ = false;
}

std::string Document::apply(const EditResult& edit) {
  history_.push(scene_);
  scene_ = edit.scene;
  changed();
  return edit.note;
}

void Document::undo() {
  scene_ = history_.undo(scene_);
  changed();
}

void Document::redo() {
  scene_ = history_.redo(scene_);
  changed();
}

}  // namespace stride::app::gui
