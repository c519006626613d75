// libFuzzer target: parsePlan on arbitrary bytes. Only InputError may escape; an accepted plan, written again with
// planToJson, must reload, and writing that reloaded plan must give the same text (the reader keeps every field).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "planner/core/input_error.h"
#include "planner/mpc/plan_io.h"

namespace {

std::string written(const stride::PlanFile& p) {
  return stride::planToJson(p.plan, p.options, p.scene, stride::corridorToJson(p.corridor, p.scene, {})).dump(1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stride::PlanFile p;
  try {
    p = stride::parsePlan(text, "fuzz.json");
  } catch (const stride::InputError&) {
    return 0;
  }
  const std::string once = written(p);
  std::string twice;
  try {
    twice = written(stride::parsePlan(once, "roundtrip.json"));
  } catch (const stride::InputError& e) {
    std::fprintf(stderr, "accepted plan fails to reload: %s\n", e.what());
    std::abort();
  }
  if (once != twice) {
    std::fprintf(stderr, "plan round trip changed the document\n");
    std::abort();
  }
  return 0;
}
