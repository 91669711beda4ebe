#include "scenarios/results_table.h"

#include <cstdio>
#include <string_view>

#include "scenarios/declarator_display_name.h"
#include "scenarios/paper_table1.h"

namespace plume::scenarios {

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string count_of(std::uint32_t n, std::uint32_t of) {
  std::string s = std::to_string(n) + " of " + std::to_string(of);
  if (of) s += " (" + fmt("%.2f", 100.0 * n / of) + " %)";
  return s;
}

// A share with its 95 % interval, in percent: "36.26 % [33.31, 39.30]".
std::string count_of(std::uint32_t n, std::uint32_t of, const std::optional<Interval>& ci) {
  std::string s = std::to_string(n) + " of " + std::to_string(of);
  if (!of) return s;
  s += " (" + fmt("%.2f", 100.0 * n / of) + " %";
  if (ci) s += " [" + fmt("%.2f", 100.0 * ci->lo) + ", " + fmt("%.2f", 100.0 * ci->hi) + "]";
  return s + ")";
}

// A mean with its 95 % interval: "2.92 m [2.81, 3.03]".
std::string mean_with_ci(const char* format, const std::optional<double>& v, const std::optional<Interval>& ci) {
  if (!v) return "–";
  std::string s = fmt(format, *v);
  if (ci) s += " [" + fmt("%.2f", ci->lo) + ", " + fmt("%.2f", ci->hi) + "]";
  return s;
}

std::string opt_m(const std::optional<double>& v) { return v ? fmt("%.2f m", *v) : "–"; }

const PaperTable1Row* paper_row(std::string_view declarator) {
  for (const auto& row : kPaperTable1) {
    if (row.declarator == declarator) return &row;
  }
  return nullptr;
}

constexpr const char* kHeader =
    "| Method | Success rate | Spurious declaration / over time | Source declaration error "
    "| Error within 2 m | Error within 2–5 m | Error within 5–10 m "
    "| Time cost for declaration (T̄_D, from first within 10 m) |\n"
    "|---|---|---|---|---|---|---|---|\n";

std::string paper_line(const PaperTable1Row& p) {
  auto pc = [](int n, int of, double pct) {
    return std::to_string(n) + " of " + std::to_string(of) + " (" + fmt("%.2f", pct) + " %)";
  };
  return "| paper: " + std::string(p.label) + " | " + count_of(p.success, p.runs) + " | " +
         std::to_string(p.spurious) + " of " + std::to_string(p.runs) + " / " +
         std::to_string(p.over_time) + " of " + std::to_string(p.runs) + " | Δx̄ = " +
         fmt("%.2f m", p.mean_dx_m) + ", Δȳ = " + fmt("%.2f m", p.mean_dy_m) + " | " +
         pc(p.within_2m, p.success, p.within_2m_pct) + " | " +
         pc(p.within_2_5m, p.success, p.within_2_5m_pct) + " | " +
         pc(p.within_5_10m, p.success, p.within_5_10m_pct) + " | T̄_D = " +
         fmt("%.2f s", p.mean_time_to_declare_s) + " |\n";
}

std::string our_line(const std::string& label, const Summary& m) {
  std::string spurious = std::to_string(m.spurious) + " of " + std::to_string(m.runs) + " / " +
                         std::to_string(m.over_time) + " of " + std::to_string(m.runs);
  if (m.lost) spurious += " (lost: " + std::to_string(m.lost) + ")";
  if (m.rejected) spurious += " (rejected: " + std::to_string(m.rejected) + ")";
  if (m.search_ended) spurious += " (search ended by a cooperative declaration: " + std::to_string(m.search_ended) + ")";
  return "| " + label + " | " + count_of(m.success, m.runs, m.success_rate_ci95) + " | " + spurious +
         " | Δx̄ = " + mean_with_ci("%.2f m", m.mean_dx_m, m.mean_dx_m_ci95) +
         ", Δȳ = " + mean_with_ci("%.2f m", m.mean_dy_m, m.mean_dy_m_ci95) +
         "; mean \\|e\\| = " + mean_with_ci("%.2f m", m.mean_error_m, m.mean_error_m_ci95) + " | " +
         count_of(m.within_2m, m.success, m.within_2m_share_ci95) + " | " +
         count_of(m.within_2_5m, m.success, m.within_2_5m_share_ci95) + " | " +
         count_of(m.within_5_10m, m.success, m.within_5_10m_share_ci95) + " | T̄_D = " +
         mean_with_ci("%.2f s", m.mean_time_to_declare_s, m.mean_time_to_declare_s_ci95) +
         (m.mean_t_from_home_s
              ? "; from leaving home " + mean_with_ci("%.2f s", m.mean_t_from_home_s, m.mean_t_from_home_s_ci95)
              : "") +
         " |\n";
}

std::string lcdp_header() {
  std::string h = "| Declarator | LCDPs | begun in Find-Plume | on leaf 1 | on leaf 2 | on leaf 3 | mean interval |";
  std::string rule = "|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < kLcdpIntervalBins; ++i) {
    h += i < kLcdpIntervalEdges_s.size()
             ? " " + fmt("%.0f", i ? kLcdpIntervalEdges_s[i - 1] : 0.0) + "–" + fmt("%.0f s |", kLcdpIntervalEdges_s[i])
             : " ≥ " + fmt("%.0f s |", kLcdpIntervalEdges_s.back());
    rule += "---|";
  }
  return h + "\n" + rule + "\n";
}

std::string lcdp_line(const std::string& label, const Summary& m) {
  const LcdpStatistics& s = m.lcdps;
  std::uint32_t total = 0;
  for (std::uint32_t c : s.contact_origin) total += c;
  std::string line = "| " + label + " | " + std::to_string(total);
  for (std::uint32_t c : s.contact_origin) line += " | " + count_of(c, total, wilson_interval(c, total));
  const std::optional<double> mean =
      s.intervals() ? std::optional<double>(s.interval_sum_s / s.intervals()) : std::nullopt;
  line += " | " + mean_with_ci("%.1f s", mean, m.lcdp_mean_interval_s_ci95);
  for (std::uint32_t c : s.interval_bins) line += " | " + std::to_string(c);
  return line + " |\n";
}

constexpr const char* kSwarmHeader =
    "| Declarator | Runs with a declaration | Declarations | Consensus within 10 m | Consensus error "
    "| Best within 10 m | Best error | Mean error "
    "| First declaration within 10 m | First declaration error "
    "| First declaration (T̄_D, from the swarm's first within 10 m; from leaving home) "
    "| Closest approach (least; mean) | Runs below the minimum separation |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";


std::string swarm_line(const std::string& label, const SwarmSummary& m) {
  return "| " + label + " | " + count_of(m.runs_declared, m.runs) + " | " + std::to_string(m.declarations) +
         " | " + count_of(m.consensus_success, m.runs, m.consensus_success_rate_ci95) + " | " +
         mean_with_ci("%.2f m", m.mean_consensus_error_m, m.mean_consensus_error_m_ci95) + " | " +
         count_of(m.best_success, m.runs, m.best_success_rate_ci95) + " | " +
         mean_with_ci("%.2f m", m.mean_best_error_m, m.mean_best_error_m_ci95) + " | " +
         mean_with_ci("%.2f m", m.mean_error_m, m.mean_error_m_ci95) + " | " +
         count_of(m.first_success, m.runs, m.first_success_rate_ci95) + " | " +
         mean_with_ci("%.2f m", m.mean_first_error_m, m.mean_first_error_m_ci95) + " | T̄_D = " +
         mean_with_ci("%.2f s", m.mean_first_t_d_s, m.mean_first_t_d_s_ci95) + "; from leaving home " +
         mean_with_ci("%.2f s", m.mean_first_from_home_s, m.mean_first_from_home_s_ci95) + " | " +
         opt_m(m.min_closest_approach_m) + "; " +
         mean_with_ci("%.2f m", m.mean_closest_approach_m, m.mean_closest_approach_m_ci95) + " | " +
         count_of(m.runs_below_min_separation, m.runs_with_closest_approach, m.below_min_separation_rate_ci95) +
         " below " + fmt("%.1f m", m.min_separation_m) + " |\n";
}

std::string method_label(const std::string& name, const TableInfo& info) {
  std::string label = declarator_display_name(name);
  const auto it = info.declarator_parameters.find(name);
  if (it != info.declarator_parameters.end()) label += " (" + it->second + ")";
  return label;
}

}  // namespace

std::string table_markdown(const GroupedSummary& grouped, const TableInfo& info) {
  std::string md = "# Table I: performance and accuracy of the source declaration approaches\n\n";
  md += "Scenario `" + info.batch.scenario + "`, master seed " +
        std::to_string(info.batch.master_seed) + ", " + std::to_string(info.batch.runs) + " runs";
  if (info.batch.shard_count > 1) {
    md += " (shard " + std::to_string(info.batch.shard_index) + "/" +
          std::to_string(info.batch.shard_count) + ")";
  }
  md += ". Paper rows are W. Li's Table I (1000 runs); percentages of the error bins are of the "
        "successful declarations. Brackets: 95 % confidence intervals of ours (Wilson score for rates and "
        "shares, Student t for means).\n\n";
  md += kHeader;
  for (const auto& [name, m] : grouped.by_declarator) {
    if (const PaperTable1Row* p = paper_row(name)) md += paper_line(*p);
    md += our_line("ours: " + method_label(name, info), m);
  }
  md += "\n## LCDPs\n\n"
        "Every LCDP recorded up to a declarator's declaration (or the end of the mission), by where its "
        "Maintain-Plume episode began — in Find-Plume or as a re-contact on cloverleaf leaf 1, 2 "
        "(cross-flow, up-flow side; leaf 1 is flown first) or 3 (down-flow) — and the time from each LCDP "
        "to the next, counted per bin. Brackets: 95 % intervals — Wilson for the shares, and for the mean "
        "interval a ratio-estimator interval with the runs as the independent draws.\n\n";
  md += lcdp_header();
  for (const auto& [name, m] : grouped.by_declarator) md += lcdp_line(method_label(name, info), m);
  if (grouped.by_vehicle.size() > 1) {
    md += "\n## Per vehicle\n\n";
    md += kHeader;
    for (const auto& [vehicle, rows] : grouped.by_vehicle) {
      for (const auto& [name, m] : rows) md += our_line(vehicle + ": " + method_label(name, info), m);
    }
  }
  if (!grouped.swarm.empty()) {
    md += "\n## Swarm\n\n"
          "All vehicles of a run together: the consensus is the geometric median of every declaration "
          "made by T_max; errors are per run, then averaged over the runs with a declaration. Times are "
          "mission time on the per-vehicle rows' two origins: T̄_D from the first time any vehicle of the "
          "swarm came within 10 m of the source (compare with a vehicle's T̄_D), and from leaving home "
          "(compare with a vehicle's time from leaving home). The closest approach is the least distance in "
          "the plane between two vehicles at one world step of the run.\n\n";
    md += kSwarmHeader;
    for (const auto& [name, m] : grouped.swarm) {
      md += swarm_line(name == kAllDeclarators ? std::string("all declarators") : method_label(name, info), m);
    }
  }
  md += "\n";
  md += kPaperTable1Notes;
  md += "\n";
  return md;
}

}  // namespace plume::scenarios
