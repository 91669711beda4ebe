#include "scenarios/report/figure_sweep.h"

#include <algorithm>
#include <cmath>

#include "scenarios/report/markers.h"
#include "scenarios/report/plot_axes.h"
#include "scenarios/report/svg_writer.h"

namespace plume::scenarios::report {

std::string sweep_plot_svg(const SweepPlotSpec& spec) {
  SvgWriter svg(spec.width_px, spec.height_px, spec.title);
  double lo = INFINITY, hi = -INFINITY;
  for (const SweepSeries& s : spec.series) {
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      if (s.y[i]) lo = std::min(lo, *s.y[i]), hi = std::max(hi, *s.y[i]);
      if (s.ci[i]) lo = std::min(lo, s.ci[i]->lo), hi = std::max(hi, s.ci[i]->hi);
    }
  }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double pad_y = 0.08 * (hi - lo);
  double x_lo = spec.x.empty() ? 0.0 : *std::min_element(spec.x.begin(), spec.x.end());
  double x_hi = spec.x.empty() ? 1.0 : *std::max_element(spec.x.begin(), spec.x.end());
  const bool categorical = !spec.x_ticks.empty();
  const double pad_x = categorical ? 0.5 : std::max(1e-9, 0.06 * (x_hi - x_lo));
  if (x_hi - x_lo < 1e-12) x_lo -= 1.0, x_hi += 1.0;

  std::vector<LegendEntry> legend;
  for (const SweepSeries& s : spec.series) {
    if (!s.name.empty()) legend.push_back({LegendEntry::Kind::kLine, s.name, Paint().with_stroke(s.colour, 2.0)});
  }
  const double legend_px = legend.empty() ? 0.0 : draw_legend_rows(svg, {64.0, 16.0}, spec.width_px - 80.0, legend);
  const double top_px = 14.0 + legend_px + 6.0;
  const PlotRect rect{64.0, top_px, spec.width_px - 84.0, spec.height_px - top_px - 48.0};
  AxisSpec x_axis{spec.x_label, x_lo - pad_x, x_hi + pad_x, 6};
  for (std::size_t i = 0; categorical && i < spec.x_ticks.size() && i < spec.x.size(); ++i) {
    x_axis.labelled_ticks.emplace_back(spec.x[i], spec.x_ticks[i]);
  }
  const Axes axes(rect, x_axis, AxisSpec{spec.y_label, lo - pad_y, hi + pad_y, 5});
  axes.draw_background(svg);
  svg.begin_clip(rect.left, rect.top, rect.width, rect.height);
  for (const SweepSeries& s : spec.series) {
    std::vector<Px> line;
    const Paint stroke = Paint().with_stroke(s.colour, 1.6);
    for (std::size_t i = 0; i < s.y.size() && i < spec.x.size(); ++i) {
      if (s.ci[i]) {
        const double x = axes.x()(spec.x[i]);
        const Paint bar = stroke.with_class("error-bar");
        svg.line({x, axes.y()(s.ci[i]->lo)}, {x, axes.y()(s.ci[i]->hi)}, bar);
        svg.line({x - 4.0, axes.y()(s.ci[i]->lo)}, {x + 4.0, axes.y()(s.ci[i]->lo)}, stroke);
        svg.line({x - 4.0, axes.y()(s.ci[i]->hi)}, {x + 4.0, axes.y()(s.ci[i]->hi)}, stroke);
      }
      if (!s.y[i]) {
        if (line.size() > 1) svg.polyline(line, stroke);
        line.clear();
        continue;
      }
      line.push_back(axes.at(spec.x[i], *s.y[i]));
    }
    if (line.size() > 1) svg.polyline(line, stroke);
    for (std::size_t i = 0; i < s.y.size() && i < spec.x.size(); ++i) {
      if (s.y[i]) {
        draw_marker(svg, MarkerShape::kCircle, axes.at(spec.x[i], *s.y[i]), 7.0,
                    Paint().with_fill(s.colour).with_stroke("#fff", 0.8).with_class("sweep-point"));
      }
    }
  }
  svg.end_clip();
  axes.draw_frame(svg);
  return svg.finish();
}

}  // namespace plume::scenarios::report
