#include "scenarios/report/figure_vehicles.h"

#include <algorithm>
#include <functional>
#include <optional>

#include "scenarios/report/palette.h"
#include "scenarios/report/svg_writer.h"

namespace plume::scenarios::report {

namespace {

// Declarators in first-seen order over all vehicles.
std::vector<std::string> declarators_of(const VehicleSummaries& by_vehicle) {
  std::vector<std::string> names;
  for (const auto& [vehicle, rows] : by_vehicle) {
    for (const auto& [name, m] : rows) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

// One bar per (vehicle, declarator); `value` gives its height and label
// (a vehicle without that declarator, or without a value, gets an empty bar
// labelled "–").
BarChartSpec per_vehicle(const VehicleSummaries& by_vehicle,
                         const std::function<std::optional<double>(const Summary&)>& value,
                         const std::function<std::optional<Interval>(const Summary&)>& interval, int decimals) {
  BarChartSpec spec;
  for (const auto& [vehicle, rows] : by_vehicle) spec.categories.push_back(vehicle);
  spec.x_label = "vehicle";
  spec.width_px = 640.0;
  spec.height_px = 300.0;
  for (const std::string& d : declarators_of(by_vehicle)) {
    BarSeries s{declarator_display_name(d), declarator_colour(d), {}, false, {}};
    for (const auto& [vehicle, rows] : by_vehicle) {
      std::optional<double> v;
      std::optional<Interval> ci;
      for (const auto& [name, m] : rows) {
        if (name == d) v = value(m), ci = interval(m);
      }
      s.values.push_back(v.value_or(0.0));
      s.intervals.push_back(ci);
      s.value_labels.push_back(v ? fixed(*v, decimals) : "–");
    }
    spec.series.push_back(std::move(s));
  }
  return spec;
}

}  // namespace

BarChartSpec vehicles_success_spec(const VehicleSummaries& by_vehicle) {
  BarChartSpec spec = per_vehicle(
      by_vehicle, [](const Summary& m) -> std::optional<double> { return 100.0 * m.success_rate; },
      [](const Summary& m) -> std::optional<Interval> {
        if (!m.success_rate_ci95) return std::nullopt;
        return Interval{100.0 * m.success_rate_ci95->lo, 100.0 * m.success_rate_ci95->hi};
      },
      1);
  spec.title = "Success rate per vehicle (whiskers: 95 % intervals)";
  spec.y_label = "success rate (%)";
  spec.y_max = 110.0;
  return spec;
}

BarChartSpec vehicles_error_spec(const VehicleSummaries& by_vehicle) {
  BarChartSpec spec = per_vehicle(
      by_vehicle, [](const Summary& m) { return m.mean_error_m; }, [](const Summary& m) { return m.mean_error_m_ci95; },
      2);
  spec.title = "Mean declaration error per vehicle (whiskers: 95 % intervals)";
  spec.y_label = "mean error of successes (m)";
  return spec;
}

}  // namespace plume::scenarios::report
