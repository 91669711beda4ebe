#include "scenarios/score.h"

namespace plume::scenarios {

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess: return "success";
    case Outcome::kSpurious: return "spurious";
    case Outcome::kOverTime: return "over_time";
    case Outcome::kLost: return "lost";
    case Outcome::kRejected: return "rejected";
    case Outcome::kSearchEnded: return "search_ended";
  }
  return "unknown";
}

std::optional<Outcome> outcome_from_string(std::string_view text) {
  for (Outcome o : {Outcome::kSuccess, Outcome::kSpurious, Outcome::kOverTime, Outcome::kLost, Outcome::kRejected,
                    Outcome::kSearchEnded}) {
    if (to_string(o) == text) return o;
  }
  return std::nullopt;
}

bool Score::operator==(const Score& o) const {
  return run == o.run && seed == o.seed && vehicle == o.vehicle && declarator == o.declarator &&
         outcome == o.outcome && x_m == o.x_m && y_m == o.y_m && t_s == o.t_s &&
         error_m == o.error_m && dx_m == o.dx_m && dy_m == o.dy_m && t_d_s == o.t_d_s &&
         t_from_home_s == o.t_from_home_s && near_source_t_s == o.near_source_t_s &&
         closest_neighbour_m == o.closest_neighbour_m && lcdp_stats == o.lcdp_stats && lcdps == o.lcdps &&
         reason == o.reason;
}

}  // namespace plume::scenarios
