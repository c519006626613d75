// stride gen-maps --out DIR [--seed N] [--per 50] [--counts 30,40,50,60] [--types rect,rotrect,poly]
#include <filesystem>

#include "app/commands.h"
#include "planner/core/progress.h"
#include "planner/scene/map_generator.h"
#include "planner/scene/scene_io.h"

namespace stride::app {

Runner addGenMaps(CLI::App& cmd) {
  struct Args {
    std::string out;
    unsigned seed = 1;
    int per = 50;
    std::vector<int> counts{30, 40, 50, 60};
    std::vector<std::string> types{"rect", "rotrect", "poly"};
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("--out", args->out, "output folder (created if missing)")->required();
  cmd.add_option("--seed", args->seed, "random seed");
  cmd.add_option("--per", args->per, "maps per type and obstacle count");
  cmd.add_option("--counts", args->counts, "obstacle counts")->delimiter(',');
  cmd.add_option("--types", args->types, "map types: rect, rotrect, poly")->delimiter(',');
  cmd.add_flag("-q,--quiet", args->quiet, "no progress line");
  return [args]() {
    std::vector<MapType> types;
    for (const auto& t : args->types) {
      if (t == "rect") types.push_back(MapType::Rect);
      else if (t == "rotrect") types.push_back(MapType::RotRect);
      else if (t == "poly") types.push_back(MapType::Poly);
      else throw InputError("", "--types", "unknown map type \"" + t + "\" (expected rect, rotrect or poly)");
    }
    std::filesystem::create_directories(args->out);
    Progress progress("gen-maps", types.size() * args->counts.size() * args->per, args->quiet);
    for (MapType type : types)
      for (int count : args->counts)
        for (int i = 0; i < args->per; ++i) {
          Scene s = generateMap(type, count, i, args->seed);
          saveScene(s, args->out + "/" + s.name + ".json");
          progress.advance();
        }
    progress.finish();
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
