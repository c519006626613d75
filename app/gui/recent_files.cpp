#include "app/gui/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "planner/core/atomic_file.h"

namespace stride::app::gui {
namespace fs = std::filesystem;

namespace {
constexpr const char* kFormat = "stride-recent/1";
}

std::string RecentFiles::defaultPath() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "stride" / "recent.json").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".config" / "stride" / "recent.json").string();
  return {};
}

std::string RecentFiles::load() {
  files_.clear();
  if (file_.empty()) return {};
  std::error_code ec;
  if (!fs::exists(file_, ec)) return {};
  try {
    const nlohmann::json j = nlohmann::json::parse(readFile(file_));
    if (!j.is_object() || j.value("format", std::string()) != kFormat || !j.contains("files") ||
        !j["files"].is_array())
      throw std::runtime_error("expected {\"format\": \"stride-recent/1\", \"files\": [...]}");
    for (const auto& f : j["files"]) {
      if (!f.is_string()) throw std::runtime_error("files: expected strings");
      if (static_cast<int>(files_.size()) < kMax) files_.push_back(f.get<std::string>());
    }
  } catch (const std::exception& e) {
    files_.clear();
    return "recent files: ignored the corrupt " + file_ + " (" + e.what() + ")";
  }
  return {};
}

std::string RecentFiles::add(const std::string& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec);
  const std::string p = (ec ? fs::path(path) : abs.lexically_normal()).string();
  files_.erase(std::remove(files_.begin(), files_.end(), p), files_.end());
  files_.insert(files_.begin(), p);
  if (static_cast<int>(files_.size()) > kMax) files_.resize(kMax);
  return save();
}

std::string RecentFiles::clear() {
  files_.clear();
  return save();
}

std::string RecentFiles::save() {
  if (file_.empty()) return {};
  try {
    fs::create_directories(fs::path(file_).parent_path());
    const nlohmann::json j = {{"format", kFormat}, {"files", files_}};
    writeFileAtomic(file_, j.dump(2) + "\n");
  } catch (const std::exception& e) {
    return std::string("recent files not saved: ") + e.what();
  }
  return {};
}

}  // namespace stride::app::gui
