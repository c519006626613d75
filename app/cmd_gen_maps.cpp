// stride gen-maps --out DIR [--family paper|crossing|traffic] [--seed N] [--per-type K] [--types rect,rotrect,poly]
//                 [--size S] [--coverage C] [--count N | --counts 30,40,50,60] [--moving K] [--motion KIND]
// The paper's random maps (map_generator.h), Fig. 7-class rooms with crossing discs (crossing_scenes.h) or with
// moving ellipses on varied paths (traffic_scenes.h), each deterministic in (seed, type, obstacle count, index);
// docs/scene-format.md, "Generated scene sets".
#include <filesystem>
#include <optional>
#include <random>
#include <stdexcept>

#include "app/commands.h"
#include "app/shared_options.h"
#include "planner/core/progress.h"
#include "planner/scene/crossing_scenes.h"
#include "planner/scene/map_generator.h"
#include "planner/scene/scene_io.h"
#include "planner/scene/traffic_scenes.h"

namespace stride::app {
namespace {

struct GenArgs {
  std::string out, family = "paper";
  unsigned seed = 1;
  int per_type = 0;   // 0: the family's default (paper 50, crossing 1)
  std::vector<int> counts;
  int count = 0;      // obstacles per map; 0: --counts (paper) or 8-12 (crossing)
  double size = 0;    // m; 0: 50 (paper) or 10-15 drawn per scene (crossing)
  double coverage = -1;
  int moving = -1;    // moving obstacles per scene; -1: 0 (paper), 1-2 (crossing) or 1-3 (traffic) drawn per scene
  std::string motion = "random";  // traffic: every obstacle's kind of path, or drawn per obstacle
  std::vector<std::string> types{"rect", "rotrect", "poly"};
  bool quiet = false;
};

std::vector<MapType> mapTypes(const std::vector<std::string>& names) {
  std::vector<MapType> types;
  for (const auto& t : names) {
    if (t == "rect") types.push_back(MapType::Rect);
    else if (t == "rotrect") types.push_back(MapType::RotRect);
    else if (t == "poly") types.push_back(MapType::Poly);
    else
      throw InputError("", "--types",
                       "unknown map type \"" + t + "\" (expected rect, rotrect, poly; crossing also random)");
  }
  return types;
}

/// The paper family: types x counts x per_type maps of side `size` at `coverage`, start and goal 2 m from opposite
/// corners (the paper's (2, 2) and (48, 48) at 50 m), each with `moving` crossing discs.
void paperMaps(const GenArgs& a, const std::vector<MapType>& types, Progress& progress) {
  MapGenOptions m;
  if (a.size > 0) m.size = a.size;
  if (a.coverage >= 0) m.coverage = a.coverage;
  m.start = Vec2(2, 2);
  m.goal = Vec2(m.size - 2, m.size - 2);
  const std::vector<int> counts = a.count > 0 ? std::vector<int>{a.count} : a.counts;
  for (MapType type : types)
    for (int count : counts)
      for (int i = 0; i < a.per_type; ++i) {
        Scene s = generateMap(type, count, i, a.seed, m);
        if (a.moving > 0) {
          std::seed_seq seq{a.seed, 11u, static_cast<unsigned>(type), static_cast<unsigned>(count),
                            static_cast<unsigned>(i)};
          std::mt19937_64 rng(seq);
          addCrossingDiscs(s, a.moving, CrossingSceneOptions{}, rng);
        }
        saveScene(s, a.out + "/" + s.name + ".json");
        progress.advance();
      }
}

std::optional<MapType> roomType(const std::string& name) {
  return name == "random" ? std::nullopt : std::optional<MapType>(mapTypes({name}).front());
}

std::optional<TrafficMotion> trafficMotion(const std::string& name) {
  try {
    return trafficMotionNamed(name);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--motion", e.what());
  }
}

RoomOptions roomOptions(const GenArgs& a) {
  RoomOptions r;
  if (a.size > 0) r.min_size = r.max_size = a.size;
  if (a.coverage >= 0) r.coverage = a.coverage;
  if (a.count > 0) r.min_obstacles = r.max_obstacles = a.count;
  return r;
}

/// The crossing and traffic families: per_type rooms of each type (scene index t * per_type + j for the t-th
/// type); "random" draws each room's type.
void roomScenes(const GenArgs& a, Progress& progress) {
  CrossingSceneOptions c;
  TrafficSceneOptions f;
  c.room = f.room = roomOptions(a);
  if (a.moving >= 0) c.min_discs = c.max_discs = f.min_movers = f.max_movers = a.moving;
  f.motion = trafficMotion(a.motion);
  for (size_t t = 0; t < a.types.size(); ++t) {
    c.room.type = f.room.type = roomType(a.types[t]);
    for (int j = 0; j < a.per_type; ++j) {
      const int index = static_cast<int>(t) * a.per_type + j;
      const Scene s = a.family == "crossing" ? generateCrossingScene(index, a.seed, c)
                                             : generateTrafficScene(index, a.seed, f);
      saveScene(s, a.out + "/" + s.name + ".json");
      progress.advance();
    }
  }
}

}  // namespace

Runner addGenMaps(CLI::App& cmd) {
  auto args = std::make_shared<GenArgs>();
  cmd.add_option("--out", args->out, "output folder (created if missing)")->required();
  addSeedOption(cmd, args->seed, "the maps");
  cmd.add_option("--family", args->family,
                 "paper (square maps, Sec. III-C) | crossing (10-15 m rooms, 8-12 obstacles, 1-2 crossing discs) | "
                 "traffic (the same rooms, 1-3 moving ellipses on bent, head-on, following or patrol paths)")
      ->capture_default_str();
  cmd.add_option("--per-type", args->per_type,
                 "maps per type (paper: per type and obstacle count) [paper 50, crossing and traffic 1]")
      ->check(CLI::Range(1, 100000));
  cmd.add_option("--types", args->types, "map types: rect, rotrect, poly; crossing and traffic also random (drawn per room)")
      ->delimiter(',')->capture_default_str();
  cmd.add_option("--size", args->size, "m, the square's side [paper 50, crossing and traffic 10-15 drawn per scene]")
      ->check(CLI::Range(6.0, 5000.0));
  cmd.add_option("--coverage", args->coverage, "area fraction of the obstacles [paper 0.40, crossing and traffic 0.15]")
      ->check(CLI::Range(0.0, 0.6));
  auto* count = cmd.add_option("--count", args->count, "obstacles per map [paper: --counts, crossing and traffic 8-12 drawn]")
                    ->check(CLI::Range(1, 1000000));
  cmd.add_option("--counts", args->counts, "paper: obstacle counts [30,40,50,60]")->delimiter(',')->excludes(count);
  cmd.add_option("--moving", args->moving,
                 "moving obstacles per scene: paper and crossing, discs crossing the start-goal line at 0.2-0.4 m/s, "
                 "once or back and forth; traffic, ellipses on the --motion paths [paper 0, crossing 1-2, "
                 "traffic 1-3 drawn]")
      ->check(CLI::Range(0, 20));
  cmd.add_option("--motion", args->motion,
                 "traffic: every obstacle's path, bend | headon | follow | patrol, or random (drawn per obstacle)")
      ->capture_default_str();
  addQuietFlag(cmd, args->quiet, "no progress line");
  return [args]() {
    const bool paper = args->family == "paper";
    if (!paper && args->family != "crossing" && args->family != "traffic")
      throw InputError("", "--family", "'" + args->family + "': expected paper, crossing or traffic");
    if (!paper && !args->counts.empty())
      throw InputError("", "--counts", "paper family only (crossing and traffic: --count)");
    if (args->family != "traffic" && args->motion != "random")
      throw InputError("", "--motion", "traffic family only");
    trafficMotion(args->motion);  // checked before anything is written
    if (args->counts.empty()) args->counts = {30, 40, 50, 60};
    for (int c : args->counts)
      if (c < 1) throw InputError("", "--counts", "every count must be >= 1");
    if (args->per_type == 0) args->per_type = paper ? 50 : 1;
    std::vector<std::string> named;  // the types other than "random", checked before anything is written
    for (const auto& t : args->types)
      if (t != "random" || paper) named.push_back(t);
    const std::vector<MapType> types = mapTypes(named);
    std::filesystem::create_directories(args->out);
    const size_t total =
        args->types.size() * args->per_type * (paper ? (args->count > 0 ? 1 : args->counts.size()) : 1);
    Progress progress(std::string("gen-maps (") + args->family + ")", total, args->quiet);
    if (paper) paperMaps(*args, types, progress);
    else roomScenes(*args, progress);
    progress.finish();
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
