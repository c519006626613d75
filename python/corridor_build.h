#pragma once
// What stride.build_corridor returns (stride.CorridorResult): the pipeline's result with the options and scene it
// was built for, and the construction trace when recorded. stride.plan and stride.run_digit take it, so that they
// plan with the options the corridor was built with, as the CLI does.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "planner/corridor/pipeline.h"

namespace stride::py {

struct CorridorBuild {
  CorridorPipelineResult result;
  CorridorPipelineOptions options;
  std::string scene;  ///< the scene's name
  bool traced = false;
  std::vector<nlohmann::ordered_json> trace;  ///< the events of sc-trace/1 when traced

  /// The corridor; throws std::runtime_error (stride.Error) when the build failed, with its reason.
  const Corridor& corridor() const;
};

/// validateScene with the scene's name as the file (the checks of loading a scene file; InputError).
void checkScene(const Scene& scene);

/// The JSON document as Python objects (dict, list, ...).
template <class Json>
pybind11::object pythonJson(const Json& j) {
  return pybind11::module_::import("json").attr("loads")(j.dump());
}

}  // namespace stride::py
