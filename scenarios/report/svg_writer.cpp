#include "scenarios/report/svg_writer.h"

#include "scenarios/xml_escape.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <utility>

namespace plume::scenarios::report {

namespace {

constexpr int kCoordDecimals = 2;  // 0.01 px: finer than any screen

std::string num(double v) { return fixed(v, kCoordDecimals); }

const char* anchor_name(Anchor a) {
  switch (a) {
    case Anchor::kStart: return "start";
    case Anchor::kMiddle: return "middle";
    case Anchor::kEnd: return "end";
  }
  return "start";
}

}  // namespace

std::string escape_xml(std::string_view text) { return xml_escape(text); }

std::size_t utf8_length(std::string_view text) {
  std::size_t n = 0;
  for (const unsigned char c : text) n += (c & 0xC0) != 0x80;  // skip continuation bytes
  return n;
}

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  // "-0.00" -> "0.00": a rounded-away negative sign carries no information.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

SvgWriter::SvgWriter(double width_px, double height_px, std::string_view title)
    : width_px_(width_px), height_px_(height_px) {
  out_ = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_px) + "\" height=\"" +
         num(height_px) + "\" viewBox=\"0 0 " + num(width_px) + " " + num(height_px) +
         "\" role=\"img\" font-family=\"Helvetica, Arial, sans-serif\">\n<title>" +
         escape_xml(title) + "</title>\n";
}

void SvgWriter::open_element(std::string_view name) {
  assert(!finished_);
  out_ += '<';
  out_ += name;
  ++elements_;
}

void SvgWriter::paint_attributes(const Paint& p) {
  if (!p.css_class.empty()) out_ += " class=\"" + escape_xml(p.css_class) + "\"";
  out_ += " fill=\"" + escape_xml(p.fill) + "\"";
  if (p.stroke != "none") {
    out_ += " stroke=\"" + escape_xml(p.stroke) + "\" stroke-width=\"" + num(p.stroke_width_px) + "\"";
    if (!p.dasharray.empty()) out_ += " stroke-dasharray=\"" + escape_xml(p.dasharray) + "\"";
  }
  if (p.opacity < 1.0) out_ += " opacity=\"" + fixed(p.opacity, 3) + "\"";
}

void SvgWriter::rect(double x, double y, double w, double h, const Paint& paint) {
  open_element("rect");
  out_ += " x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(std::max(w, 0.0)) +
          "\" height=\"" + num(std::max(h, 0.0)) + "\"";
  paint_attributes(paint);
  out_ += "/>\n";
}

void SvgWriter::circle(double cx, double cy, double r, const Paint& paint) {
  open_element("circle");
  out_ += " cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(std::max(r, 0.0)) + "\"";
  paint_attributes(paint);
  out_ += "/>\n";
}

void SvgWriter::line(Px a, Px b, const Paint& paint) {
  open_element("line");
  out_ += " x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" + num(b.y) + "\"";
  paint_attributes(paint);
  out_ += "/>\n";
}

void SvgWriter::polyline(const std::vector<Px>& points, const Paint& paint) {
  if (points.size() < 2) return;
  open_element("polyline");
  out_ += " points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) out_ += ' ';
    out_ += num(points[i].x) + "," + num(points[i].y);
  }
  out_ += "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  paint_attributes(paint);
  out_ += "/>\n";
}

void SvgWriter::polygon(const std::vector<Px>& points, const Paint& paint) {
  if (points.size() < 3) return;
  open_element("polygon");
  out_ += " points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) out_ += ' ';
    out_ += num(points[i].x) + "," + num(points[i].y);
  }
  out_ += "\"";
  paint_attributes(paint);
  out_ += "/>\n";
}

void SvgWriter::text(Px at, std::string_view content, const TextStyle& s) {
  open_element("text");
  out_ += " x=\"" + num(at.x) + "\" y=\"" + num(at.y) + "\" font-size=\"" + num(s.size_px) +
          "\" text-anchor=\"" + anchor_name(s.anchor) + "\" fill=\"" + escape_xml(s.fill) + "\"";
  if (s.bold) out_ += " font-weight=\"bold\"";
  if (s.rotate_deg != 0.0) {
    out_ += " transform=\"rotate(" + num(s.rotate_deg) + " " + num(at.x) + " " + num(at.y) + ")\"";
  }
  out_ += ">" + escape_xml(content) + "</text>\n";
}

void SvgWriter::begin_clip(double x, double y, double w, double h) {
  assert(!finished_);
  // A nested <svg> clips its children without a clipPath id, so the page's
  // many figures cannot collide on ids.
  out_ += "<svg x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
          "\" viewBox=\"" + num(x) + " " + num(y) + " " + num(w) + " " + num(h) + "\" overflow=\"hidden\">\n";
  ++open_clips_;
}

void SvgWriter::end_clip() {
  assert(open_clips_ > 0);
  out_ += "</svg>\n";
  --open_clips_;
}

std::string SvgWriter::finish() {
  assert(!finished_);
  while (open_clips_ > 0) end_clip();
  finished_ = true;
  out_ += "</svg>\n";
  return std::move(out_);
}

}  // namespace plume::scenarios::report
