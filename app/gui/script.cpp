#include "app/gui/script.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/core/input_error.h"
#include "planner/scene/json_reader.h"
#include "app/gui/scene_edits.h"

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
      {"screenshot", ActionKind::Screenshot},
      {"drag_vertex", ActionKind::DragVertex},
      {"rotate_obstacle", ActionKind::RotateObstacle},
      {"add_moving", ActionKind::AddMoving},
      {"delete_moving", ActionKind::DeleteMoving},
      {"set_moving_loop", ActionKind::SetMovingLoop},
      {"set_moving_speed", ActionKind::SetMovingSpeed},
      {"set_moving_times", ActionKind::SetMovingTimes},
      {"set_moving_semi_axes", ActionKind::SetMovingSemiAxes},
      {"add_moving_point", ActionKind::AddMovingPoint},
      {"move_moving_point", ActionKind::MoveMovingPoint},
      {"delete_moving_point", ActionKind::DeleteMovingPoint},
      {"preview_time", ActionKind::PreviewTime},
      {"open_recent", ActionKind::OpenRecent},
      {"save_plan", ActionKind::SavePlan},
      {"polygon_click", ActionKind::PolygonClick},
      {"polygon_finish", ActionKind::PolygonFinish},
      {"polygon_cancel", ActionKind::PolygonCancel},
      {"play", ActionKind::Play},
      {"play_corridor", ActionKind::PlayCorridor},
      {"show", ActionKind::Show},
      {"robot", ActionKind::Robot},
      {"step_run", ActionKind::StepRun},
      {"reset_run", ActionKind::ResetRun},
      {"wait", ActionKind::Wait},
      {"open_dialog", ActionKind::OpenDialog},
      {"dialog_pick", ActionKind::DialogPick},
      {"confirm_discard", ActionKind::ConfirmDiscard},
      {"confirm_overwrite", ActionKind::ConfirmOverwrite}};
  return k;
}

const std::map<std::string, Shown>& shownNames() {
  static const std::map<std::string, Shown> k = {
      {"polytopes", Shown::Polytopes}, {"paths", Shown::Paths}, {"footsteps", Shown::Footsteps},
      {"predictions", Shown::Predictions}, {"hud", Shown::Hud}, {"chart", Shown::Chart}, {"plots", Shown::Plots}};
  return k;
}

/// The optional field `name`: a number in [lo, hi], or 0 when absent.
double optionalIn(const JsonField& f, const std::string& name, double lo, double hi) {
  if (!f.has(name)) return 0;
  const double v = f[name].number();
  if (v < lo || v > hi) {
    char range[64];
    std::snprintf(range, sizeof range, "%g .. %g", lo, hi);
    f[name].fail(std::string("expected a number in ") + range);
  }
  return v;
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
    case ActionKind::SavePlan:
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
    case ActionKind::Play:
    case ActionKind::PlayCorridor:
      a.value = f["seconds"].number();
      if (a.value < 0) f["seconds"].fail("must be >= 0");
      // the panels' slider ranges: 0.1x-10x for the run, 1-100 events per second for the step-through
      a.rate = a.kind == ActionKind::Play ? optionalIn(f, "speed", 0.1, 10) : optionalIn(f, "speed", 1, 100);
      break;
    case ActionKind::PolygonClick:
      a.point = f["at"].point();
      break;
    case ActionKind::Show:
      for (const auto& item : f.value().items()) {
        if (item.key() == "action") continue;
        const auto it = shownNames().find(item.key());
        if (it == shownNames().end())
          f[item.key()].fail("unknown (expected polytopes, paths, footsteps, predictions, hud, chart or plots)");
        a.shown.emplace_back(it->second, f[item.key()].boolean());
      }
      if (a.shown.empty()) f.fail("show: expected at least one of polytopes, paths, footsteps, predictions, hud, "
                                  "chart, plots (true or false)");
      break;
    case ActionKind::Camera:
      a.camera = f["preset"].string();
      if (a.camera != "top" && a.camera != "follow") f["preset"].fail("expected top or follow");
      break;
    case ActionKind::DragVertex:
      a.index = integer(f["obstacle"], 0, 1 << 30);
      a.count = integer(f["vertex"], 0, 1 << 30);
      a.point = f["to"].point();
      break;
    case ActionKind::RotateObstacle:
      a.index = integer(f["obstacle"], 0, 1 << 30);
      a.value = f["degrees"].number();
      break;
    case ActionKind::AddMoving: {
      a.point = f["semi_axes"].point();
      const JsonField v = f["points"];
      for (size_t i = 0; i < v.arraySize(); ++i) a.vertices.push_back(v[i].point());
      if (a.vertices.empty()) v.fail("expected at least one path point");
      a.value = f.has("speed") ? f["speed"].number() : 1.0;
      if (!(a.value > 0)) f["speed"].fail("must be > 0");
      break;
    }
    case ActionKind::DeleteMoving:
      a.index = integer(f["index"], 0, 1 << 30);
      break;
    case ActionKind::SetMovingLoop:
      a.index = integer(f["index"], 0, 1 << 30);
      a.mode = f["mode"].string();
      if (!loopModeFromString(a.mode)) f["mode"].fail("expected once, repeat or pingpong");
      break;
    case ActionKind::SetMovingSpeed:
      a.index = integer(f["index"], 0, 1 << 30);
      a.value = f["speed"].number();
      if (!(a.value > 0)) f["speed"].fail("must be > 0");
      break;
    case ActionKind::SetMovingTimes: {
      a.index = integer(f["index"], 0, 1 << 30);
      const JsonField v = f["times"];
      for (size_t i = 0; i < v.arraySize(); ++i) a.times.push_back(v[i].number());
      break;
    }
    case ActionKind::SetMovingSemiAxes:
      a.index = integer(f["index"], 0, 1 << 30);
      a.point = f["semi_axes"].point();
      break;
    case ActionKind::AddMovingPoint:
      a.index = integer(f["index"], 0, 1 << 30);
      a.point = f["point"].point();
      break;
    case ActionKind::MoveMovingPoint:
      a.index = integer(f["index"], 0, 1 << 30);
      a.count = integer(f["point"], 0, 1 << 30);
      a.point = f["to"].point();
      break;
    case ActionKind::DeleteMovingPoint:
      a.index = integer(f["index"], 0, 1 << 30);
      a.count = integer(f["point"], 0, 1 << 30);
      break;
    case ActionKind::PreviewTime:
      a.value = f["t"].number();
      if (a.value < 0) f["t"].fail("must be >= 0");
      break;
    case ActionKind::OpenRecent:
      a.index = integer(f["index"], 0, 1 << 30);
      break;
    case ActionKind::Robot:
      a.mode = f["robot"].string();
      if (a.mode != "lip" && a.mode != "digit") f["robot"].fail("expected lip or digit");
      if (f.has("safety_margin")) a.margin = optionalIn(f, "safety_margin", 0, 1);
      break;
    case ActionKind::StepRun:
      a.count = f.has("n") ? integer(f["n"], 1, 1000) : 1;
      break;
    case ActionKind::Wait:
      a.value = f["seconds"].number();
      if (a.value < 0 || a.value > 60) f["seconds"].fail("expected a number in 0 .. 60");
      break;
    case ActionKind::OpenDialog:
      a.mode = f["mode"].string();
      if (a.mode != "open" && a.mode != "save_as") f["mode"].fail("expected open or save_as");
      if (f.has("folder")) a.path = f["folder"].string();
      break;
    case ActionKind::DialogPick:
      a.path = f["name"].string();
      if (a.path.empty()) f["name"].fail("empty name");
      break;
    case ActionKind::ConfirmDiscard:
      a.discard = f["discard"].boolean();
      break;
    case ActionKind::ConfirmOverwrite:
      a.discard = f["replace"].boolean();
      break;
    case ActionKind::ResetRun:
    case ActionKind::Save:
    case ActionKind::Undo:
    case ActionKind::Redo:
    case ActionKind::PolygonFinish:
    case ActionKind::PolygonCancel:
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
