#pragma once
// The GUI's recent-files list: the last opened or saved scenes, newest first, persisted as JSON
// ({"format": "stride-recent/1", "files": [...]}) in $XDG_CONFIG_HOME/stride/recent.json, or
// ~/.config/stride/recent.json without XDG_CONFIG_HOME, written atomically (planner/core/atomic_file.h).
#include <string>
#include <vector>

namespace stride::app::gui {

class RecentFiles {
 public:
  /// At most this many files are kept.
  static constexpr int kMax = 10;

  /// The list file's path from the environment (empty if neither XDG_CONFIG_HOME nor HOME is set).
  static std::string defaultPath();

  /// An empty list stored at `file` (empty: not persisted).
  explicit RecentFiles(std::string file = defaultPath()) : file_(std::move(file)) {}

  /// Reads the list file. A missing file is an empty list; an unreadable or corrupt one is an empty list too, and
  /// the returned message (for the status line) says so; otherwise returns "".
  std::string load();
  /// Puts `path` (made absolute) first, drops duplicates and the oldest beyond kMax, and writes the list file.
  /// Returns "" or a message if the file could not be written (the list in memory is still updated).
  std::string add(const std::string& path);
  /// Empties the list and writes the file; returns "" or a message.
  std::string clear();

  const std::vector<std::string>& files() const { return files_; }
  const std::string& file() const { return file_; }

 private:
  std::string save();
  std::string file_;
  std::vector<std::string> files_;
};

}  // namespace stride::app::gui
