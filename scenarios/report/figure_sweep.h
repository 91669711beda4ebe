#pragma once
// A sweep's metric against its first parameter: one line per combination of
// the other parameters, a marker per point and its 95 % interval as an error
// bar. A numeric parameter gets a linear x axis; any other is categorical.

#include <optional>
#include <string>
#include <vector>

#include "scenarios/confidence.h"

namespace plume::scenarios::report {

struct SweepSeries {
  std::string name;    // legend label ("n_min=6"); empty with a single series
  std::string colour;
  std::vector<std::optional<double>> y;          // one per x position; none = no value at that point
  std::vector<std::optional<Interval>> ci;       // same length as y
};

struct SweepPlotSpec {
  std::string title;  // the SVG's <title>
  std::string x_label, y_label;
  std::vector<double> x;               // positions (numeric parameter), or 0, 1, … (categorical)
  std::vector<std::string> x_ticks;    // labels of the positions when categorical; empty = numeric axis
  std::vector<SweepSeries> series;
  double width_px = 440.0, height_px = 300.0;
};

std::string sweep_plot_svg(const SweepPlotSpec& spec);

}  // namespace plume::scenarios::report
