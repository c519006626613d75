#pragma once
// The corridor file (format sc-corridor/1, docs/corridor-format.md).
#include <nlohmann/json.hpp>
#include <string>

#include "planner/corridor/corridor.h"
#include "planner/scene/json_reader.h"

namespace stride {

inline constexpr const char* kCorridorFormat = "sc-corridor/1";

struct CorridorTiming {
  double seed_path_ms = 0;
  double corridor_ms = 0;
};

nlohmann::ordered_json corridorToJson(const Corridor& c, const std::string& scene_name, const CorridorTiming& timing);

/// Parses a corridor file; errors name the file and JSON path (InputError).
Corridor parseCorridor(const std::string& text, const std::string& file);
/// The same for a corridor document inside another file (the plan file's "corridor"); paths start at root's.
Corridor parseCorridor(const JsonField& root);
Corridor loadCorridor(const std::string& path);

}  // namespace stride
