// libFuzzer target: parseCorridor on arbitrary bytes. Only InputError may escape; an accepted corridor must
// survive a write/read round trip (corridorToJson -> parseCorridor) with the same polytopes and waypoints.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "planner/core/input_error.h"
#include "planner/corridor/corridor_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stride::Corridor c;
  try {
    c = stride::parseCorridor(text, "fuzz.json");
  } catch (const stride::InputError&) {
    return 0;
  }
  stride::Corridor back;
  try {
    back = stride::parseCorridor(stride::corridorToJson(c, "fuzz", {}).dump(1), "roundtrip.json");
  } catch (const stride::InputError& e) {
    std::fprintf(stderr, "accepted corridor fails to reload: %s\n", e.what());
    std::abort();
  }
  bool same = back.polytopes.size() == c.polytopes.size() && back.waypoints == c.waypoints &&
              back.seed_path == c.seed_path;
  // Faces are re-normalized on reading (HPolytope::addFace), which may move a coefficient by a few ulps: compare
  // with a relative tolerance of 1e-12.
  auto close = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(x)); };
  for (size_t i = 0; same && i < c.polytopes.size(); ++i) {
    const auto &a = c.polytopes[i].polytope, &r = back.polytopes[i].polytope;
    same = a.faces() == r.faces();
    for (int f = 0; same && f < a.faces(); ++f)
      same = close(a.P(f, 0), r.P(f, 0)) && close(a.P(f, 1), r.P(f, 1)) && close(a.b(f), r.b(f));
  }
  if (!same) {
    std::fprintf(stderr, "corridor round trip changed the corridor\n");
    std::abort();
  }
  return 0;
}
