#include "scenarios/report/figure_lcdp_statistics.h"

#include "scenarios/report/palette.h"
#include "scenarios/report/svg_writer.h"

namespace plume::scenarios::report {

namespace {

double pct(double n, double of) { return of > 0.0 ? 100.0 * n / of : 0.0; }

}  // namespace

BarChartSpec contact_leaf_spec(const std::vector<std::pair<std::string, Summary>>& by_declarator) {
  BarChartSpec spec;
  spec.title = "Where the LCDPs' Maintain-Plume episodes began";
  spec.categories = {"Find-Plume", "leaf 1", "leaf 2", "leaf 3 (down-flow)"};
  spec.x_label = "contact made in";
  spec.y_label = "share of LCDPs (%)";
  spec.y_max = 110.0;
  spec.width_px = 640.0;
  for (const auto& [name, m] : by_declarator) {
    double total = 0.0;
    for (const std::uint32_t c : m.lcdps.contact_origin) total += c;
    BarSeries series{declarator_display_name(name) + " (" + fixed(total, 0) + " LCDPs)", declarator_colour(name),
                     {}, false, {}};
    for (const std::uint32_t c : m.lcdps.contact_origin) {
      series.values.push_back(pct(c, total));
      series.value_labels.push_back(fixed(pct(c, total), 1));
    }
    spec.series.push_back(std::move(series));
  }
  return spec;
}

BarChartSpec lcdp_interval_spec(const std::vector<std::pair<std::string, Summary>>& by_declarator) {
  BarChartSpec spec;
  spec.title = "Time from one LCDP to the next";
  for (std::size_t i = 0; i < kLcdpIntervalBins; ++i) {
    spec.categories.push_back(i < kLcdpIntervalEdges_s.size()
                                  ? fixed(i ? kLcdpIntervalEdges_s[i - 1] : 0.0, 0) + "–" +
                                        fixed(kLcdpIntervalEdges_s[i], 0)
                                  : "≥ " + fixed(kLcdpIntervalEdges_s.back(), 0));
  }
  spec.x_label = "interval between successive LCDPs (s)";
  spec.y_label = "share of intervals (%)";
  spec.width_px = 640.0;
  spec.label_zeros = false;
  for (const auto& [name, m] : by_declarator) {
    const double total = m.lcdps.intervals();
    BarSeries series{declarator_display_name(name) + " (" + fixed(total, 0) + " intervals)",
                     declarator_colour(name), {}, false, {}};
    for (const std::uint32_t c : m.lcdps.interval_bins) {
      series.values.push_back(pct(c, total));
      series.value_labels.push_back(fixed(pct(c, total), 1));
    }
    spec.series.push_back(std::move(series));
  }
  return spec;
}

}  // namespace plume::scenarios::report
