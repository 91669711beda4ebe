#include "scenarios/report/results_folder.h"
#include "scenarios/json_whole.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "scenarios/results_files.h"
#include "scenarios/results_runs.h"
#include "scenarios/scenario_loader.h"

namespace plume::scenarios::report {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what);
}

// Ordered, so summary.json's declarators keep the scorer's order.
nlohmann::ordered_json read_json(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "missing or unreadable (is this a results folder of plume run?)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::ordered_json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("invalid JSON: ") + e.what());
  }
}

}  // namespace

bool parse_trace_name(const std::string& name, std::uint32_t& run_index, std::string& vehicle) {
  // trace_path() writes run_%05u_<vehicle>.csv.
  constexpr std::string_view kPrefix = "run_";
  constexpr std::string_view kSuffix = ".csv";
  if (name.size() <= kPrefix.size() + kSuffix.size() || name.compare(0, kPrefix.size(), kPrefix) != 0 ||
      name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) {
    return false;
  }
  std::size_t i = kPrefix.size();
  std::uint64_t n = 0;
  const std::size_t digits_start = i;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) {
    n = n * 10 + static_cast<std::uint64_t>(name[i] - '0');
    if (n > 0xFFFFFFFFu) return false;
    ++i;
  }
  if (i == digits_start || i >= name.size() || name[i] != '_') return false;
  vehicle = name.substr(i + 1, name.size() - kSuffix.size() - i - 1);
  if (vehicle.empty()) return false;
  run_index = static_cast<std::uint32_t>(n);
  return true;
}

void read_summary_json(const nlohmann::ordered_json& j, const std::string& source, ResultsFolder& out) {
  try {
    out.batch.scenario = j.at("scenario").get<std::string>();
    out.batch.master_seed = whole_number_at<std::uint64_t>(j, "master_seed");
    out.batch.runs = whole_number_at<std::uint32_t>(j, "runs");
    out.batch.wall_time_s = j.value("wall_time_s", 0.0);
    out.version = j.value("version", std::string());
    if (j.contains("shard")) {
      out.batch.shard_index = whole_number_at<std::uint32_t>(j.at("shard"), "index");
      out.batch.shard_count = whole_number_at<std::uint32_t>(j.at("shard"), "count");
    }
    out.summary = GroupedSummary{};
    for (const auto& [name, m] : j.at("declarators").items()) {
      out.summary.by_declarator.emplace_back(name, summary_from_json(nlohmann::json::parse(m.dump())));
    }
    if (j.contains("vehicles")) {
      for (const auto& [vehicle, rows] : j.at("vehicles").items()) {
        std::vector<std::pair<std::string, Summary>> list;
        for (const auto& [name, m] : rows.items()) {
          list.emplace_back(name, summary_from_json(nlohmann::json::parse(m.dump())));
        }
        out.summary.by_vehicle.emplace_back(vehicle, std::move(list));
      }
    }
    if (j.contains("swarm")) {
      for (const auto& [name, m] : j.at("swarm").items()) {
        out.summary.swarm.emplace_back(name, swarm_summary_from_json(nlohmann::json::parse(m.dump())));
      }
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": not a summary.json of plume run: " + e.what());
  }
}

ResultsFolder load_results_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such results folder");
  ResultsFolder f;
  f.dir = dir;

  const fs::path scenario_path = dir / results_files::kScenario;
  if (!fs::exists(scenario_path)) fail(scenario_path, "missing (is this a results folder of plume run?)");
  try {
    f.scenario = load_scenario_file(scenario_path);
  } catch (const ScenarioError& e) {
    std::string all;
    for (const std::string& m : e.messages()) all += (all.empty() ? "" : "; ") + m;
    throw std::runtime_error(all);
  }

  const fs::path runs_path = dir / results_files::kRuns;
  if (!fs::exists(runs_path)) fail(runs_path, "missing (is this a results folder of plume run?)");
  f.scores = read_runs_jsonl(runs_path).scores;  // names file:line on a bad line
  if (f.scores.empty()) fail(runs_path, "holds no runs");

  const fs::path summary_path = dir / results_files::kSummary;
  read_summary_json(read_json(summary_path), summary_path.string(), f);

  const fs::path trace_dir = dir / results_files::kTraceDir;
  if (fs::is_directory(trace_dir)) {
    for (const fs::directory_entry& e : fs::directory_iterator(trace_dir)) {
      TraceFile t;
      if (e.is_regular_file() && parse_trace_name(e.path().filename().string(), t.run_index, t.vehicle)) {
        t.path = e.path();
        f.traces.push_back(std::move(t));
      }
    }
    std::sort(f.traces.begin(), f.traces.end(), [](const TraceFile& a, const TraceFile& b) {
      return a.run_index != b.run_index ? a.run_index < b.run_index : a.vehicle < b.vehicle;
    });
  }
  return f;
}

}  // namespace plume::scenarios::report
