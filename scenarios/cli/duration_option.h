#pragma once
// The range every duration option of the plume commands accepts, so no
// value (1e300, nan, 1e-300) overflows or stalls the clocks it becomes.

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace plume::scenarios {

inline constexpr double kMinDurationOptionS = 1e-3;
inline constexpr double kMaxDurationOptionS = 1e6;  // 11.6 days

inline CLI::Validator duration_option_range() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        double v = 0.0;
        const bool parsed = CLI::detail::lexical_cast(input, v);
        if (parsed && std::isfinite(v) && v >= kMinDurationOptionS && v <= kMaxDurationOptionS) return {};
        return "expected seconds in [0.001, 1e6], found " + input;
      },
      "SECONDS in [0.001, 1e6]");
}

}  // namespace plume::scenarios
