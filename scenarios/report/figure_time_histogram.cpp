#include "scenarios/report/figure_time_histogram.h"

#include <algorithm>

#include "scenarios/report/histogram.h"
#include "scenarios/report/palette.h"
#include "scenarios/report/plot_axes.h"

namespace plume::scenarios::report {

namespace {

bool counted(const Score& s) { return s.outcome == Outcome::kSuccess && s.t_d_s.has_value(); }

}  // namespace

BarChartSpec time_histogram_spec(const std::vector<Score>& scores, const std::vector<std::string>& declarators) {
  double top_s = 0.0;
  for (const Score& s : scores) {
    if (counted(s)) top_s = std::max(top_s, *s.t_d_s);
  }
  // T_D is mission time, never negative; bins start at 0.
  const std::vector<double> edges = edges_covering(top_s, 10);
  BarChartSpec spec;
  spec.title = "Time cost T_D histogram";
  spec.categories = bin_labels(edges, decimals_for_step(edges[1] - edges[0]));
  spec.x_label = "time cost for declaration T_D (s)";
  spec.y_label = "successful declarations";
  spec.width_px = 640.0;
  spec.integer_values = true;
  spec.label_zeros = false;
  for (const std::string& d : declarators) {
    std::vector<double> t;
    for (const Score& s : scores) {
      if (s.declarator == d && counted(s)) t.push_back(*s.t_d_s);
    }
    const Histogram h = make_histogram(t, edges);
    BarSeries series{declarator_display_name(d), declarator_colour(d), {}, false, {}};
    for (const std::uint32_t c : h.counts) series.values.push_back(c);
    spec.series.push_back(std::move(series));
  }
  return spec;
}

}  // namespace plume::scenarios::report
