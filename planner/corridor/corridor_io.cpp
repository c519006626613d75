#include "planner/corridor/corridor_io.h"

#include <cmath>
#include <limits>

#include "planner/core/atomic_file.h"
#include "planner/corridor/trace.h"
#include "planner/scene/json_reader.h"

namespace stride {

using nlohmann::ordered_json;

namespace {

/// A face as stored: a row that is already a unit normal (within 4 ulps, as addFace leaves them) is kept bit for
/// bit, so a corridor written and read again is the same corridor; any other row is normalized by addFace.
void addStoredFace(HPolytope& h, const Vec2& a, double c) {
  if (std::abs(a.norm() - 1) > 4 * std::numeric_limits<double>::epsilon()) return h.addFace(a, c);
  h.addUnitFace(a, c);
}

}  // namespace

ordered_json corridorToJson(const Corridor& c, const std::string& scene_name, const CorridorTiming& timing) {
  ordered_json polys = ordered_json::array(), wps = ordered_json::array(), seed = ordered_json::array(),
               radii = ordered_json::array();
  for (const auto& p : c.polytopes) {
    ordered_json j = toJson(p.polytope);
    j["seed"] = toJson(p.seed);
    j["ellipse"] = toJson(p.ellipse);
    polys.push_back(j);
  }
  for (const auto& w : c.waypoints) wps.push_back(toJson(w));
  for (const auto& r : c.overlap_radius) radii.push_back(r);
  for (const auto& s : c.seed_path) seed.push_back(toJson(s));
  return {{"format", kCorridorFormat},
          {"scene", scene_name},
          {"polytopes", polys},
          {"waypoints", wps},
          {"overlap_radius", radii},
          {"seed_path", seed},
          {"timing_ms", {{"seed_path", timing.seed_path_ms}, {"corridor", timing.corridor_ms}}}};
}

Corridor parseCorridor(const std::string& text, const std::string& file) {
  nlohmann::json j = JsonField::parse(text, file);
  return parseCorridor(JsonField(j, file, ""));
}

Corridor parseCorridor(const JsonField& root) {
  root.requireFormat(kCorridorFormat);
  Corridor c;
  JsonField polys = root["polytopes"];
  for (size_t i = 0, n = polys.arraySize(); i < n; ++i) {
    JsonField P = polys[i]["P"], b = polys[i]["b"];
    if (P.arraySize() != b.arraySize()) b.fail("b must have one entry per row of P");
    if (P.arraySize() < 3) P.fail("a bounded polytope needs at least 3 faces");
    CorridorPolytope cp;
    for (size_t f = 0; f < P.arraySize(); ++f) {
      Vec2 a = P[f].point();
      if (a.norm() == 0) P[f].fail("face normal is zero");
      addStoredFace(cp.polytope, a, b[f].number());
    }
    if (polys[i].has("seed")) cp.seed = polys[i]["seed"].point();
    if (polys[i].has("ellipse")) {
      JsonField C = polys[i]["ellipse"]["C"];
      if (C.arraySize() != 2) C.fail("expected a 2 x 2 matrix");
      Vec2 r0 = C[0].point(), r1 = C[1].point();
      cp.ellipse.C << r0.x(), r0.y(), r1.x(), r1.y();
      cp.ellipse.d = polys[i]["ellipse"]["d"].point();
    }
    c.polytopes.push_back(cp);
  }
  JsonField wps = root["waypoints"];
  for (size_t i = 0, n = wps.arraySize(); i < n; ++i) c.waypoints.push_back(wps[i].point());
  if (c.waypoints.size() != c.polytopes.size())
    wps.fail("expected one waypoint per polytope (" + std::to_string(c.polytopes.size()) + "), got " +
             std::to_string(c.waypoints.size()));
  if (root.has("overlap_radius")) {
    JsonField r = root["overlap_radius"];
    for (size_t i = 0, n = r.arraySize(); i < n; ++i) c.overlap_radius.push_back(r[i].number());
  }
  JsonField seed = root["seed_path"];
  for (size_t i = 0, n = seed.arraySize(); i < n; ++i) c.seed_path.push_back(seed[i].point());
  return c;
}

Corridor loadCorridor(const std::string& path) { return parseCorridor(readFile(path), path); }

}  // namespace stride
