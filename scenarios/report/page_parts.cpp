#include "scenarios/report/page_parts.h"

#include "scenarios/report/svg_writer.h"

namespace plume::scenarios::report {

namespace {

constexpr const char* kCss = R"(
body { font-family: Helvetica, Arial, sans-serif; color: #222; margin: 0 auto; padding: 16px 24px 40px;
       max-width: 1420px; line-height: 1.4; background: #fafafa; }
h1 { font-size: 26px; margin: 8px 0 4px; }
h2 { font-size: 20px; margin: 32px 0 8px; border-bottom: 2px solid #ddd; padding-bottom: 4px; }
h3 { font-size: 16px; margin: 18px 0 6px; }
.seed { font-weight: normal; color: #666; font-size: 13px; }
.desc { color: #444; margin: 0 0 8px; }
dl.meta { display: grid; grid-template-columns: max-content auto; gap: 2px 14px; margin: 8px 0; font-size: 14px; }
dl.meta dt { color: #666; } dl.meta dd { margin: 0; }
nav { font-size: 14px; margin: 10px 0; } nav a { margin-right: 14px; color: #0b5cad; }
.table-wrap { overflow-x: auto; }
table { border-collapse: collapse; font-size: 13px; background: #fff; }
th, td { border: 1px solid #d0d0d0; padding: 4px 7px; text-align: left; vertical-align: top; }
th { background: #eef1f5; }
tr.paper td { background: #f6f6f6; color: #555; font-style: italic; }
.figrow { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; margin-bottom: 12px; }
figure { margin: 0; background: #fff; border: 1px solid #e0e0e0; padding: 8px; }
figure svg { display: block; }
figcaption { font-size: 13px; color: #333; margin-top: 4px; width: 0; min-width: 100%; }
ul.decl { margin: 4px 0 0; padding-left: 18px; }
.note { font-size: 13px; color: #555; max-width: 1100px; }
.warning { font-size: 14px; color: #8a1c00; background: #fff1ec; border: 1px solid #e8b4a0; padding: 6px 10px; }
.params-grid { display: flex; flex-wrap: wrap; gap: 14px; align-items: flex-start; }
table.params caption { text-align: left; font-weight: bold; padding: 2px 0 4px; }
table.params td:first-child code { font-size: 12px; }
footer { margin-top: 36px; font-size: 12px; color: #777; }
)";

}  // namespace

std::string page_head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape_xml(title) +
         "</title>\n<style>" + kCss + "</style>\n</head>\n<body>\n";
}

std::string section(const std::string& id, const std::string& title, const std::string& body_html) {
  return "<section id=\"" + id + "\">\n<h2>" + escape_xml(title) + "</h2>\n" + body_html + "</section>\n";
}

std::string figure(const std::string& svg, const std::string& caption_html) {
  return "<figure>" + svg + "<figcaption>" + caption_html + "</figcaption></figure>\n";
}

}  // namespace plume::scenarios::report
