#pragma once
// How deeply JSON text nests, found by a scan with no recursion, so a
// hostile file (80 KB of "[[[[...") is refused before anything walks it.

#include <cstddef>
#include <string_view>

namespace plume::scenarios {

// A scenario nests 5 levels deep; 64 leaves room for any real file.
inline constexpr std::size_t kMaxScenarioNestingDepth = 64;

struct JsonDepth {
  std::size_t depth = 0;        // the deepest nesting of [ and { outside strings
  std::size_t offset = 0;       // where `limit` was first passed (when it was)
  bool over_limit = false;
};

// Stops at the first place deeper than `limit`.
JsonDepth json_nesting_depth(std::string_view text, std::size_t limit = kMaxScenarioNestingDepth);

}  // namespace plume::scenarios
