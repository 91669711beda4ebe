#include "scenarios/json_depth.h"

namespace plume::scenarios {

JsonDepth json_nesting_depth(std::string_view text, std::size_t limit) {
  JsonDepth out;
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > out.depth) out.depth = depth;
      if (depth > limit) {
        out.over_limit = true;
        out.offset = i;
        return out;
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return out;
}

}  // namespace plume::scenarios
