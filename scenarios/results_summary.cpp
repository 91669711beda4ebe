#include "scenarios/results_summary.h"
#include "scenarios/json_whole.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include "plume_version.h"

namespace plume::scenarios {

namespace {

nlohmann::ordered_json opt(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

// An interval is [lo, hi] (null when it is undefined: no runs, or fewer than
// two values for a mean).
nlohmann::ordered_json interval_json(const std::optional<Interval>& v) {
  return v ? nlohmann::ordered_json::array({v->lo, v->hi}) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::optional<Interval> interval_from_json(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key)) return std::nullopt;
  const auto& v = j.at(key);
  if (v.is_null()) return std::nullopt;
  if (!v.is_array() || v.size() != 2) throw std::runtime_error(key + ": expected [lo, hi] or null");
  return Interval{v[0].get<double>(), v[1].get<double>()};
}

namespace {

std::optional<double> get_opt(const nlohmann::json& j, const char* key) {
  const auto& v = j.at(key);
  return v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
}

nlohmann::ordered_json lcdp_statistics_to_json(const LcdpStatistics& s) {
  nlohmann::ordered_json contact;
  static constexpr const char* kOrigins[kContactOrigins] = {"find_plume", "leaf_1", "leaf_2", "leaf_3"};
  for (std::size_t i = 0; i < kContactOrigins; ++i) contact[kOrigins[i]] = s.contact_origin[i];
  nlohmann::ordered_json bins = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < kLcdpIntervalBins; ++i) {
    nlohmann::ordered_json b;
    b["from_s"] = i == 0 ? 0.0 : kLcdpIntervalEdges_s[i - 1];
    b["to_s"] = i < kLcdpIntervalEdges_s.size() ? nlohmann::ordered_json(kLcdpIntervalEdges_s[i])
                                                : nlohmann::ordered_json(nullptr);
    b["count"] = s.interval_bins[i];
    bins.push_back(b);
  }
  nlohmann::ordered_json j;
  j["contact_origin"] = contact;
  j["intervals"] = s.intervals();
  j["mean_interval_s"] = s.intervals() ? nlohmann::ordered_json(s.interval_sum_s / s.intervals())
                                       : nlohmann::ordered_json(nullptr);
  j["interval_sum_s"] = s.interval_sum_s;
  j["interval_bins"] = bins;
  return j;
}

LcdpStatistics lcdp_statistics_from_json(const nlohmann::json& j) {
  LcdpStatistics s;
  const auto& contact = j.at("contact_origin");
  s.contact_origin = {whole_number_at<std::uint32_t>(contact, "find_plume"), whole_number_at<std::uint32_t>(contact, "leaf_1"),
                      whole_number_at<std::uint32_t>(contact, "leaf_2"), whole_number_at<std::uint32_t>(contact, "leaf_3")};
  const auto& bins = j.at("interval_bins");
  if (bins.size() != kLcdpIntervalBins) throw std::runtime_error("interval_bins: expected 9 bins");
  for (std::size_t i = 0; i < kLcdpIntervalBins; ++i) s.interval_bins[i] = whole_number_at<std::uint32_t>(bins[i], "count");
  s.interval_sum_s = j.at("interval_sum_s").get<double>();
  return s;
}

}  // namespace

nlohmann::ordered_json summary_to_json(const Summary& m) {
  nlohmann::ordered_json j;
  j["runs"] = m.runs;
  j["success"] = m.success;
  j["success_rate"] = m.success_rate;
  j["success_rate_ci95"] = interval_json(m.success_rate_ci95);
  j["spurious"] = m.spurious;
  j["over_time"] = m.over_time;
  j["lost"] = m.lost;
  j["rejected"] = m.rejected;
  j["search_ended"] = m.search_ended;
  j["mean_dx_m"] = opt(m.mean_dx_m);
  j["mean_dx_m_ci95"] = interval_json(m.mean_dx_m_ci95);
  j["mean_dy_m"] = opt(m.mean_dy_m);
  j["mean_dy_m_ci95"] = interval_json(m.mean_dy_m_ci95);
  j["mean_error_m"] = opt(m.mean_error_m);
  j["mean_error_m_ci95"] = interval_json(m.mean_error_m_ci95);
  j["within_2m"] = m.within_2m;
  j["within_2m_share_ci95"] = interval_json(m.within_2m_share_ci95);
  j["within_2_5m"] = m.within_2_5m;
  j["within_2_5m_share_ci95"] = interval_json(m.within_2_5m_share_ci95);
  j["within_5_10m"] = m.within_5_10m;
  j["within_5_10m_share_ci95"] = interval_json(m.within_5_10m_share_ci95);
  j["mean_time_to_declare_s"] = opt(m.mean_time_to_declare_s);
  j["mean_time_to_declare_s_ci95"] = interval_json(m.mean_time_to_declare_s_ci95);
  j["mean_t_from_home_s"] = opt(m.mean_t_from_home_s);
  j["mean_t_from_home_s_ci95"] = interval_json(m.mean_t_from_home_s_ci95);
  j["lcdp_statistics"] = lcdp_statistics_to_json(m.lcdps);
  j["lcdp_statistics"]["mean_interval_s_ci95"] = interval_json(m.lcdp_mean_interval_s_ci95);
  std::uint32_t lcdps = 0;
  for (const std::uint32_t c : m.lcdps.contact_origin) lcdps += c;
  nlohmann::ordered_json shares;
  for (const auto& [name, count] : j["lcdp_statistics"]["contact_origin"].items()) {
    shares[name] = interval_json(wilson_interval(count.get<std::uint32_t>(), lcdps));
  }
  j["lcdp_statistics"]["contact_origin_share_ci95"] = shares;
  return j;
}

std::optional<double> share_of_successes(const nlohmann::json& row, const char* count_key) {
  const auto success = whole_number_at<std::uint32_t>(row, "success");
  if (success == 0) return std::nullopt;
  return static_cast<double>(whole_number_at<std::uint32_t>(row, count_key)) / success;
}

Summary summary_from_json(const nlohmann::json& j) {
  Summary m;
  m.runs = whole_number_at<std::uint32_t>(j, "runs");
  m.success = whole_number_at<std::uint32_t>(j, "success");
  m.success_rate = j.at("success_rate").get<double>();
  m.spurious = whole_number_at<std::uint32_t>(j, "spurious");
  m.over_time = whole_number_at<std::uint32_t>(j, "over_time");
  m.lost = whole_number_at<std::uint32_t>(j, "lost");
  m.rejected = j.value("rejected", 0U);  // absent in summaries written before the outcome existed
  m.search_ended = j.value("search_ended", 0U);  // likewise
  m.mean_dx_m = get_opt(j, "mean_dx_m");
  m.mean_dy_m = get_opt(j, "mean_dy_m");
  m.mean_error_m = get_opt(j, "mean_error_m");
  m.within_2m = whole_number_at<std::uint32_t>(j, "within_2m");
  m.within_2_5m = whole_number_at<std::uint32_t>(j, "within_2_5m");
  m.within_5_10m = whole_number_at<std::uint32_t>(j, "within_5_10m");
  m.mean_time_to_declare_s = get_opt(j, "mean_time_to_declare_s");
  m.mean_t_from_home_s = get_opt(j, "mean_t_from_home_s");
  m.lcdps = lcdp_statistics_from_json(j.at("lcdp_statistics"));
  m.lcdp_mean_interval_s_ci95 = interval_from_json(j.at("lcdp_statistics"), "mean_interval_s_ci95");
  m.success_rate_ci95 = interval_from_json(j, "success_rate_ci95");
  m.within_2m_share_ci95 = interval_from_json(j, "within_2m_share_ci95");
  m.within_2_5m_share_ci95 = interval_from_json(j, "within_2_5m_share_ci95");
  m.within_5_10m_share_ci95 = interval_from_json(j, "within_5_10m_share_ci95");
  m.mean_dx_m_ci95 = interval_from_json(j, "mean_dx_m_ci95");
  m.mean_dy_m_ci95 = interval_from_json(j, "mean_dy_m_ci95");
  m.mean_error_m_ci95 = interval_from_json(j, "mean_error_m_ci95");
  m.mean_time_to_declare_s_ci95 = interval_from_json(j, "mean_time_to_declare_s_ci95");
  m.mean_t_from_home_s_ci95 = interval_from_json(j, "mean_t_from_home_s_ci95");
  return m;
}

nlohmann::ordered_json swarm_summary_to_json(const SwarmSummary& m) {
  nlohmann::ordered_json j;
  j["runs"] = m.runs;
  j["runs_declared"] = m.runs_declared;
  j["declarations"] = m.declarations;
  j["consensus_success"] = m.consensus_success;
  j["consensus_success_rate"] = m.consensus_success_rate;
  j["consensus_success_rate_ci95"] = interval_json(m.consensus_success_rate_ci95);
  j["best_success"] = m.best_success;
  j["best_success_rate"] = m.best_success_rate;
  j["best_success_rate_ci95"] = interval_json(m.best_success_rate_ci95);
  j["first_success"] = m.first_success;
  j["first_success_rate"] = m.first_success_rate;
  j["first_success_rate_ci95"] = interval_json(m.first_success_rate_ci95);
  j["mean_first_error_m"] = opt(m.mean_first_error_m);
  j["mean_first_error_m_ci95"] = interval_json(m.mean_first_error_m_ci95);
  j["mean_consensus_error_m"] = opt(m.mean_consensus_error_m);
  j["mean_consensus_error_m_ci95"] = interval_json(m.mean_consensus_error_m_ci95);
  j["mean_best_error_m"] = opt(m.mean_best_error_m);
  j["mean_best_error_m_ci95"] = interval_json(m.mean_best_error_m_ci95);
  j["mean_error_m"] = opt(m.mean_error_m);
  j["mean_error_m_ci95"] = interval_json(m.mean_error_m_ci95);
  j["mean_first_from_home_s"] = opt(m.mean_first_from_home_s);
  j["mean_first_from_home_s_ci95"] = interval_json(m.mean_first_from_home_s_ci95);
  j["mean_first_t_d_s"] = opt(m.mean_first_t_d_s);
  j["mean_first_t_d_s_ci95"] = interval_json(m.mean_first_t_d_s_ci95);
  j["min_separation_m"] = m.min_separation_m;
  j["runs_with_closest_approach"] = m.runs_with_closest_approach;
  j["min_closest_approach_m"] = opt(m.min_closest_approach_m);
  j["mean_closest_approach_m"] = opt(m.mean_closest_approach_m);
  j["mean_closest_approach_m_ci95"] = interval_json(m.mean_closest_approach_m_ci95);
  j["runs_below_min_separation"] = m.runs_below_min_separation;
  j["below_min_separation_rate"] = m.below_min_separation_rate;
  j["below_min_separation_rate_ci95"] = interval_json(m.below_min_separation_rate_ci95);
  return j;
}

SwarmSummary swarm_summary_from_json(const nlohmann::json& j) {
  SwarmSummary m;
  m.runs = whole_number_at<std::uint32_t>(j, "runs");
  m.runs_declared = whole_number_at<std::uint32_t>(j, "runs_declared");
  m.declarations = whole_number_at<std::uint32_t>(j, "declarations");
  m.consensus_success = whole_number_at<std::uint32_t>(j, "consensus_success");
  m.consensus_success_rate = j.at("consensus_success_rate").get<double>();
  m.best_success = whole_number_at<std::uint32_t>(j, "best_success");
  m.best_success_rate = j.at("best_success_rate").get<double>();
  m.mean_consensus_error_m = get_opt(j, "mean_consensus_error_m");
  m.mean_best_error_m = get_opt(j, "mean_best_error_m");
  m.mean_error_m = get_opt(j, "mean_error_m");
  // Folders written before the swarm's one clock named the time from leaving
  // home mean_first_declaration_t_s and had no separation figures.
  if (!j.contains("mean_first_from_home_s")) {
    m.mean_first_from_home_s = get_opt(j, "mean_first_declaration_t_s");
    return m;
  }
  m.mean_first_from_home_s = get_opt(j, "mean_first_from_home_s");
  m.mean_first_t_d_s = get_opt(j, "mean_first_t_d_s");
  m.min_separation_m = j.at("min_separation_m").get<double>();
  m.runs_with_closest_approach = whole_number_at<std::uint32_t>(j, "runs_with_closest_approach");
  m.min_closest_approach_m = get_opt(j, "min_closest_approach_m");
  m.mean_closest_approach_m = get_opt(j, "mean_closest_approach_m");
  m.runs_below_min_separation = whole_number_at<std::uint32_t>(j, "runs_below_min_separation");
  m.below_min_separation_rate = j.at("below_min_separation_rate").get<double>();
  m.consensus_success_rate_ci95 = interval_from_json(j, "consensus_success_rate_ci95");
  m.best_success_rate_ci95 = interval_from_json(j, "best_success_rate_ci95");
  m.below_min_separation_rate_ci95 = interval_from_json(j, "below_min_separation_rate_ci95");
  m.mean_consensus_error_m_ci95 = interval_from_json(j, "mean_consensus_error_m_ci95");
  m.mean_best_error_m_ci95 = interval_from_json(j, "mean_best_error_m_ci95");
  m.mean_error_m_ci95 = interval_from_json(j, "mean_error_m_ci95");
  m.mean_first_from_home_s_ci95 = interval_from_json(j, "mean_first_from_home_s_ci95");
  m.mean_first_t_d_s_ci95 = interval_from_json(j, "mean_first_t_d_s_ci95");
  m.mean_closest_approach_m_ci95 = interval_from_json(j, "mean_closest_approach_m_ci95");
  // Folders written before the first declaration's error was scored lack it.
  if (j.contains("first_success")) {
    m.first_success = whole_number_at<std::uint32_t>(j, "first_success");
    m.first_success_rate = j.at("first_success_rate").get<double>();
    m.first_success_rate_ci95 = interval_from_json(j, "first_success_rate_ci95");
    m.mean_first_error_m = get_opt(j, "mean_first_error_m");
    m.mean_first_error_m_ci95 = interval_from_json(j, "mean_first_error_m_ci95");
  }
  return m;
}

nlohmann::ordered_json summary_file_json(const GroupedSummary& grouped, const BatchInfo& info) {
  nlohmann::ordered_json j;
  j["scenario"] = info.scenario;
  j["master_seed"] = info.master_seed;
  j["runs"] = info.runs;
  j["version"] = PLUME_VERSION_STRING;
  j["wall_time_s"] = info.wall_time_s;
  if (info.shard_count > 1) {
    j["shard"] = {{"index", info.shard_index}, {"count", info.shard_count}};
  }
  nlohmann::ordered_json decl = nlohmann::ordered_json::object();
  for (const auto& [name, m] : grouped.by_declarator) decl[name] = summary_to_json(m);
  j["declarators"] = decl;
  if (grouped.by_vehicle.size() > 1) {
    nlohmann::ordered_json veh = nlohmann::ordered_json::object();
    for (const auto& [vehicle, rows] : grouped.by_vehicle) {
      nlohmann::ordered_json v = nlohmann::ordered_json::object();
      for (const auto& [name, m] : rows) v[name] = summary_to_json(m);
      veh[vehicle] = v;
    }
    j["vehicles"] = veh;
  }
  if (!grouped.swarm.empty()) {
    nlohmann::ordered_json swarm = nlohmann::ordered_json::object();
    for (const auto& [name, m] : grouped.swarm) swarm[name] = swarm_summary_to_json(m);
    j["swarm"] = swarm;
  }
  return j;
}

}  // namespace plume::scenarios
