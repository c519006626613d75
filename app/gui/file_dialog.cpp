#include "app/gui/file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

namespace stride::app::gui {

namespace fs = std::filesystem;

std::vector<FolderEntry> listFolder(const fs::path& folder) {
  std::vector<FolderEntry> folders, files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec;  // a broken link or an entry that vanished: neither folder nor file
    if (e.is_directory(ec)) folders.push_back({name, true});
    else if (e.path().extension() == ".json" && e.is_regular_file(ec)) files.push_back({name, false});
  }
  auto byName = [](const FolderEntry& a, const FolderEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), byName);
  std::sort(files.begin(), files.end(), byName);
  std::vector<FolderEntry> out;
  if (folder.has_relative_path()) out.push_back({"..", true});  // not at the root
  out.insert(out.end(), folders.begin(), folders.end());
  out.insert(out.end(), files.begin(), files.end());
  return out;
}

void FileDialog::open(FileDialogMode mode, const fs::path& folder, const std::string& name) {
  mode_ = mode;
  open_ = popup_pending_ = true;
  field_ = name;
  chosen_.reset();
  folder_.clear(), entries_.clear();
  list(folder);
}

void FileDialog::list(const fs::path& folder) {
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) abs = folder.lexically_normal();
  selected_ = -1;
  try {
    entries_ = listFolder(abs);
    folder_ = abs;
    error_.clear();
  } catch (const fs::filesystem_error& e) {
    if (folder_.empty()) folder_ = abs, entries_ = {{"..", true}};  // else keep the last folder that could be listed
    error_ = "cannot list " + abs.string() + ": " + e.code().message();
  }
}

std::string FileDialog::describe() const {
  std::string s = folder_.string() + ":";
  for (size_t i = 0; i < entries_.size(); ++i)
    s += (i ? ", " : " ") + entries_[i].name + (entries_[i].folder && entries_[i].name != ".." ? "/" : "");
  if (!error_.empty()) s += " (" + error_ + ")";
  return s;
}

void FileDialog::pick(const std::string& name) {
  if (name.empty()) return;
  const fs::path p = name == ".." ? folder_.parent_path() : folder_ / name;  // an absolute name replaces folder_
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    list(p);
    return;
  }
  chosen_ = p.lexically_normal().string();
  open_ = false;
}

std::optional<std::string> FileDialog::takeChosen() {
  std::optional<std::string> c;
  std::swap(c, chosen_);
  return c;
}

void FileDialog::draw() {
  if (popup_pending_) {
    ImGui::OpenPopup(title());
    popup_pending_ = false;
  }
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(560.0f, size.x - 40), std::min(440.0f, size.y - 40)), ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(size.x / 2, size.y / 2), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title(), nullptr)) return;
  ImGui::TextWrapped("%s", folder_.string().c_str());
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", error_.c_str());
  ImGui::BeginChild("entries", ImVec2(0, -2 * ImGui::GetFrameHeightWithSpacing()), true);
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
    const FolderEntry e = entries_[i];  // a copy: pick() may list another folder
    const std::string label = e.folder && e.name != ".." ? e.name + "/" : e.name;
    if (ImGui::Selectable(label.c_str(), i == selected_, ImGuiSelectableFlags_AllowDoubleClick)) {
      selected_ = i;
      if (!e.folder) field_ = e.name;
      if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        pick(e.name);
        break;
      }
    }
  }
  ImGui::EndChild();
  ImGui::TextDisabled(mode_ == FileDialogMode::Open ? "double click: enter a folder / open a file; or type a path"
                                                    : "type a file name (or double click a file to replace it)");
  ImGui::SetNextItemWidth(-150);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  if (ImGui::InputText("##path", &field_, ImGuiInputTextFlags_EnterReturnsTrue)) pick(field_);
  ImGui::SameLine();
  if (ImGui::Button(mode_ == FileDialogMode::Open ? "Open" : "Save")) pick(field_);
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) open_ = false;
  if (!open_) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace stride::app::gui
