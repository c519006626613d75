#pragma once
// The Open / Save As dialog of `stride gui`: a Dear ImGui modal listing one folder (std::filesystem): "..", its
// folders, then its *.json files. A click on an entry selects it (a file's name goes to the path field), a double
// click enters a folder or chooses a file; the path field (a name or a path, relative to the folder listed) with
// Enter or the Open / Save button does the same for what is typed. Scripts use the same functions (pick()).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace stride::app::gui {

struct FolderEntry {
  std::string name;
  bool folder = false;
};

/// The entries of `folder`: ".." (unless it is the root), its folders, then its *.json files, each sorted by name;
/// hidden entries (a name starting with '.') are left out. Throws std::filesystem::filesystem_error if the folder
/// cannot be read.
std::vector<FolderEntry> listFolder(const std::filesystem::path& folder);

enum class FileDialogMode { Open, SaveAs };

class FileDialog {
 public:
  /// Opens the dialog on `folder` (made absolute) with `name` in the path field; it shows from the next draw().
  void open(FileDialogMode mode, const std::filesystem::path& folder, const std::string& name = "");
  void close() { open_ = false; }
  bool isOpen() const { return open_; }
  FileDialogMode mode() const { return mode_; }
  const std::filesystem::path& folder() const { return folder_; }
  const std::vector<FolderEntry>& entries() const { return entries_; }
  /// Why the folder could not be listed (empty when it was).
  const std::string& error() const { return error_; }
  /// The folder and its entries in one line ("/tmp/x: .., maps/, a.json"), or the listing error.
  std::string describe() const;

  /// A double click on the entry `name`, or else `name` typed into the path field and Enter: a folder (or "..")
  /// is listed, anything else is chosen as the file (relative to the folder listed) and the dialog closes.
  void pick(const std::string& name);
  /// The file chosen (an absolute, normalized path), once; nullopt otherwise.
  std::optional<std::string> takeChosen();
  /// Draws the modal while it is open (call every frame, inside the ImGui frame and window where it was opened).
  void draw();

 private:
  void list(const std::filesystem::path& folder);
  const char* title() const { return mode_ == FileDialogMode::Open ? "Open scene" : "Save scene as"; }

  FileDialogMode mode_ = FileDialogMode::Open;
  bool open_ = false, popup_pending_ = false;
  std::filesystem::path folder_;
  std::vector<FolderEntry> entries_;
  std::string error_;
  std::string field_;  ///< the path field
  int selected_ = -1;
  std::optional<std::string> chosen_;
};

}  // namespace stride::app::gui
