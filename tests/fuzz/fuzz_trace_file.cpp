// libFuzzer target: parseTrace on arbitrary bytes. Only InputError may escape; an accepted trace must animate
// (TraceAnimation decodes every event without throwing) and reload from its own document with the same events.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "planner/core/input_error.h"
#include "planner/corridor/trace_io.h"
#include "render/trace_animation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stride::TraceFile t;
  try {
    t = stride::parseTrace(text, "fuzz.json");
  } catch (const stride::InputError&) {
    return 0;
  }
  stride::Scene scene;
  try {
    stride::TraceAnimation anim(scene, t.events);
    for (int e = 0; e < anim.events(); ++e) anim.snapshotAtEvent(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "accepted trace does not animate: %s\n", e.what());
    std::abort();
  }
  nlohmann::ordered_json doc = {{"format", stride::kTraceFormat}, {"scene", t.scene}, {"events", t.events}};
  try {
    if (stride::parseTrace(doc.dump(), "roundtrip.json").events != t.events) {
      std::fprintf(stderr, "trace round trip changed the events\n");
      std::abort();
    }
  } catch (const stride::InputError& e) {
    std::fprintf(stderr, "accepted trace fails to reload: %s\n", e.what());
    std::abort();
  }
  return 0;
}
