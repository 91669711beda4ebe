#pragma once
// Cartesian axes for the report's plots: a linear map from data units to
// pixels, "nice" tick values (1, 2, 5 × 10^k) and the frame, grid, ticks and
// axis labels drawn around a plot's data area.

#include <string>
#include <utility>
#include <vector>

#include "scenarios/report/svg_writer.h"

namespace plume::scenarios::report {

struct LinearScale {
  double data_lo = 0.0, data_hi = 1.0;  // data units
  double px_lo = 0.0, px_hi = 1.0;      // pixels (px_hi < px_lo for a y axis)
  double operator()(double v) const {
    return px_lo + (v - data_lo) * (px_hi - px_lo) / (data_hi - data_lo);
  }
  double px_per_unit() const { return (px_hi - px_lo) / (data_hi - data_lo); }
};

// Ticks at multiples of a 1/2/5 × 10^k step covering [lo, hi], about
// `target` of them; lo < hi.
// `min_step` bounds the step from below (1 for counts: no ticks at 0.2 runs).
std::vector<double> nice_ticks(double lo, double hi, int target, double min_step = 0.0);
// The step nice_ticks uses.
double nice_step(double lo, double hi, int target, double min_step = 0.0);
// Digits after the point that print every multiple of `step` exactly.
int decimals_for_step(double step);

struct AxisSpec {
  std::string label;  // with the unit, e.g. "x (m)"
  double lo = 0.0, hi = 1.0;
  int target_ticks = 6;
  // Ticks with their own labels (a categorical axis); empty = nice ticks.
  std::vector<std::pair<double, std::string>> labelled_ticks = {};
};

// The data area of a plot inside its SVG, pixels.
struct PlotRect {
  double left = 0.0, top = 0.0, width = 1.0, height = 1.0;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

class Axes {
 public:
  Axes(const PlotRect& rect, const AxisSpec& x, const AxisSpec& y);
  // Same pixels per metre on both axes: the rect shrinks along the longer
  // side and is centred (maps must not distort distances).
  static Axes equal_aspect(const PlotRect& rect, const AxisSpec& x, const AxisSpec& y);

  const LinearScale& x() const { return x_; }
  const LinearScale& y() const { return y_; }
  Px at(double x, double y) const { return {x_(x), y_(y)}; }
  const PlotRect& rect() const { return rect_; }

  // Light grid and a white background under the data; call first.
  void draw_background(SvgWriter& svg) const;
  // Frame, ticks, tick labels and axis labels; call last, over the data.
  void draw_frame(SvgWriter& svg) const;

 private:
  PlotRect rect_;
  AxisSpec x_spec_, y_spec_;
  LinearScale x_, y_;
};

}  // namespace plume::scenarios::report
