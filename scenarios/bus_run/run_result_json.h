#pragma once
// RunResult as JSON: how the scorer process (`plume score`) hands one run's
// result back to the multi-process runner. Doubles round-trip exactly, so a
// run across processes compares equal to the same run in one process.

#include <nlohmann/json.hpp>

#include "components/json/vector2_json.h"
#include "scenarios/run_result.h"

namespace plume::scenarios {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DeclarationRecord, declarator, t_s, p_m, lcdps_used)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LcdpRecord, t_s, p_m, flow_direction_rad, contact_leaf)

void to_json(nlohmann::json& j, const RunResult& r);
void from_json(const nlohmann::json& j, RunResult& r);

}  // namespace plume::scenarios
