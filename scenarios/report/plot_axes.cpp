#include "scenarios/report/plot_axes.h"

#include <algorithm>
#include <cmath>

namespace plume::scenarios::report {

namespace {

const Paint kGrid = Paint().with_stroke("#e3e3e3", 1.0);
const Paint kFrame = Paint().with_stroke("#444", 1.0);
const TextStyle kTickText{11.0, Anchor::kMiddle, "#333", false, 0.0};

}  // namespace

double nice_step(double lo, double hi, int target, double min_step) {
  const double span = hi - lo;
  if (!(span > 0.0) || target < 1) return std::max(1.0, min_step);
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double m = r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0;
  return std::max(m * mag, min_step);
}

std::vector<double> nice_ticks(double lo, double hi, int target, double min_step) {
  const double step = nice_step(lo, hi, target, min_step);
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first;; k += 1.0) {
    const double v = k * step;
    if (v > hi + step * 1e-9) break;
    ticks.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
    if (ticks.size() > 1000) break;  // guards a degenerate range
  }
  return ticks;
}

int decimals_for_step(double step) {
  int d = 0;
  while (d < 6 && std::fabs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

Axes::Axes(const PlotRect& rect, const AxisSpec& x, const AxisSpec& y)
    : rect_(rect), x_spec_(x), y_spec_(y) {
  x_ = {x.lo, x.hi, rect.left, rect.right()};
  y_ = {y.lo, y.hi, rect.bottom(), rect.top};
}

Axes Axes::equal_aspect(const PlotRect& rect, const AxisSpec& x, const AxisSpec& y) {
  const double ppu = std::min(rect.width / (x.hi - x.lo), rect.height / (y.hi - y.lo));
  PlotRect r = rect;
  r.width = ppu * (x.hi - x.lo);
  r.height = ppu * (y.hi - y.lo);
  r.left = rect.left + 0.5 * (rect.width - r.width);
  r.top = rect.top + 0.5 * (rect.height - r.height);
  return Axes(r, x, y);
}

void Axes::draw_background(SvgWriter& svg) const {
  svg.rect(rect_.left, rect_.top, rect_.width, rect_.height, Paint().with_fill("#fff"));
  for (double t : nice_ticks(x_spec_.lo, x_spec_.hi, x_spec_.target_ticks)) {
    svg.line({x_(t), rect_.top}, {x_(t), rect_.bottom()}, kGrid);
  }
  for (double t : nice_ticks(y_spec_.lo, y_spec_.hi, y_spec_.target_ticks)) {
    svg.line({rect_.left, y_(t)}, {rect_.right(), y_(t)}, kGrid);
  }
}

void Axes::draw_frame(SvgWriter& svg) const {
  svg.rect(rect_.left, rect_.top, rect_.width, rect_.height, kFrame);
  std::vector<std::pair<double, std::string>> x_ticks = x_spec_.labelled_ticks;
  if (x_ticks.empty()) {
    const int xd = decimals_for_step(nice_step(x_spec_.lo, x_spec_.hi, x_spec_.target_ticks));
    for (double t : nice_ticks(x_spec_.lo, x_spec_.hi, x_spec_.target_ticks)) x_ticks.emplace_back(t, fixed(t, xd));
  }
  for (const auto& [t, text] : x_ticks) {
    svg.line({x_(t), rect_.bottom()}, {x_(t), rect_.bottom() + 4.0}, kFrame);
    svg.text({x_(t), rect_.bottom() + 16.0}, text, kTickText);
  }
  const int yd = decimals_for_step(nice_step(y_spec_.lo, y_spec_.hi, y_spec_.target_ticks));
  TextStyle ytick = kTickText;
  ytick.anchor = Anchor::kEnd;
  for (double t : nice_ticks(y_spec_.lo, y_spec_.hi, y_spec_.target_ticks)) {
    svg.line({rect_.left - 4.0, y_(t)}, {rect_.left, y_(t)}, kFrame);
    svg.text({rect_.left - 7.0, y_(t) + 4.0}, fixed(t, yd), ytick);
  }
  TextStyle label{13.0, Anchor::kMiddle, "#222", false, 0.0};
  svg.text({rect_.left + 0.5 * rect_.width, rect_.bottom() + 36.0}, x_spec_.label, label);
  label.rotate_deg = -90.0;
  svg.text({rect_.left - 44.0, rect_.top + 0.5 * rect_.height}, y_spec_.label, label);
}

}  // namespace plume::scenarios::report
