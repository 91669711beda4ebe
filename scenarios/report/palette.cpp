#include "scenarios/report/palette.h"

#include "vehicles/mode.h"

namespace plume::scenarios::report {

std::string mode_colour(std::uint8_t mode) {
  switch (static_cast<vehicles::Mode>(mode)) {
    case vehicles::Mode::kFindPlume: return "#0072B2";
    case vehicles::Mode::kMaintainPlume: return "#009E73";
    case vehicles::Mode::kReacquirePlume: return "#E69F00";
    case vehicles::Mode::kReturnHome: return "#CC79A7";
    case vehicles::Mode::kDone: return "#7f7f7f";
  }
  return "#7f7f7f";
}

std::string mode_label(std::uint8_t mode) {
  switch (static_cast<vehicles::Mode>(mode)) {
    case vehicles::Mode::kFindPlume: return "Find-Plume";
    case vehicles::Mode::kMaintainPlume: return "Maintain-Plume";
    case vehicles::Mode::kReacquirePlume: return "Reacquire-Plume";
    case vehicles::Mode::kReturnHome: return "Return home";
    case vehicles::Mode::kDone: return "Done";
  }
  return "unknown mode";
}

namespace {

// The paper's two declarators first; others cycle through the rest.
constexpr const char* kDeclaratorColours[] = {"#D55E00", "#0072B2", "#CC79A7", "#56B4E9", "#000000"};
constexpr MarkerShape kDeclaratorMarkers[] = {MarkerShape::kTriangle, MarkerShape::kDiamond,
                                              MarkerShape::kSquare, MarkerShape::kCircle,
                                              MarkerShape::kCross};
constexpr std::size_t kCycle = sizeof kDeclaratorColours / sizeof kDeclaratorColours[0];

std::size_t declarator_slot(std::string_view name) {
  if (name == "siz_t") return 0;
  if (name == "siz_f") return 1;
  if (name == "swarm_siz_f" || name == "swarm_siz_f_mean_flow") return 3;  // the cooperative declarators: a fixed entry
  // std::hash of a string is not specified across libraries; a fixed sum is.
  std::size_t h = 0;
  for (const char c : name) h = h * 31 + static_cast<unsigned char>(c);
  return 2 + h % (kCycle - 2);
}

}  // namespace

std::string declarator_colour(std::string_view declarator) {
  return kDeclaratorColours[declarator_slot(declarator)];
}

MarkerShape declarator_marker(std::string_view declarator) {
  return kDeclaratorMarkers[declarator_slot(declarator)];
}

std::string vehicle_colour(std::size_t index) {
  // Okabe–Ito without its yellow (the source) and black (home).
  constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                      "#E69F00", "#56B4E9", "#882255", "#444444"};
  return kColours[index % (sizeof kColours / sizeof kColours[0])];
}

}  // namespace plume::scenarios::report
