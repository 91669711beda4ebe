#include "scenarios/results_runs.h"

#include <nlohmann/json.hpp>

#include "scenarios/json_whole.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace plume::scenarios {

namespace {

using nlohmann::json;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::optional<double> get_opt(const json& j, const char* key) {
  const json& v = j.at(key);
  if (v.is_null()) return std::nullopt;
  if (!v.is_number()) throw std::runtime_error(std::string("\"") + key + "\" is not a number");
  return v.get<double>();
}

}  // namespace

std::string score_to_json_line(const Score& s, const LineIdentity& identity) {
  // nlohmann's ordered_json keeps the documented field order in every line.
  nlohmann::ordered_json j;
  j["scenario_digest"] = identity.scenario_digest;
  j["master_seed"] = identity.master_seed;
  j["run"] = s.run;
  j["seed"] = s.seed;
  j["vehicle"] = s.vehicle;
  j["declarator"] = s.declarator;
  j["outcome"] = std::string(to_string(s.outcome));
  j["x_m"] = opt(s.x_m);
  j["y_m"] = opt(s.y_m);
  j["t_s"] = opt(s.t_s);
  j["error_m"] = opt(s.error_m);
  j["dx_m"] = opt(s.dx_m);
  j["dy_m"] = opt(s.dy_m);
  j["t_d_s"] = opt(s.t_d_s);
  j["t_from_home_s"] = opt(s.t_from_home_s);
  j["near_source_t_s"] = opt(s.near_source_t_s);
  j["closest_neighbour_m"] = opt(s.closest_neighbour_m);
  j["lcdps"] = s.lcdps;
  j["contact_leaf"] = s.lcdp_stats.contact_origin;
  j["lcdp_interval_bins"] = s.lcdp_stats.interval_bins;
  j["lcdp_interval_sum_s"] = s.lcdp_stats.interval_sum_s;
  if (s.reason) j["reason"] = *s.reason;  // only on rejected lines
  return j.dump();
}

namespace {

Score score_from_json(const json& j) {
  if (!j.is_object()) throw std::runtime_error("not a JSON object");
  Score s;
  try {
    s.run = whole_number_at<std::uint32_t>(j, "run");
    s.seed = whole_number_at<std::uint64_t>(j, "seed");
    s.vehicle = j.at("vehicle").get<std::string>();
    s.declarator = j.at("declarator").get<std::string>();
    const auto outcome = outcome_from_string(j.at("outcome").get<std::string>());
    if (!outcome) throw std::runtime_error("unknown outcome " + j.at("outcome").dump());
    s.outcome = *outcome;
    s.x_m = get_opt(j, "x_m");
    s.y_m = get_opt(j, "y_m");
    s.t_s = get_opt(j, "t_s");
    s.error_m = get_opt(j, "error_m");
    s.dx_m = get_opt(j, "dx_m");
    s.dy_m = get_opt(j, "dy_m");
    s.t_d_s = get_opt(j, "t_d_s");
    s.t_from_home_s = get_opt(j, "t_from_home_s");
    // Absent from lines written before the swarm's clock and separation were kept.
    if (j.contains("near_source_t_s")) s.near_source_t_s = get_opt(j, "near_source_t_s");
    if (j.contains("closest_neighbour_m")) s.closest_neighbour_m = get_opt(j, "closest_neighbour_m");
    s.lcdps = whole_number_at<std::uint32_t>(j, "lcdps");
    s.lcdp_stats.contact_origin = whole_numbers_at<decltype(s.lcdp_stats.contact_origin)>(j, "contact_leaf");
    s.lcdp_stats.interval_bins = whole_numbers_at<decltype(s.lcdp_stats.interval_bins)>(j, "lcdp_interval_bins");
    s.lcdp_stats.interval_sum_s = j.at("lcdp_interval_sum_s").get<double>();
    if (j.contains("reason")) s.reason = j.at("reason").get<std::string>();
  } catch (const json::exception& e) {
    throw std::runtime_error(e.what());
  }
  return s;
}

std::optional<LineIdentity> identity_from_json(const json& j) {
  if (!j.contains("scenario_digest") && !j.contains("master_seed")) return std::nullopt;
  try {
    return LineIdentity{j.at("scenario_digest").get<std::string>(), whole_number_at<std::uint64_t>(j, "master_seed")};
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("bad line identity: ") + e.what());
  }
}

}  // namespace

Score score_from_json_line(const std::string& line) { return score_from_json(json::parse(line)); }

RunsFileContent read_runs_jsonl(const std::filesystem::path& path) {
  RunsFileContent out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  std::size_t pos = 0;
  std::size_t line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    const std::size_t nl = text.find('\n', pos);
    const bool complete = nl != std::string::npos;
    const std::string line = text.substr(pos, complete ? nl - pos : std::string::npos);
    try {
      const json j = json::parse(line);
      out.scores.push_back(score_from_json(j));
      out.identities.push_back(identity_from_json(j));
    } catch (const std::exception& e) {
      if (!complete) {  // the writer was interrupted mid-line
        out.truncated_tail = true;
        break;
      }
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": " + e.what());
    }
    if (!complete) {  // well-formed but unterminated: treat as cut short too
      out.scores.pop_back();
      out.identities.pop_back();
      out.truncated_tail = true;
      break;
    }
    pos = nl + 1;
    out.valid_bytes = pos;
    out.line_end_bytes.push_back(pos);
  }
  return out;
}

OrderedRunsWriter::OrderedRunsWriter(const std::filesystem::path& path, LineIdentity identity)
    : file_(path), identity_(std::move(identity)) {}

void OrderedRunsWriter::submit(std::size_t sequence, std::vector<Score> scores) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.emplace(sequence, std::move(scores));
  bool wrote = false;
  for (auto it = pending_.find(next_); it != pending_.end(); it = pending_.find(next_)) {
    std::string block;
    for (const Score& s : it->second) block += score_to_json_line(s, identity_) + '\n';
    file_.append(block);  // a run's lines in one write: a kill leaves whole runs or a torn tail
    pending_.erase(it);
    ++next_;
    wrote = true;
  }
  if (wrote) file_.sync_every(std::chrono::seconds(1));
}

void OrderedRunsWriter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  file_.sync();
}

std::size_t OrderedRunsWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return next_;
}

std::size_t OrderedRunsWriter::buffered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_.size();
}

}  // namespace plume::scenarios
