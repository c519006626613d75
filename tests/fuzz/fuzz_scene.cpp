// libFuzzer target: parseScene on arbitrary bytes. Only InputError may escape parseScene; a scene it accepts must
// survive a save/load round trip unchanged (sceneToJson -> parseScene).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "planner/core/input_error.h"
#include "planner/scene/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stride::Scene s;
  try {
    s = stride::parseScene(text, "fuzz.json");
  } catch (const stride::InputError&) {
    return 0;
  }
  stride::Scene back;
  try {
    back = stride::parseScene(stride::sceneToJson(s).dump(2), "roundtrip.json");
  } catch (const stride::InputError& e) {
    std::fprintf(stderr, "accepted scene fails to reload: %s\n", e.what());
    std::abort();
  }
  if (!(back == s)) {
    std::fprintf(stderr, "scene round trip changed the scene\n");
    std::abort();
  }
  return 0;
}
