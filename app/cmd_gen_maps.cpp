// stride gen-maps --out DIR [--family paper|crossing] [--seed N] [--per-type K] [--types rect,rotrect,poly]
//                 [--size S] [--coverage C] [--count N | --counts 30,40,50,60] [--moving K]
// The paper's random maps (map_generator.h) or Fig. 7-class rooms with crossing discs (crossing_scenes.h), each
// deterministic in (seed, type, obstacle count, index); docs/scene-format.md, "Generated scene sets".
#include <filesystem>
#include <optional>
#include <random>

#include "app/commands.h"
#include "app/shared_options.h"
#include "planner/core/progress.h"
#include "planner/scene/crossing_scenes.h"
#include "planner/scene/map_generator.h"
#include "planner/scene/scene_io.h"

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
  int moving = -1;    // discs per scene; -1: 0 (paper) or 1-2 drawn per scene (crossing)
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

/// The crossing family: per_type rooms of each type (scene index t * per_type + j for the t-th type); "random"
/// draws each room's type.
void crossingScenes(const GenArgs& a, Progress& progress) {
  CrossingSceneOptions c;
  if (a.size > 0) c.min_size = c.max_size = a.size;
  if (a.coverage >= 0) c.coverage = a.coverage;
  if (a.count > 0) c.min_obstacles = c.max_obstacles = a.count;
  if (a.moving >= 0) c.min_discs = c.max_discs = a.moving;
  for (size_t t = 0; t < a.types.size(); ++t) {
    c.type = a.types[t] == "random" ? std::nullopt : std::optional<MapType>(mapTypes({a.types[t]}).front());
    for (int j = 0; j < a.per_type; ++j) {
      const Scene s = generateCrossingScene(static_cast<int>(t) * a.per_type + j, a.seed, c);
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
                 "paper (square maps, Sec. III-C) | crossing (10-15 m rooms, 8-12 obstacles, 1-2 crossing discs)")
      ->capture_default_str();
  cmd.add_option("--per-type", args->per_type,
                 "maps per type (paper: per type and obstacle count) [paper 50, crossing 1]")
      ->check(CLI::Range(1, 100000));
  cmd.add_option("--types", args->types, "map types: rect, rotrect, poly; crossing also random (drawn per room)")
      ->delimiter(',')->capture_default_str();
  cmd.add_option("--size", args->size, "m, the square's side [paper 50, crossing 10-15 drawn per scene]")
      ->check(CLI::Range(6.0, 5000.0));
  cmd.add_option("--coverage", args->coverage, "area fraction of the obstacles [paper 0.40, crossing 0.15]")
      ->check(CLI::Range(0.0, 0.6));
  auto* count = cmd.add_option("--count", args->count, "obstacles per map [paper: --counts, crossing 8-12 drawn]")
                    ->check(CLI::Range(1, 1000000));
  cmd.add_option("--counts", args->counts, "paper: obstacle counts [30,40,50,60]")->delimiter(',')->excludes(count);
  cmd.add_option("--moving", args->moving,
                 "discs per scene crossing the start-goal line at 0.2-0.4 m/s, once or back and forth "
                 "[paper 0, crossing 1-2 drawn]")
      ->check(CLI::Range(0, 20));
  addQuietFlag(cmd, args->quiet, "no progress line");
  return [args]() {
    const bool paper = args->family == "paper";
    if (!paper && args->family != "crossing")
      throw InputError("", "--family", "'" + args->family + "': expected paper or crossing");
    if (!paper && !args->counts.empty()) throw InputError("", "--counts", "paper family only (crossing: --count)");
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
    else crossingScenes(*args, progress);
    progress.finish();
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
