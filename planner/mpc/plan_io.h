#pragma once
// The plan file, format sc-plan/1 (docs/mpc.md).
#include <nlohmann/json.hpp>
#include <string>

#include "planner/corridor/corridor_io.h"
#include "planner/mpc/sequential_mpc.h"

namespace stride {

inline constexpr const char* kPlanFormat = "sc-plan/1";

/// The plan document; `corridor` is the sc-corridor/1 document of the corridor the plan ran in.
nlohmann::ordered_json planToJson(const PlanResult& plan, const SequentialMpcOptions& options,
                                  const std::string& scene_name, const nlohmann::ordered_json& corridor);

}  // namespace stride
