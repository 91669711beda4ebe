#pragma once
// Grouped bar charts: categories along x, one bar per series in each
// category. The histograms, the outcome chart and the per-vehicle comparison
// are all drawn by this one function.

#include <optional>
#include <string>
#include <vector>

#include "scenarios/report/markers.h"

#include "scenarios/confidence.h"

namespace plume::scenarios::report {

struct BarSeries {
  std::string name;             // legend label
  std::string colour;
  std::vector<double> values;   // one per category
  bool outlined = false;        // hollow bar (e.g. the paper's figures beside ours)
  // Printed above each bar; empty = the value with BarChartSpec::value_decimals.
  std::vector<std::string> value_labels;
  // 95 % interval of each bar, in the bars' units, drawn as a whisker; empty
  // or none = no whisker.
  std::vector<std::optional<Interval>> intervals = {};
};

struct BarChartSpec {
  std::string title;  // the SVG's <title>
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
  std::string x_label, y_label;
  double width_px = 640.0, height_px = 320.0;
  std::optional<double> y_max;       // default: largest value + headroom
  bool show_values = true;
  bool label_zeros = true;     // false: empty bins stay unlabelled (histograms)
  bool integer_values = false; // counts: y ticks at whole numbers only
  int value_decimals = 0;
  std::vector<LegendEntry> extra_legend;  // appended after the series
};

std::string bar_chart_svg(const BarChartSpec& spec);

// Bars (rects with a value) a chart of `spec` draws: categories × series.
std::size_t bar_count(const BarChartSpec& spec);

}  // namespace plume::scenarios::report
