#pragma once
// Reading and writing scenes (format sc-scene/1, docs/scene-format.md).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/scene/scene.h"

namespace stride {

inline constexpr const char* kSceneFormat = "sc-scene/1";

/// Bounds on a scene's size, checked before the work that grows with it (docs/scene-format.md, "Size limits"):
/// larger input is refused with an InputError naming the file, the field and the limit, not left to exhaust the
/// memory or the time of the planner.
struct SceneLimits {
  /// Bytes of a scene file: 64 MiB. Parsing holds the JSON document, about 10 times the text (measured: 1.3 GB
  /// peak for a 110 MB file), so 64 MiB keeps parsing within the 1 GB that a 1 km map of 24,000 obstacles may
  /// use in all; such a map is 9 MB, and a map of 100,000 paper-like obstacles 36 MB.
  std::uintmax_t max_file_bytes = 64u << 20;
  /// Vertices of all static obstacles together: 1,000,000. The planner's cost and memory grow with them
  /// (inflation, the seed path's rasterization, the exact checks); a 1 km map of 24,000 obstacles has 150,000.
  size_t max_total_vertices = 1000000;
};

/// Parses and validates a scene. Every problem throws InputError naming `file`, the JSON path and the problem:
/// malformed JSON, wrong or missing format tag, missing fields, non-finite numbers, degenerate / self-intersecting /
/// clockwise / non-convex polygons, start or goal outside the workspace shrunk by the robot radius or inside an
/// inflated obstacle, path times that do not increase, unknown loop modes.
/// More than `limits.max_total_vertices` static obstacle vertices throws before they are read.
Scene parseScene(const std::string& text, const std::string& file, const SceneLimits& limits = {});

/// Reads `path` (refused beyond limits.max_file_bytes) and parses it (errors name the path).
Scene loadScene(const std::string& path, const SceneLimits& limits = {});

/// Checks the semantic rules on an in-memory scene (the same checks as parseScene, the vertex limit included);
/// throws InputError with `file` and the JSON path of the field at fault.
void validateScene(const Scene& scene, const std::string& file, const SceneLimits& limits = {});

nlohmann::ordered_json sceneToJson(const Scene& scene);

/// Writes the scene atomically; loadScene of the result gives back an equal scene.
void saveScene(const Scene& scene, const std::string& path);

bool operator==(const Scene& a, const Scene& b);

}  // namespace stride
