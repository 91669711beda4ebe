#pragma once
// & < > " ' as XML entities: valid in text and in quoted attributes. Shared
// by the JUnit writer (expectations) and the report's SVG and HTML.

#include <string>
#include <string_view>

namespace plume::scenarios {

inline std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace plume::scenarios
