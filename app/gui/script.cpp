#include "app/gui/script.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/core/input_error.h"
#include "planner/scene/json_reader.h"

namespace stride::gui {
namespace {

const std::map<std::string, ActionKind>& kinds() {
  static const std::map<std::string, ActionKind> k = {
      {"open", ActionKind::Open},
      {"save", ActionKind::Save},
      {"save_as", ActionKind::SaveAs},
      {"add_obstacle", ActionKind::AddObstacle},
      {"move_obstacle", ActionKind::MoveObstacle},
      {"delete_obstacle", ActionKind::DeleteObstacle},
      {"duplicate_obstacle", ActionKind::DuplicateObstacle},
      {"set_start", ActionKind::SetStart},
      {"set_goal", ActionKind::SetGoal},
      {"set_robot_radius", ActionKind::SetRobotRadius},
      {"set_workspace", ActionKind::SetWorkspace},
      {"undo", ActionKind::Undo},
      {"redo", ActionKind::Redo},
      {"build_corridor", ActionKind::BuildCorridor},
      {"step", ActionKind::Step},
      {"run", ActionKind::Run},
      {"camera", ActionKind::Camera},
      {"screenshot", ActionKind::Screenshot}};
  return k;
}

int integer(const JsonField& f, int lo, int hi) {
  const double v = f.number();
  if (v != std::floor(v) || v < lo || v > hi)
    f.fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(v);
}

Action parseAction(const JsonField& f) {
  if (!f.value().is_object()) f.fail("expected an action object {\"action\": ...}");
  Action a;
  a.name = f["action"].string();
  const auto it = kinds().find(a.name);
  if (it == kinds().end()) f["action"].fail("unknown action \"" + a.name + "\"");
  a.kind = it->second;
  switch (a.kind) {
    case ActionKind::Open:
    case ActionKind::SaveAs:
    case ActionKind::Screenshot:
      a.path = f["path"].string();
      if (a.path.empty()) f["path"].fail("empty path");
      break;
    case ActionKind::AddObstacle:
      a.shape = f["shape"].string();
      if (a.shape == "rectangle") {
        a.point = f["center"].point();
        a.point2 = f["size"].point();
      } else if (a.shape == "polygon") {
        a.point = f["center"].point();
        a.value = f["radius"].number();
        a.count = integer(f["sides"], 3, 64);
        if (f.has("rotation")) a.rotation = f["rotation"].number();
      } else if (a.shape == "vertices") {
        const JsonField v = f["vertices"];
        for (size_t i = 0; i < v.arraySize(); ++i) a.vertices.push_back(v[i].point());
      } else {
        f["shape"].fail("unknown shape \"" + a.shape + "\" (expected rectangle, polygon or vertices)");
      }
      break;
    case ActionKind::MoveObstacle:
      a.index = integer(f["index"], 0, 1 << 30);
      a.point = f["delta"].point();
      break;
    case ActionKind::DeleteObstacle:
      a.index = integer(f["index"], 0, 1 << 30);
      break;
    case ActionKind::DuplicateObstacle:
      a.index = integer(f["index"], 0, 1 << 30);
      a.point = f.has("offset") ? f["offset"].point() : Vec2(0.5, 0.5);
      break;
    case ActionKind::SetStart:
    case ActionKind::SetGoal:
      a.point = f["point"].point();
      break;
    case ActionKind::SetRobotRadius:
      a.value = f["radius"].number();
      break;
    case ActionKind::SetWorkspace:
      a.point = f["min"].point();
      a.point2 = f["max"].point();
      break;
    case ActionKind::BuildCorridor:
      if (f.has("seed")) a.seed = static_cast<unsigned>(integer(f["seed"], 0, 1 << 30));
      break;
    case ActionKind::Step:
      a.count = f.has("n") ? integer(f["n"], -(1 << 30), 1 << 30) : 1;
      break;
    case ActionKind::Run:
      a.value = f["seconds"].number();
      if (a.value < 0) f["seconds"].fail("must be >= 0");
      break;
    case ActionKind::Camera:
      a.camera = f["preset"].string();
      if (a.camera != "top" && a.camera != "follow") f["preset"].fail("expected top or follow");
      break;
    case ActionKind::Save:
    case ActionKind::Undo:
    case ActionKind::Redo:
      break;
  }
  return a;
}

}  // namespace

std::vector<Action> parseScript(const std::string& text, const std::string& file) {
  const nlohmann::json doc = JsonField::parse(text, file);
  if (!doc.is_array()) throw InputError(file, "", "expected a JSON array of actions at the top level");
  const JsonField actions(doc, file, "actions");
  std::vector<Action> out;
  for (size_t i = 0; i < actions.arraySize(); ++i) out.push_back(parseAction(actions[i]));
  return out;
}

std::vector<Action> loadScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseScript(ss.str(), path);
}

}  // namespace stride::gui
