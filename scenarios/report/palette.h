#pragma once
// The report's colours and marker shapes, in one place so every figure and
// its legend agree. Colours are from the Okabe–Ito set, which stays readable
// for colour-blind readers and in greyscale print.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scenarios/declarator_display_name.h"

namespace plume::scenarios::report {

enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond, kStar, kCross };

// Behavior modes (vehicles::Mode values) along a trajectory.
std::string mode_colour(std::uint8_t mode);
std::string mode_label(std::uint8_t mode);  // "Find-Plume", ...
inline constexpr std::uint8_t kModeCount = 5;

// Declarators: colour and marker, by name; unknown names get the next free
// entry of a fixed cycle (stable for a given name).
std::string declarator_colour(std::string_view declarator);
MarkerShape declarator_marker(std::string_view declarator);
using scenarios::declarator_display_name;  // scenarios/declarator_display_name.h

// A swarm's vehicles, by their index in the scenario: the ring of their
// LCDPs, so the figure shows whose LCDPs the swarm shares. Cycles past eight.
std::string vehicle_colour(std::size_t index);

// Outcome colours (success, spurious, over time, lost).
inline constexpr const char* kSuccessColour = "#009E73";
inline constexpr const char* kSpuriousColour = "#D55E00";
inline constexpr const char* kOverTimeColour = "#E69F00";
inline constexpr const char* kLostColour = "#7f7f7f";

inline constexpr const char* kSourceColour = "#F0E442";
inline constexpr const char* kHomeColour = "#000000";
inline constexpr const char* kLcdpColour = "#444444";
inline constexpr const char* kFlowArrowColour = "#6f8fb3";

}  // namespace plume::scenarios::report
