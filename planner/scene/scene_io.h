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
  /// Bytes of a scene file: 64 MiB. Parsing holds the JSON document, 3-6 times the text (measured: 330 MB peak for
  /// a 107 MB indented file, 277 MB for the same scene written compactly, 51 MB), so a file at the limit is parsed
  /// within about 400 MB of the 1 GB a big map may take in all. A 1 km map of 24,000 paper-like obstacles is 9 MB.
  std::uintmax_t max_file_bytes = 64u << 20;
  /// Vertices of all static obstacles together: 1,000,000. The planner's time and memory grow with them (inflation
  /// multiplies them, the seed path rasterizes them, the exact checks read them); a 1 km map of 24,000 paper-like
  /// obstacles has about 135,000 (5.5 per polygon, 4 per rectangle), a map of 100,000 squares 400,000.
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
