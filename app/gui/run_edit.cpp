#include "app/gui/run_edit.h"

#include <vector>

#include "planner/scene/scene_io.h"

namespace stride::app::gui {

RunEdit runEditOf(const Scene& before, const Scene& after) {
  auto changed = [&](auto field) {  // after differs from before in this field
    Scene s = before;
    s.*field = after.*field;
    return !(s == before);
  };
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& w : v) s += (s.empty() ? "" : ", ") + w;
    return s;
  };
  Scene rest = after;  // after with the fields a run follows taken from before
  rest.static_obstacles = before.static_obstacles, rest.moving_obstacles = before.moving_obstacles;
  rest.goal = before.goal, rest.start = before.start;
  if (!(rest == before)) {
    std::vector<std::string> stops;
    if (changed(&Scene::robot_radius)) stops.push_back("the robot radius changed");
    if (changed(&Scene::workspace)) stops.push_back("the workspace changed");
    return {RunEditEffect::Stop, stops.empty() ? "the scene changed" : join(stops)};
  }
  if (changed(&Scene::start)) return {RunEditEffect::Restart, "the start moved"};
  std::vector<std::string> replans;
  if (changed(&Scene::static_obstacles)) replans.push_back("the static obstacles changed");
  if (changed(&Scene::moving_obstacles)) replans.push_back("the moving obstacles changed");
  if (changed(&Scene::goal)) replans.push_back("the goal moved");
  return {RunEditEffect::Replan, replans.empty() ? "nothing changed" : join(replans)};
}

}  // namespace stride::app::gui
