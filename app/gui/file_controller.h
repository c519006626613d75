#pragma once
// Files in `stride gui`: the File menu and panel, the Open / Save As dialog (file_dialog.h), the unsaved-changes
// prompt (it comes before the Open dialog, before opening a recent file and before quitting), the replace-file
// prompt and the recent-files list. It opens and saves the Document it is given; what the rest of the window does
// when the scene is replaced (drop the corridor and the run, reset the view) is the `replaced` callback's.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "app/gui/document.h"
#include "app/gui/file_dialog.h"
#include "app/gui/recent_files.h"

namespace stride::app::gui {

class FileController {
 public:
  /// Called after the document was replaced: by an opened file (true) or by New (false).
  using Replaced = std::function<void(bool opened)>;
  /// `doc` and `status` (the window's status line, which every message goes to) must outlive the controller. Loads
  /// the recent-files list (a corrupt one is ignored, with a message in the status line and on stderr).
  FileController(Document& doc, std::string& status, Replaced replaced);

  // the window's parts, drawn each frame
  void menuBar();  ///< File: Open, Save, Save As, Open Recent, Clear list
  void panel();    ///< the File panel: the file name, dirty mark, Open / Save / Save As / New
  /// The prompts and the dialog; a file chosen there is opened or saved (dialogChosen).
  void popups();

  /// Puts `path` first in the recent-files list (a write failure goes to the status line).
  void remember(const std::string& path);
  /// Opens `path`, after the unsaved-changes prompt when the document is dirty.
  void requestOpen(const std::string& path);
  /// Opens `path` now (no prompt); the error goes to the status line; true if opened.
  bool openNow(const std::string& path);
  /// Saves atomically to `path` (it becomes the scene's file); the error goes to the status line; true if saved.
  bool saveAs(const std::string& path);
  /// Save (to the scene's file; without one, as Save As) or Save As (the file dialog).
  void save(bool save_as);
  /// File > Open ... / Save As ...: the file dialog on `folder` (empty: the scene's file's folder, else the working
  /// folder). For Open with unsaved changes the unsaved-changes prompt comes first (Discard then shows the dialog).
  void openDialog(FileDialogMode mode, const std::filesystem::path& folder = {});
  /// Opens or saves the file chosen in the dialog, if one was; false if that failed (the message in the status
  /// line).
  bool dialogChosen();
  /// The window was asked to close with unsaved changes: the prompt asks first (quitAnswered() once Discarded).
  void askBeforeQuit();
  bool quitAsked() const { return pending_quit_; }
  /// True once the prompt's Discard answered a quit.
  bool quitAnswered() const { return quit_; }
  /// True while the unsaved-changes prompt waits for an answer (to quit, open a file or show the Open dialog).
  bool discardPending() const;
  /// The prompt's Discard (true) or Cancel (false).
  void answerDiscard(bool discard);
  /// True while the replace-file prompt waits (Save As chose an existing file other than the document's own).
  bool overwritePending() const { return !pending_overwrite_.empty(); }
  /// Its Replace (true: the atomic save over it) or Cancel (false: kept).
  void answerOverwrite(bool replace);

  const RecentFiles& recent() const { return recent_; }
  FileDialog& dialog() { return dialog_; }

 private:
  std::filesystem::path dialogFolder() const;
  void showDialog(FileDialogMode mode, const std::filesystem::path& folder);
  void discardPopup();
  void overwritePopup();

  Document& doc_;
  std::string& status_;
  Replaced replaced_;
  RecentFiles recent_;
  FileDialog dialog_;
  std::string pending_open_;  ///< asked to open while dirty: waits for the discard prompt
  std::optional<std::filesystem::path> pending_open_dialog_;  ///< Open asked while dirty: the dialog's folder
  bool pending_quit_ = false;
  bool quit_ = false;
  std::string pending_overwrite_;  ///< Save As onto this existing file: waits for the replace prompt
  bool open_overwrite_popup_ = false;
  bool open_discard_popup_ = false;
};

}  // namespace stride::app::gui
