#include "app/gui/edit_history.h"

#include <stdexcept>

namespace stride::app::gui {

void EditHistory::push(const Scene& before) {
  undo_.push_back(before);
  redo_.clear();
}

Scene EditHistory::undo(const Scene& current) {
  if (undo_.empty()) throw std::logic_error("nothing to undo");
  Scene s = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back(current);
  return s;
}

Scene EditHistory::redo(const Scene& current) {
  if (redo_.empty()) throw std::logic_error("nothing to redo");
  Scene s = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back(current);
  return s;
}

void EditHistory::clear() {
  undo_.clear();
  redo_.clear();
}

}  // namespace stride::app::gui
