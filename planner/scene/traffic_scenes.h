#pragma once
// Fig. 7-class rooms (room.h) with moving obstacles of varied shapes on varied paths: the scenes that measure the
// reactive loop on motions other than the crossing family's straight crossings of round discs.
//
// Each obstacle is an ellipse (major semi-axis 0.3-0.8 m, minor 0.5-1 times it) that faces its direction of motion
// and turns in place at each waypoint (1 rad/s), on one of four kinds of path, drawn per obstacle:
//  - bend: crosses the room's route through a waypoint off the straight crossing; once, back and forth, or repeated
//    as a closed loop that comes back through a second bend;
//  - head-on: comes down the route toward the robot, timed to meet it, then steps aside and rests;
//  - follow: walks along the route ahead of the robot at 0.1-0.2 m/s (slower than it), then steps aside and rests;
//  - patrol: a closed loop of 3-4 waypoints about a point near the route, repeated for good.
// The route is a shortest grid path keeping 0.8 m from obstacles and walls (passageRoute), pulled taut. Every path
// keeps its obstacle 0.05 m clear of the static obstacles and walls and 1 m plus the robot radius clear of start and
// goal, and with every obstacle that comes to rest at rest the room stays passable.
#include <optional>
#include <random>
#include <string>

#include "planner/scene/room.h"

namespace stride {

enum class TrafficMotion { Bend, HeadOn, Follow, Patrol };
inline constexpr TrafficMotion kTrafficMotions[] = {TrafficMotion::Bend, TrafficMotion::HeadOn, TrafficMotion::Follow,
                                                    TrafficMotion::Patrol};
const char* toString(TrafficMotion m);
/// The motion named `name` (toString's names), or nullopt for "random" (drawn per obstacle); throws
/// std::invalid_argument naming the expected names otherwise.
std::optional<TrafficMotion> trafficMotionNamed(const std::string& name);

struct TrafficSceneOptions {
  RoomOptions room;
  int min_movers = 1, max_movers = 3;
  double min_semi_axis = 0.3, max_semi_axis = 0.8;  ///< m, the major semi-axis
  double min_speed = 0.15, max_speed = 0.4;         ///< m/s (follow: 0.1-0.2, slower than the robot)
  double robot_speed = 0.28;  ///< m/s, to time the meetings (the LIP's mean speed on fig7: 23 m in 77 s)
  double timing_jitter = 6;   ///< s, a meeting is timed uniformly within this of the robot's arrival
  std::optional<TrafficMotion> motion;  ///< every obstacle's kind of path; unset: drawn per obstacle
};

/// Scene `index` of the family, deterministic in (seed, index); named "traffic-<index>". An obstacle that finds no
/// path meeting the rules above in 100 tries is left out (a room may have fewer than min_movers). Throws
/// std::runtime_error if no passable room is found.
Scene generateTrafficScene(int index, unsigned seed, const TrafficSceneOptions& options = {});

}  // namespace stride
