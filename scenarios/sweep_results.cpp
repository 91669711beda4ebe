#include "scenarios/sweep_results.h"
#include "scenarios/json_whole.h"

#include <cstdio>

#include "scenarios/results_summary.h"

namespace plume::scenarios {

namespace {

using nlohmann::json;

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "0.990 [0.982, 0.995]" from a value and its "_ci95" partner; scale 100 for percent.
std::string with_ci(const json& row, const std::string& key, const char* format, double scale = 1.0) {
  const auto v = row.find(key);
  if (v == row.end() || !v->is_number()) return "–";
  std::string s = fmt(format, scale * v->get<double>());
  if (const auto ci = interval_from_json(row, key + "_ci95")) {
    s += " [" + fmt(format, scale * ci->lo) + ", " + fmt(format, scale * ci->hi) + "]";
  }
  return s;
}

std::string within_2m(const json& row) {
  const auto share = share_of_successes(row, "within_2m");
  if (!share) return "–";
  std::string s = fmt("%.1f %%", 100.0 * *share);
  if (const auto ci = interval_from_json(row, "within_2m_share_ci95")) {
    s += " [" + fmt("%.1f", 100.0 * ci->lo) + ", " + fmt("%.1f", 100.0 * ci->hi) + "]";
  }
  return s;
}

}  // namespace

json sweep_plan_json(const std::string& scenario_digest, const std::vector<SweepParameter>& parameters,
                     std::uint32_t runs, std::uint64_t master_seed, bool common_seed) {
  json params = json::array();
  for (const auto& p : parameters) params.push_back({{"pointer", p.pointer}, {"values", p.values}});
  return {{"scenario_digest", scenario_digest},
          {"parameters", params},
          {"runs", runs},
          {"master_seed", master_seed},
          {"seeds", common_seed ? "common" : "per_point"}};
}

json sweep_file_json(const std::string& scenario, const json& plan, const std::vector<SweepPointResult>& points) {
  json list = json::array();
  for (const SweepPointResult& r : points) {
    json values = json::object();
    const json& params = plan.at("parameters");
    for (std::size_t k = 0; k < params.size(); ++k) values[params[k].at("pointer").get<std::string>()] = r.point.values[k];
    json p = {{"index", r.point.index},
              {"label", r.point.label},
              {"folder", r.point.folder},
              {"values", values},
              {"master_seed", r.master_seed},
              {"declarators", r.summary.value("declarators", json::object())}};
    if (r.summary.contains("swarm")) p["swarm"] = r.summary.at("swarm");
    list.push_back(std::move(p));
  }
  return {{"scenario", scenario}, {"plan", plan}, {"points", list}};
}

std::string sweep_markdown(const json& sweep) {
  const json& plan = sweep.at("plan");
  const json& params = plan.at("parameters");
  std::string md = "# Sweep of `" + sweep.at("scenario").get<std::string>() + "`\n\n";
  md += std::to_string(sweep.at("points").size()) + " points, " + std::to_string(whole_number_at<std::uint32_t>(plan, "runs")) +
        " runs each, master seed " + std::to_string(whole_number_at<std::uint64_t>(plan, "master_seed")) +
        (plan.at("seeds") == "common" ? " at every point (common random numbers: the points differ only by the "
                                        "parameters)"
                                      : " mixed with each point's index (independent runs per point)") +
        ". Parameters:\n\n";
  for (const auto& p : params) {
    std::string values;
    for (const auto& v : p.at("values")) values += (values.empty() ? "" : ", ") + sweep_value_text(v);
    md += "* `" + p.at("pointer").get<std::string>() + "`: " + values + "\n";
  }
  md += "\nBrackets: 95 % confidence intervals (Wilson score for rates and shares, Student t for means). "
        "Every point is an ordinary results folder under `points/` with its own table and report.\n";
  std::vector<std::string> declarators;
  for (const auto& point : sweep.at("points")) {
    for (const auto& [name, row] : point.at("declarators").items()) {
      bool seen = false;
      for (const auto& d : declarators) seen = seen || d == name;
      if (!seen) declarators.push_back(name);
    }
  }
  for (const std::string& name : declarators) {
    md += "\n## " + name + "\n\n| point |";
    std::string rule = "|---|";
    for (const auto& p : params) {
      md += " `" + p.at("pointer").get<std::string>() + "` |";
      rule += "---|";
    }
    md += " success rate (%) | mean error (m) | within 2 m | T̄_D (s) |\n" + rule + "---|---|---|---|\n";
    for (const auto& point : sweep.at("points")) {
      md += "| " + point.at("folder").get<std::string>() + " |";
      for (const auto& p : params) md += " " + sweep_value_text(point.at("values").at(p.at("pointer").get<std::string>())) + " |";
      const auto it = point.at("declarators").find(name);
      if (it == point.at("declarators").end()) {
        md += " – | – | – | – |\n";
        continue;
      }
      md += " " + with_ci(*it, "success_rate", "%.1f", 100.0) + " | " + with_ci(*it, "mean_error_m", "%.2f") + " | " +
            within_2m(*it) + " | " + with_ci(*it, "mean_time_to_declare_s", "%.1f") + " |\n";
    }
  }
  return md;
}

}  // namespace plume::scenarios
