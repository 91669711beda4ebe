#pragma once
// The agent's behavior modes and the declared transitions between them
// (subsumption, paper section II: Return-Home, raised by Declare-Source,
// inhibits Maintain-Plume, which inhibits Reacquire-Plume, which inhibits
// Find-Plume). Values go on the wire (VehicleState.mode).
#include <cstdint>
#include <string_view>

namespace plume::vehicles {

enum class Mode : std::uint8_t {
  kFindPlume = 0,
  kMaintainPlume = 1,
  kReacquirePlume = 2,
  kReturnHome = 3,
  kDone = 4,
};

struct ModeTransition {
  Mode from;
  Mode to;
  std::string_view why;
};

// Every allowed transition; anything else is a bug (asserted by the agent).
inline constexpr ModeTransition kModeTransitions[] = {
    {Mode::kFindPlume, Mode::kMaintainPlume, "first detection"},
    {Mode::kMaintainPlume, Mode::kReacquirePlume, "no detection for T_above + T_below; LCDP recorded"},
    {Mode::kReacquirePlume, Mode::kMaintainPlume, "detection during the cloverleaf"},
    {Mode::kReacquirePlume, Mode::kFindPlume, "N_re cloverleafs without a detection"},
    {Mode::kFindPlume, Mode::kReturnHome, "T_max passed, or a cooperative declaration ended the search"},
    {Mode::kMaintainPlume, Mode::kReturnHome, "every enabled declarator declared, a cooperative declaration ended the search, or T_max passed"},
    {Mode::kReacquirePlume, Mode::kReturnHome, "every enabled declarator declared, a cooperative declaration ended the search, or T_max passed"},
    {Mode::kReturnHome, Mode::kDone, "arrived within the home radius"},
};

// Return-Home and Done: the search is over (its declarators declared, a
// cooperative declaration ended it, or T_max passed).
constexpr bool search_over(Mode mode) { return mode == Mode::kReturnHome || mode == Mode::kDone; }

constexpr bool is_transition_allowed(Mode from, Mode to) {
  for (const ModeTransition& t : kModeTransitions) {
    if (t.from == from && t.to == to) return true;
  }
  return false;
}

constexpr std::string_view mode_name(Mode m) {
  switch (m) {
    case Mode::kFindPlume: return "find_plume";
    case Mode::kMaintainPlume: return "maintain_plume";
    case Mode::kReacquirePlume: return "reacquire_plume";
    case Mode::kReturnHome: return "return_home";
    case Mode::kDone: return "done";
  }
  return "unknown";
}

}  // namespace plume::vehicles
