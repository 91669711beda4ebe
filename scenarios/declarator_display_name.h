#pragma once
// A declarator's name for readers (table.md, the report): "SIZ_T" for
// "siz_t"; "Cooperative SIZ_F" for the swarm's "swarm_siz_f", "Cooperative
// SIZ_F (mean flow)" for "swarm_siz_f_mean_flow", "Cooperative SIZ_F
// (confirmed)" for "swarm_siz_f_confirmed"; any other name in capitals.
#include <string>
#include <string_view>

namespace plume::scenarios {

std::string declarator_display_name(std::string_view declarator);

}  // namespace plume::scenarios
