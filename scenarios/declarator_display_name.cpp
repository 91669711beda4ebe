#include "scenarios/declarator_display_name.h"

#include <cctype>

namespace plume::scenarios {

std::string declarator_display_name(std::string_view declarator) {
  if (declarator == "swarm_siz_f") return "Cooperative SIZ_F";
  if (declarator == "swarm_siz_f_mean_flow") return "Cooperative SIZ_F (mean flow)";
  if (declarator == "swarm_siz_f_confirmed") return "Cooperative SIZ_F (confirmed)";
  std::string s(declarator);
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace plume::scenarios
