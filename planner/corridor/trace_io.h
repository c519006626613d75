#pragma once
// Reading a construction trace back (format sc-trace/1, docs/corridor-format.md), so that a saved trace can be
// animated again without building the corridor: `stride corridor SCENE --from-trace trace.json --video out.mp4`.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace stride {

inline constexpr const char* kTraceFormat = "sc-trace/1";

struct TraceFile {
  std::string scene;                           ///< name of the scene the trace was recorded on
  std::vector<nlohmann::ordered_json> events;  ///< as TraceRecorder::events(), each checked against its type
};

/// Parses a trace document. Every event must have a known "type", a "step" text and that type's fields with the
/// types TraceRecorder writes (points [x, y], polytopes {P, b, vertices}, ellipses {C, d}, whole-number ids);
/// errors (InputError) name the file, the JSON path (e.g. "events[12].polytope.P[2]") and the problem.
TraceFile parseTrace(const std::string& text, const std::string& file);
TraceFile loadTrace(const std::string& path);

}  // namespace stride
