// sweep.html: a sweep folder's page — the table of sweep.md and, per
// declarator, its success rate, mean error, share within 2 m and T_D against
// the first parameter, with 95 % intervals as error bars.

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "plume_version.h"
#include "scenarios/batch_runner.h"
#include "scenarios/durable_write.h"
#include "scenarios/report/figure_sweep.h"
#include "scenarios/report/markdown_html.h"
#include "scenarios/report/page_parts.h"
#include "scenarios/report/palette.h"
#include "scenarios/report/report.h"
#include "scenarios/report/svg_writer.h"
#include "scenarios/results_files.h"
#include "scenarios/results_summary.h"
#include "scenarios/sweep_grid.h"
#include "scenarios/sweep_results.h"

namespace plume::scenarios::report {

namespace {

using nlohmann::json;


std::optional<Interval> scaled_interval(const json& row, const std::string& key, double scale) {
  const std::optional<Interval> ci = interval_from_json(row, key);
  if (!ci) return std::nullopt;
  return Interval{scale * ci->lo, scale * ci->hi};
}

struct Metric {
  const char* key;       // figure in the summary row
  const char* ci_key;    // its interval
  const char* label;     // y axis
  double scale;          // 100 for percent
  bool share_of_successes;  // value = key / success
};

constexpr Metric kMetrics[] = {
    {"success_rate", "success_rate_ci95", "success rate (%)", 100.0, false},
    {"mean_error_m", "mean_error_m_ci95", "mean error (m)", 1.0, false},
    {"within_2m", "within_2m_share_ci95", "within 2 m (% of successes)", 100.0, true},
    {"mean_time_to_declare_s", "mean_time_to_declare_s_ci95", "T̄_D (s)", 1.0, false},
};

std::optional<double> value_of(const json& row, const Metric& m) {
  if (m.share_of_successes) {
    const auto share = share_of_successes(row, m.key);
    if (!share) return std::nullopt;
    return m.scale * *share;
  }
  const auto it = row.find(m.key);
  if (it == row.end() || !it->is_number()) return std::nullopt;
  return m.scale * it->get<double>();
}

// The series colours: the declarator palette's cycle, by series index.
std::string series_colour(std::size_t i) {
  static const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
  return kColours[i % (sizeof kColours / sizeof kColours[0])];
}

std::string plots_html(const json& sweep) {
  const json& params = sweep.at("plan").at("parameters");
  const json& points = sweep.at("points");
  const std::string first = params.at(0).at("pointer").get<std::string>();
  const json& first_values = params.at(0).at("values");
  bool numeric = true;
  for (const auto& v : first_values) numeric = numeric && v.is_number();
  std::vector<double> xs;
  std::vector<std::string> ticks;
  for (std::size_t i = 0; i < first_values.size(); ++i) {
    xs.push_back(numeric ? first_values[i].get<double>() : static_cast<double>(i));
    if (!numeric) ticks.push_back(sweep_value_text(first_values[i]));
  }
  auto x_index = [&](const json& v) {
    for (std::size_t i = 0; i < first_values.size(); ++i)
      if (first_values[i] == v) return i;
    return first_values.size();
  };
  // Series: one per combination of the other parameters, in grid order.
  std::vector<std::string> series_names;
  std::map<std::string, std::size_t> series_of;
  auto series_name = [&](const json& point) {
    std::string name;
    for (std::size_t k = 1; k < params.size(); ++k) {
      const std::string ptr = params[k].at("pointer").get<std::string>();
      name += (name.empty() ? "" : " ") + ptr.substr(ptr.rfind('/') + 1) + "=" + sweep_value_text(point.at("values").at(ptr));
    }
    return name;
  };
  for (const auto& p : points) {
    std::string name = series_name(p);
    if (series_of.emplace(name, series_names.size()).second) series_names.push_back(std::move(name));
  }
  std::vector<std::string> declarators;
  for (const auto& p : points) {
    for (const auto& [name, row] : p.at("declarators").items()) {
      if (std::find(declarators.begin(), declarators.end(), name) == declarators.end()) declarators.push_back(name);
    }
  }
  std::string html;
  for (const std::string& d : declarators) {
    html += "<h3>" + escape_xml(declarator_display_name(d)) + "</h3>\n<div class=\"figrow\">\n";
    for (const Metric& m : kMetrics) {
      SweepPlotSpec spec;
      spec.title = declarator_display_name(d) + ": " + m.label + " against " + first;
      spec.x_label = first;
      spec.y_label = m.label;
      spec.x = xs;
      spec.x_ticks = ticks;
      for (std::size_t s = 0; s < series_names.size(); ++s) {
        spec.series.push_back({series_names[s], series_colour(s), std::vector<std::optional<double>>(xs.size()),
                               std::vector<std::optional<Interval>>(xs.size())});
      }
      for (const auto& p : points) {
        const auto it = p.at("declarators").find(d);
        if (it == p.at("declarators").end()) continue;
        const std::size_t xi = x_index(p.at("values").at(first));
        SweepSeries& series = spec.series[series_of.at(series_name(p))];
        if (xi >= xs.size()) continue;
        series.y[xi] = value_of(*it, m);
        series.ci[xi] = scaled_interval(*it, m.ci_key, m.scale);
      }
      html += figure(sweep_plot_svg(spec), escape_xml(std::string(m.label)) + " of " +
                                               escape_xml(declarator_display_name(d)) + "; bars: 95 % intervals.");
    }
    html += "</div>\n";
  }
  return html;
}

}  // namespace

std::string sweep_report_html(const std::filesystem::path& sweep_dir) {
  const json sweep = read_json_file(sweep_dir / results_files::kSweep);
  std::string html = page_head("plume-swarm sweep: " + sweep.at("scenario").get<std::string>());
  html += "<header>\n<h1>Sweep: " + escape_xml(sweep.at("scenario").get<std::string>()) + "</h1>\n</header>\n";
  html += section("table", "Every point", "<div class=\"table-wrap\">" + markdown_to_html(sweep_markdown(sweep), 1) +
                                              "</div>\n<p class=\"note\">Each point's own report: points/&lt;folder&gt;/" +
                                              results_files::kReport + ".</p>\n");
  if (!sweep.at("points").empty()) {
    html += section("plots", "Figures against " + sweep.at("plan").at("parameters").at(0).at("pointer").get<std::string>(),
                    plots_html(sweep));
  }
  html += "<footer>Written by plume " + escape_xml(PLUME_VERSION_STRING) +
          ". Self-contained: no scripts, nothing fetched.</footer>\n</body>\n</html>\n";
  return html;
}

void write_sweep_report(const std::filesystem::path& sweep_dir) {
  write_text_file_atomically(sweep_dir / results_files::kSweepReport, sweep_report_html(sweep_dir));
}

}  // namespace plume::scenarios::report
