#include "app/gui/script.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "app/gui/scene_edits.h"
#include "planner/core/input_error.h"
#include "planner/corridor/seed_path.h"
#include "planner/scene/json_reader.h"

namespace stride::app::gui {
namespace {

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

int index(const JsonField& f) { return integer(f, 0, 1 << 30); }

void parsePath(const JsonField& f, Action& a) {
  a.path = f["path"].string();
  if (a.path.empty()) f["path"].fail("empty path");
}

void parseSeconds(const JsonField& f, Action& a) {
  a.value = f["seconds"].number();
  if (a.value < 0) f["seconds"].fail("must be >= 0");
}

void parseAddObstacle(const JsonField& f, Action& a) {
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
}

void parseShow(const JsonField& f, Action& a) {
  for (const auto& item : f.value().items()) {
    if (item.key() == "action") continue;
    const auto it = shownNames().find(item.key());
    if (it == shownNames().end())
      f[item.key()].fail("unknown (expected polytopes, paths, footsteps, predictions, hud, chart or plots)");
    a.shown.emplace_back(it->second, f[item.key()].boolean());
  }
  if (a.shown.empty())
    f.fail("show: expected at least one of polytopes, paths, footsteps, predictions, hud, chart, plots (true or "
           "false)");
}

void parseAddMoving(const JsonField& f, Action& a) {
  a.point = f["semi_axes"].point();
  const JsonField v = f["points"];
  for (size_t i = 0; i < v.arraySize(); ++i) a.vertices.push_back(v[i].point());
  if (a.vertices.empty()) v.fail("expected at least one path point");
  a.value = f.has("speed") ? f["speed"].number() : 1.0;
  if (!(a.value > 0)) f["speed"].fail("must be > 0");
}

void parseNothing(const JsonField&, Action&) {}

/// Every script action (docs/gui.md): its name as written, its kind and the parser of its fields.
struct ActionSyntax {
  ActionKind kind;
  void (*parse)(const JsonField& f, Action& a);
};

using K = ActionKind;
using F = const JsonField&;
using NamedSyntax = std::pair<const char*, ActionSyntax>;

/// Script actions: files.
const NamedSyntax kFileActions[] = {
  {"open", {K::Open, parsePath}},
  {"save", {K::Save, parseNothing}},
  {"save_as", {K::SaveAs, parsePath}},
  {"open_recent", {K::OpenRecent, [](F f, Action& a) { a.index = index(f["index"]); }}},
  {"save_plan", {K::SavePlan, parsePath}},
  {"open_dialog",
   {K::OpenDialog,
    [](F f, Action& a) {
      a.mode = f["mode"].string();
      if (a.mode != "open" && a.mode != "save_as") f["mode"].fail("expected open or save_as");
      if (f.has("folder")) a.path = f["folder"].string();
    }}},
  {"dialog_pick",
   {K::DialogPick,
    [](F f, Action& a) {
      a.path = f["name"].string();
      if (a.path.empty()) f["name"].fail("empty name");
    }}},
  {"confirm_discard", {K::ConfirmDiscard, [](F f, Action& a) { a.discard = f["discard"].boolean(); }}},
  {"confirm_overwrite", {K::ConfirmOverwrite, [](F f, Action& a) { a.discard = f["replace"].boolean(); }}},
};

/// Script actions: scene edits.
const NamedSyntax kEditActions[] = {
  {"add_obstacle", {K::AddObstacle, parseAddObstacle}},
  {"move_obstacle",
   {K::MoveObstacle,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.point = f["delta"].point();
    }}},
  {"delete_obstacle", {K::DeleteObstacle, [](F f, Action& a) { a.index = index(f["index"]); }}},
  {"duplicate_obstacle",
   {K::DuplicateObstacle,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.point = f.has("offset") ? f["offset"].point() : Vec2(0.5, 0.5);
    }}},
  {"set_start", {K::SetStart, [](F f, Action& a) { a.point = f["point"].point(); }}},
  {"set_goal", {K::SetGoal, [](F f, Action& a) { a.point = f["point"].point(); }}},
  {"set_robot_radius", {K::SetRobotRadius, [](F f, Action& a) { a.value = f["radius"].number(); }}},
  {"set_workspace",
   {K::SetWorkspace,
    [](F f, Action& a) {
      a.point = f["min"].point();
      a.point2 = f["max"].point();
    }}},
  {"drag_vertex",
   {K::DragVertex,
    [](F f, Action& a) {
      a.index = index(f["obstacle"]);
      a.count = index(f["vertex"]);
      a.point = f["to"].point();
    }}},
  {"rotate_obstacle",
   {K::RotateObstacle,
    [](F f, Action& a) {
      a.index = index(f["obstacle"]);
      a.value = f["degrees"].number();
    }}},
  {"add_moving", {K::AddMoving, parseAddMoving}},
  {"delete_moving", {K::DeleteMoving, [](F f, Action& a) { a.index = index(f["index"]); }}},
  {"set_moving_loop",
   {K::SetMovingLoop,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.mode = f["mode"].string();
      if (!loopModeFromString(a.mode)) f["mode"].fail("expected once, repeat or pingpong");
    }}},
  {"set_moving_speed",
   {K::SetMovingSpeed,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.value = f["speed"].number();
      if (!(a.value > 0)) f["speed"].fail("must be > 0");
    }}},
  {"set_moving_times",
   {K::SetMovingTimes,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      const JsonField v = f["times"];
      for (size_t i = 0; i < v.arraySize(); ++i) a.times.push_back(v[i].number());
    }}},
  {"set_moving_semi_axes",
   {K::SetMovingSemiAxes,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.point = f["semi_axes"].point();
    }}},
  {"add_moving_point",
   {K::AddMovingPoint,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.point = f["point"].point();
      a.rate = optionalIn(f, "speed", 1e-3, 100);  // m/s from the last point; absent: the panel's speed field
    }}},
  {"insert_moving_point",
   {K::InsertMovingPoint,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.count = index(f["before"]);
      a.point = f["point"].point();
    }}},
  {"set_moving_yaw",
   {K::SetMovingYaw,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.count = index(f["point"]);
      a.value = f["yaw"].number();
    }}},
  {"move_moving",
   {K::MoveMoving,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.point = f["delta"].point();
    }}},
  {"move_moving_point",
   {K::MoveMovingPoint,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.count = index(f["point"]);
      a.point = f["to"].point();
    }}},
  {"delete_moving_point",
   {K::DeleteMovingPoint,
    [](F f, Action& a) {
      a.index = index(f["index"]);
      a.count = index(f["point"]);
    }}},
  {"undo", {K::Undo, parseNothing}},
  {"redo", {K::Redo, parseNothing}},
};

/// Script actions: the polygon tool.
const NamedSyntax kPolygonActions[] = {
  {"polygon_click", {K::PolygonClick, [](F f, Action& a) { a.point = f["at"].point(); }}},
  {"polygon_finish", {K::PolygonFinish, parseNothing}},
  {"polygon_cancel", {K::PolygonCancel, parseNothing}},
};

/// Script actions: the corridor.
const NamedSyntax kCorridorActions[] = {
  {"build_corridor",
   {K::BuildCorridor,
    [](F f, Action& a) {
      if (f.has("seed")) a.seed = static_cast<unsigned>(index(f["seed"]));
      a.mode = f.has("seed_path") ? f["seed_path"].string() : toString(SeedPathOptions{}.method);
      if (a.mode != "rrtstar" && a.mode != "thetastar") f["seed_path"].fail("expected rrtstar or thetastar");
    }}},
  {"step", {K::Step, [](F f, Action& a) { a.count = f.has("n") ? integer(f["n"], -(1 << 30), 1 << 30) : 1; }}},
  {"play_corridor",
   {K::PlayCorridor,
    [](F f, Action& a) {
      parseSeconds(f, a);
      a.rate = optionalIn(f, "speed", 1, 100);  // the panel's slider: 1-100 events per second
    }}},
};

/// Script actions: runs.
const NamedSyntax kRunActions[] = {
  {"robot",
   {K::Robot,
    [](F f, Action& a) {
      a.mode = f["robot"].string();
      if (a.mode != "lip" && a.mode != "digit") f["robot"].fail("expected lip or digit");
      if (f.has("safety_margin")) a.margin = optionalIn(f, "safety_margin", 0, 1);
    }}},
  {"run", {K::Run, parseSeconds}},
  {"play",
   {K::Play,
    [](F f, Action& a) {
      parseSeconds(f, a);
      a.rate = optionalIn(f, "speed", 0.1, 10);  // the panel's slider: 0.1x-10x
    }}},
  {"step_run", {K::StepRun, [](F f, Action& a) { a.count = f.has("n") ? integer(f["n"], 1, 1000) : 1; }}},
  {"reset_run", {K::ResetRun, parseNothing}},
  {"wait",
   {K::Wait,
    [](F f, Action& a) {
      a.value = f["seconds"].number();
      if (a.value < 0 || a.value > 60) f["seconds"].fail("expected a number in 0 .. 60");
    }}},
  {"push",
   {K::Push,
    [](F f, Action& a) {
      const JsonField v = f["force"];
      if (v.arraySize() != 3) v.fail("expected [x, y, z] (N)");
      for (size_t i = 0; i < 3; ++i) a.times.push_back(v[i].number());
      a.value = f.has("duration") ? optionalIn(f, "duration", 0.001, 10) : 0.1;
    }}},
  {"save_report", {K::SaveReport, parsePath}},
};

/// Script actions: the view.
const NamedSyntax kViewActions[] = {
  {"preview_time",
   {K::PreviewTime,
    [](F f, Action& a) {
      a.value = f["t"].number();
      if (a.value < 0) f["t"].fail("must be >= 0");
    }}},
  {"show", {K::Show, parseShow}},
  {"camera",
   {K::Camera,
    [](F f, Action& a) {
      a.camera = f["preset"].string();
      if (a.camera != "top" && a.camera != "follow") f["preset"].fail("expected top or follow");
    }}},
  {"screenshot", {K::Screenshot, parsePath}},
};

const std::map<std::string, ActionSyntax>& actionSyntax() {
  static const std::map<std::string, ActionSyntax> table = [] {
    std::map<std::string, ActionSyntax> t;
    t.insert(std::begin(kFileActions), std::end(kFileActions));
    t.insert(std::begin(kEditActions), std::end(kEditActions));
    t.insert(std::begin(kPolygonActions), std::end(kPolygonActions));
    t.insert(std::begin(kCorridorActions), std::end(kCorridorActions));
    t.insert(std::begin(kRunActions), std::end(kRunActions));
    t.insert(std::begin(kViewActions), std::end(kViewActions));
    return t;
  }();
  return table;
}

Action parseAction(const JsonField& f) {
  if (!f.value().is_object()) f.fail("expected an action object {\"action\": ...}");
  Action a;
  a.name = f["action"].string();
  const auto it = actionSyntax().find(a.name);
  if (it == actionSyntax().end()) f["action"].fail("unknown action \"" + a.name + "\"");
  a.kind = it->second.kind;
  it->second.parse(f, a);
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

}  // namespace stride::app::gui
