#pragma once
// Reading and writing scenes (format sc-scene/1, docs/scene-format.md).
#include <nlohmann/json.hpp>
#include <string>

#include "planner/scene/scene.h"

namespace stride {

inline constexpr const char* kSceneFormat = "sc-scene/1";

/// Parses and validates a scene. Every problem throws InputError naming `file`, the JSON path and the problem:
/// malformed JSON, wrong or missing format tag, missing fields, non-finite numbers, degenerate / self-intersecting /
/// clockwise / non-convex polygons, start or goal outside the workspace shrunk by the robot radius or inside an
/// inflated obstacle, path times that do not increase, unknown loop modes.
Scene parseScene(const std::string& text, const std::string& file);

/// Reads `path` and parses it (errors name the path).
Scene loadScene(const std::string& path);

/// Checks the semantic rules on an in-memory scene (the same checks as parseScene); throws InputError with `file`
/// and the JSON path of the field at fault.
void validateScene(const Scene& scene, const std::string& file);

nlohmann::ordered_json sceneToJson(const Scene& scene);

/// Writes the scene atomically; loadScene of the result gives back an equal scene.
void saveScene(const Scene& scene, const std::string& path);

bool operator==(const Scene& a, const Scene& b);

}  // namespace stride
