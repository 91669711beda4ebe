#include "scenarios/report/bar_chart.h"

#include <algorithm>
#include <cassert>

#include "scenarios/report/plot_axes.h"

namespace plume::scenarios::report {

namespace {

// Below the plot: category labels (slanted ones need the room) and the axis label.
constexpr double kBottomPx = 62.0;

Paint bar_paint(const BarSeries& s) {
  return s.outlined ? Paint().with_fill("#fff").with_stroke(s.colour, 1.5).with_dash("3 2")
                    : Paint().with_fill(s.colour).with_stroke("#333", 0.5);
}

}  // namespace

std::size_t bar_count(const BarChartSpec& spec) { return spec.categories.size() * spec.series.size(); }

std::string bar_chart_svg(const BarChartSpec& spec) {
  SvgWriter svg(spec.width_px, spec.height_px, spec.title);
  double top = 0.0;
  for (const BarSeries& s : spec.series) {
    assert(s.values.size() == spec.categories.size());
    for (const double v : s.values) top = std::max(top, v);
  }
  const double y_max = spec.y_max ? *spec.y_max : (top > 0.0 ? top * 1.15 : 1.0);
  const double min_step = spec.integer_values ? 1.0 : 0.0;
  const std::vector<double> ticks = nice_ticks(0.0, y_max, 5, min_step);

  // Legend rows on top, plot below them; room on the left for tick labels.
  std::vector<LegendEntry> legend;
  for (const BarSeries& s : spec.series) {
    legend.push_back({LegendEntry::Kind::kBox, s.name, bar_paint(s), MarkerShape::kSquare});
  }
  legend.insert(legend.end(), spec.extra_legend.begin(), spec.extra_legend.end());
  const double legend_px = draw_legend_rows(svg, {64.0, 18.0}, spec.width_px - 80.0, legend);
  const double top_px = 18.0 + legend_px + 6.0;
  const PlotRect rect{64.0, top_px, spec.width_px - 80.0, spec.height_px - top_px - kBottomPx};
  const Axes axes(rect, AxisSpec{spec.x_label, 0.0, 1.0, 1}, AxisSpec{spec.y_label, 0.0, y_max, 5});
  // Only the horizontal grid: x is categorical.
  svg.rect(rect.left, rect.top, rect.width, rect.height, Paint().with_fill("#fff"));
  for (const double t : ticks) {
    svg.line({rect.left, axes.y()(t)}, {rect.right(), axes.y()(t)}, Paint().with_stroke("#e3e3e3", 1.0));
  }

  const std::size_t nc = spec.categories.size();
  const std::size_t ns = spec.series.size();
  const double group_px = nc ? rect.width / static_cast<double>(nc) : rect.width;
  const double bar_px = ns ? std::min(48.0, 0.8 * group_px / static_cast<double>(ns)) : 0.0;
  const TextStyle value_text{10.0, Anchor::kMiddle, "#333", false, 0.0};
  // Labels wider than their group (many histogram bins) are slanted.
  std::size_t longest = 0;
  for (const std::string& c : spec.categories) longest = std::max(longest, utf8_length(c));
  const bool slant = 6.5 * static_cast<double>(longest) > 0.95 * group_px;
  const TextStyle category_text = slant ? TextStyle{10.0, Anchor::kEnd, "#333", false, -35.0}
                                        : TextStyle{11.0, Anchor::kMiddle, "#333", false, 0.0};
  for (std::size_t c = 0; c < nc; ++c) {
    const double centre = rect.left + (static_cast<double>(c) + 0.5) * group_px;
    const double first = centre - 0.5 * bar_px * static_cast<double>(ns);
    for (std::size_t s = 0; s < ns; ++s) {
      const BarSeries& series = spec.series[s];
      const double v = series.values[c];
      const double x = first + bar_px * static_cast<double>(s);
      const double y = axes.y()(std::min(v, y_max));
      svg.rect(x + 1.0, y, bar_px - 2.0, rect.bottom() - y, bar_paint(series).with_class("bar"));
      if (c < series.intervals.size() && series.intervals[c]) {
        const double mid = x + 0.5 * bar_px;
        const double lo = axes.y()(std::clamp(series.intervals[c]->lo, 0.0, y_max));
        const double hi = axes.y()(std::clamp(series.intervals[c]->hi, 0.0, y_max));
        const Paint whisker = Paint().with_stroke("#222", 1.0).with_class("interval");
        svg.line({mid, lo}, {mid, hi}, whisker);
        svg.line({mid - 3.0, lo}, {mid + 3.0, lo}, whisker);
        svg.line({mid - 3.0, hi}, {mid + 3.0, hi}, whisker);
      }
      if (spec.show_values && (spec.label_zeros || v != 0.0)) {
        const std::string label = c < series.value_labels.size() ? series.value_labels[c]
                                                                 : fixed(v, spec.value_decimals);
        svg.text({x + 0.5 * bar_px, y - 3.0}, label, value_text);
      }
    }
    svg.text({slant ? centre + 4.0 : centre, rect.bottom() + (slant ? 12.0 : 16.0)}, spec.categories[c], category_text);
  }

  // Frame and y axis; the x "axis" is the category labels, so its label only.
  svg.rect(rect.left, rect.top, rect.width, rect.height, Paint().with_stroke("#444", 1.0));
  const int yd = decimals_for_step(nice_step(0.0, y_max, 5, min_step));
  for (const double t : ticks) {
    svg.line({rect.left - 4.0, axes.y()(t)}, {rect.left, axes.y()(t)}, Paint().with_stroke("#444", 1.0));
    svg.text({rect.left - 7.0, axes.y()(t) + 4.0}, fixed(t, yd), TextStyle{11.0, Anchor::kEnd, "#333", false, 0.0});
  }
  svg.text({rect.left + 0.5 * rect.width, rect.bottom() + kBottomPx - 8.0}, spec.x_label,
           TextStyle{13.0, Anchor::kMiddle, "#222", false, 0.0});
  svg.text({rect.left - 44.0, rect.top + 0.5 * rect.height}, spec.y_label,
           TextStyle{13.0, Anchor::kMiddle, "#222", false, -90.0});

  return svg.finish();
}

}  // namespace plume::scenarios::report
