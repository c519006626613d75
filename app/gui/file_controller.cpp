// Files in `stride gui` (file_controller.h).
#include "app/gui/file_controller.h"

#include <imgui.h>

#include <cstdio>

#include "planner/core/input_error.h"

namespace stride::app::gui {

namespace fs = std::filesystem;

FileController::FileController(Document& doc, std::string& status, Replaced replaced)
    : doc_(doc), status_(status), replaced_(std::move(replaced)) {
  const std::string problem = recent_.load();
  if (!problem.empty()) status_ = problem, std::fprintf(stderr, "warning: %s\n", problem.c_str());
}

void FileController::remember(const std::string& path) {
  const std::string problem = recent_.add(path);
  if (!problem.empty()) status_ = problem;
}

bool FileController::openNow(const std::string& path) {
  try {
    doc_.open(path);
  } catch (const InputError& e) {
    status_ = e.what();
    return false;
  }
  replaced_(true);
  status_ = "opened " + path;
  remember(path);
  return true;
}

bool FileController::saveAs(const std::string& path) {
  try {
    doc_.saveAs(path);
  } catch (const std::exception& e) {
    status_ = std::string("save failed: ") + e.what();
    return false;
  }
  status_ = "saved " + path;
  remember(path);
  return true;
}

void FileController::requestOpen(const std::string& path) {
  if (doc_.dirty()) {
    pending_open_ = path;
    open_discard_popup_ = true;
    return;
  }
  openNow(path);
}

fs::path FileController::dialogFolder() const {
  std::error_code ec;
  return doc_.path().empty() ? fs::current_path(ec) : fs::absolute(doc_.path(), ec).parent_path();
}

void FileController::openDialog(FileDialogMode mode, const fs::path& folder) {
  if (mode == FileDialogMode::Open && doc_.dirty()) {  // the prompt first; Discard then opens the dialog
    pending_open_dialog_ = folder.empty() ? dialogFolder() : folder;
    open_discard_popup_ = true;
    status_ = "the scene has unsaved changes: discard them first";
    return;
  }
  showDialog(mode, folder);
}

void FileController::showDialog(FileDialogMode mode, const fs::path& folder) {
  const std::string name = doc_.path().empty() ? "scene.json" : fs::path(doc_.path()).filename().string();
  dialog_.open(mode, folder.empty() ? dialogFolder() : folder, mode == FileDialogMode::SaveAs ? name : "");
  status_ = std::string(mode == FileDialogMode::Open ? "open" : "save as") + ": " + dialog_.describe();
}

bool FileController::dialogChosen() {
  const std::optional<std::string> file = dialog_.takeChosen();
  if (!file) return true;
  if (dialog_.mode() == FileDialogMode::Open) return openNow(*file);
  std::error_code ec;
  const bool own = !doc_.path().empty() && fs::equivalent(*file, doc_.path(), ec);
  if (fs::exists(*file, ec) && !own) {  // the prompt first; Replace then saves
    pending_overwrite_ = *file;
    open_overwrite_popup_ = true;
    status_ = *file + " exists: replace it?";
    return true;
  }
  return saveAs(*file);
}

void FileController::answerOverwrite(bool replace) {
  const std::string file = pending_overwrite_;
  pending_overwrite_.clear();
  if (replace) saveAs(file);
  else status_ = "not saved: kept " + file;
}

void FileController::overwritePopup() {
  if (open_overwrite_popup_) {
    ImGui::OpenPopup("Replace file");
    open_overwrite_popup_ = false;
  }
  if (ImGui::BeginPopupModal("Replace file", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s already exists. Replace it?", pending_overwrite_.c_str());
    if (ImGui::Button("Replace")) answerOverwrite(true);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) answerOverwrite(false);
    if (pending_overwrite_.empty()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void FileController::save(bool save_as) {
  if (save_as || doc_.path().empty()) return openDialog(FileDialogMode::SaveAs);
  try {
    doc_.save();
    status_ = "saved " + doc_.path();
    remember(doc_.path());
  } catch (const std::exception& e) {
    status_ = std::string("save failed: ") + e.what();
  }
}

void FileController::askBeforeQuit() {
  pending_quit_ = true;
  open_discard_popup_ = true;
}

void FileController::popups() {
  discardPopup();
  overwritePopup();
  dialog_.draw();
  dialogChosen();
}

bool FileController::discardPending() const { return pending_quit_ || !pending_open_.empty() || pending_open_dialog_; }

void FileController::answerDiscard(bool discard) {
  if (!discard) {
    pending_quit_ = false;
    pending_open_.clear();
    pending_open_dialog_.reset();
    status_ = "kept the changes";
    return;
  }
  if (pending_quit_) quit_ = true;
  if (!pending_open_.empty()) {
    openNow(pending_open_);
    pending_open_.clear();
  }
  if (pending_open_dialog_) {
    const fs::path folder = *pending_open_dialog_;
    pending_open_dialog_.reset();
    showDialog(FileDialogMode::Open, folder);  // the file chosen there replaces the scene without asking again
  }
}

void FileController::menuBar() {
  if (!ImGui::BeginMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open ...")) openDialog(FileDialogMode::Open);
    if (ImGui::MenuItem("Save")) save(false);
    if (ImGui::MenuItem("Save As ...")) save(true);
    ImGui::Separator();
    if (ImGui::BeginMenu("Open Recent", !recent_.files().empty())) {
      for (const std::string& f : recent_.files())
        if (ImGui::MenuItem(f.c_str())) requestOpen(f);
      ImGui::Separator();
      if (ImGui::MenuItem("Clear list")) {
        const std::string problem = recent_.clear();
        status_ = problem.empty() ? "recent files cleared" : problem;
      }
      ImGui::EndMenu();
    }
    ImGui::EndMenu();
  }
  ImGui::EndMenuBar();
}

void FileController::discardPopup() {
  if (open_discard_popup_) {
    ImGui::OpenPopup("Unsaved changes");
    open_discard_popup_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The scene has unsaved changes. Discard them?");
    if (ImGui::Button("Discard")) answerDiscard(true);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) answerDiscard(false);
    if (!discardPending()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void FileController::panel() {
  if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("%s%s", doc_.path().empty() ? "(new scene)" : doc_.path().c_str(), doc_.dirty() ? "  *unsaved*" : "");
  if (ImGui::Button("Open ...")) openDialog(FileDialogMode::Open);
  ImGui::SameLine();
  if (ImGui::Button("Save")) save(false);
  ImGui::SameLine();
  if (ImGui::Button("Save As ...")) save(true);
  ImGui::SameLine();
  if (ImGui::Button("New")) {
    if (doc_.dirty()) status_ = "save or undo the changes first (New discards nothing)";
    else {
      doc_ = Document();
      replaced_(false);
    }
  }
}

}  // namespace stride::app::gui
