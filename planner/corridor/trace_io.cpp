#include "planner/corridor/trace_io.h"

#include "planner/core/atomic_file.h"
#include "planner/scene/json_reader.h"

namespace stride {
namespace {

constexpr int kMaxId = 1000000;

void points(const JsonField& f) {
  for (size_t i = 0, n = f.arraySize(); i < n; ++i) f[i].point();
}

void polytope(const JsonField& f) {
  JsonField P = f["P"], b = f["b"];
  if (P.arraySize() != b.arraySize()) b.fail("b must have one entry per row of P");
  for (size_t i = 0; i < P.arraySize(); ++i) P[i].point(), b[i].number();
  points(f["vertices"]);
}

void ellipse(const JsonField& f) {
  JsonField C = f["C"];
  if (C.arraySize() != 2) C.fail("expected a 2 x 2 matrix");
  C[0].point(), C[1].point();
  f["d"].point();
}

void pointOrNull(const JsonField& f) {
  if (!f.value().is_null()) f.point();
}

/// Checks one event's fields against its type (trace.cpp writes them).
void checkEvent(const JsonField& e) {
  if (!e.value().is_object()) e.fail("expected an object");
  const std::string type = e["type"].string();
  e["step"].string();
  if (type == "seed_path") {
    points(e["path"]);
  } else if (type == "seed") {
    e["point"].point();
  } else if (type == "iris_iteration") {
    e["iteration"].integer(0, kMaxId);
    ellipse(e["ellipse"]);
    polytope(e["polytope"]);
    e["contains_seed"].boolean();
    if (e.has("mvie")) ellipse(e["mvie"]);
  } else if (type == "polytope") {
    e["id"].integer(0, kMaxId);
    e["seed"].point();
    polytope(e["polytope"]);
    ellipse(e["ellipse"]);
  } else if (type == "chebyshev") {
    JsonField ids = e["ids"];
    if (ids.arraySize() != 2) ids.fail("expected 2 polytope ids");
    ids[0].integer(0, kMaxId), ids[1].integer(0, kMaxId);
    pointOrNull(e["center"]);
    if (!e["center"].value().is_null()) e["radius"].number();
  } else if (type == "line_intersect") {
    e["id"].integer(0, kMaxId);
    e["from"].point(), e["to"].point(), e["point"].point();
  } else if (type == "chain") {
    e["index"].integer(0, kMaxId);
    e["id"].integer(0, kMaxId);
    pointOrNull(e["waypoint"]);
  } else if (type == "finished") {
    e["ok"].boolean();
    e["message"].string();
  } else {
    e["type"].fail("unknown event type '" + type +
                   "' (expected seed_path, seed, iris_iteration, polytope, chebyshev, line_intersect, chain, "
                   "finished)");
  }
}

}  // namespace

TraceFile parseTrace(const std::string& text, const std::string& file) {
  const nlohmann::json j = JsonField::parse(text, file);
  JsonField root(j, file, "");
  root.requireFormat(kTraceFormat);
  TraceFile out;
  out.scene = root["scene"].string();
  JsonField events = root["events"];
  for (size_t i = 0, n = events.arraySize(); i < n; ++i) checkEvent(events[i]);
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(text);  // the events with their key order
  for (const auto& e : ordered["events"]) out.events.push_back(e);
  return out;
}

TraceFile loadTrace(const std::string& path) { return parseTrace(readFile(path), path); }

}  // namespace stride
