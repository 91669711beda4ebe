#include "scenarios/report/figure_outcomes.h"

#include "scenarios/paper_table1.h"
#include "scenarios/report/palette.h"
#include "scenarios/report/svg_writer.h"

namespace plume::scenarios::report {

namespace {

double pct(double n, double of) { return of > 0.0 ? 100.0 * n / of : 0.0; }

// Without the unit (the axis has it): "98.0" fits above a narrow bar.
std::string pct_label(double n, double of) { return fixed(pct(n, of), 1); }

}  // namespace

BarChartSpec outcomes_spec(const std::vector<std::pair<std::string, Summary>>& by_declarator) {
  // Every outcome's bar; the paper has the first three only (paper null
  // otherwise: 0 %), and the last three are drawn only when some declarator
  // has them.
  struct Category {
    const char* label;
    std::uint32_t Summary::*count;
    int PaperTable1Row::*paper;
    bool always;
  };
  static constexpr Category kCategories[] = {
      {"success", &Summary::success, &PaperTable1Row::success, true},
      {"spurious declaration", &Summary::spurious, &PaperTable1Row::spurious, true},
      {"over time", &Summary::over_time, &PaperTable1Row::over_time, true},
      {"lost", &Summary::lost, nullptr, false},
      {"rejected", &Summary::rejected, nullptr, false},
      {"search ended", &Summary::search_ended, nullptr, false},
  };
  std::vector<const Category*> shown;
  for (const Category& c : kCategories) {
    bool any = c.always;
    for (const auto& [name, m] : by_declarator) any = any || m.*c.count > 0;
    if (any) shown.push_back(&c);
  }
  BarChartSpec spec;
  spec.title = "Outcomes per declarator (whiskers: 95 % Wilson intervals of ours)";
  for (const Category* c : shown) spec.categories.push_back(c->label);
  spec.x_label = "outcome";
  spec.y_label = "share of runs (%)";
  spec.y_max = 110.0;
  spec.width_px = 640.0;
  for (const auto& [name, m] : by_declarator) {
    const double runs = m.runs;
    BarSeries ours{declarator_display_name(name) + " (ours, " + std::to_string(m.runs) + " runs)",
                   declarator_colour(name), {}, false, {}};
    for (const Category* c : shown) {
      const std::uint32_t n = m.*c->count;
      ours.values.push_back(pct(n, runs));
      ours.value_labels.push_back(pct_label(n, runs));
      const std::optional<Interval> ci = wilson_interval(n, m.runs);
      ours.intervals.push_back(ci ? std::optional<Interval>(Interval{100.0 * ci->lo, 100.0 * ci->hi}) : std::nullopt);
    }
    spec.series.push_back(std::move(ours));
    for (const PaperTable1Row& p : kPaperTable1) {
      if (p.declarator != name) continue;
      BarSeries paper{declarator_display_name(name) + " (paper, " + std::to_string(p.runs) + " runs)",
                      declarator_colour(name), {}, true, {}};
      for (const Category* c : shown) {
        const double n = c->paper ? p.*c->paper : 0.0;
        paper.values.push_back(pct(n, p.runs));
        paper.value_labels.push_back(pct_label(n, p.runs));
      }
      spec.series.push_back(std::move(paper));
    }
  }
  return spec;
}

}  // namespace plume::scenarios::report
