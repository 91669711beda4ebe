#pragma once
// What every page of the report shares: the style sheet, the page head, a
// section and a figure with its caption.

#include <string>

namespace plume::scenarios::report {

// <!DOCTYPE html> … <body>, with the report's style sheet and `title`.
std::string page_head(const std::string& title);
std::string section(const std::string& id, const std::string& title, const std::string& body_html);
std::string figure(const std::string& svg, const std::string& caption_html);

}  // namespace plume::scenarios::report
