#include "scenarios/batch_runner.h"
#include "scenarios/json_whole.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "scenarios/durable_write.h"
#include "scenarios/json_depth.h"
#include "scenarios/results_files.h"
#include "scenarios/results_runs.h"
#include "scenarios/results_swarm.h"
#include "scenarios/results_table.h"
#include "scenarios/results_trace.h"
#include "scenarios/runs_check.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"

namespace plume::scenarios {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;


// The scenario without its run count and expectations: a folder may be
// resumed with more runs, or judged by edited expectations.
json identity_of(const Scenario& scenario) {
  json j = scenario_to_json(scenario);
  j.erase("runs");
  j.erase("expect");
  return j;
}

json batch_json(std::uint32_t shard_index, std::uint32_t shard_count) {
  return {{"shard_index", shard_index}, {"shard_count", shard_count}};
}

// A folder belongs to one scenario, one shard and a batch that never
// shrinks; a non-empty folder without scenario.json belongs to someone else.
void check_folder_is_this_batch(const fs::path& dir, const Scenario& scenario, const json& shard) {
  const fs::path scenario_path = dir / results_files::kScenario;
  const fs::path batch_path = dir / results_files::kBatch;
  if (!fs::exists(scenario_path)) {
    if (is_fresh_results_folder(dir)) return;
    throw not_a_results_folder(dir, "--out");
  }
  const Scenario earlier = load_scenario_file(scenario_path);
  if (identity_of(earlier) != identity_of(scenario)) {
    throw BatchError(dir.string() + " holds results of a different scenario (" + scenario_path.string() +
                     "); choose another --out");
  }
  if (scenario.runs < earlier.runs) {
    throw BatchError(dir.string() + " holds a batch of " + std::to_string(earlier.runs) + " runs (" +
                     scenario_path.string() + "); asking for " + std::to_string(scenario.runs) +
                     " would drop runs: pass --runs " + std::to_string(earlier.runs) +
                     " (or more) to resume it, or choose another --out");
  }
  if (!fs::exists(batch_path)) {
    throw BatchError(batch_path.string() + " is missing: cannot tell which shard " + dir.string() +
                     " holds; choose another --out");
  }
  if (read_json_file(batch_path) != shard) {
    throw BatchError(dir.string() + " holds shard " + read_json_file(batch_path).dump() + ", not " + shard.dump());
  }
}

// Writes batch.json, then scenario.json: a folder with scenario.json always
// says which shard it holds.
void write_folder_identity(const fs::path& dir, const Scenario& scenario, const json& shard) {
  write_text_file_atomically(dir / results_files::kBatch, shard.dump(2) + "\n");
  write_text_file_atomically(dir / results_files::kScenario, scenario_to_json(scenario).dump(2) + "\n");
}

std::map<std::string, std::string> labels_of(const Scenario& scenario) {
  std::map<std::string, std::string> labels;
  for (const VehicleSpec& v : scenario.vehicles) {
    for (const auto& [name, label] : declarator_labels(v)) labels.emplace(name, label);
  }
  return labels;
}

}  // namespace

nlohmann::json read_json_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BatchError("cannot read " + path.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (json_nesting_depth(text).over_limit) {
    throw BatchError(path.string() + ": nested deeper than " + std::to_string(kMaxScenarioNestingDepth) +
                     " levels: not a file plume writes");
  }
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw BatchError(path.string() + ": " + e.what());
  }
}

std::vector<std::uint32_t> shard_run_indices(std::uint32_t runs, std::uint32_t shard_index,
                                             std::uint32_t shard_count) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = shard_index; i < runs; i += shard_count) out.push_back(i);
  return out;
}

std::pair<std::uint32_t, std::uint32_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&] {
    return BatchError("--shard: expected I/N with 0 <= I < N (e.g. 0/4), found \"" + text + "\"");
  };
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) throw bad();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  if (a.find_first_not_of("0123456789") != std::string::npos ||
      b.find_first_not_of("0123456789") != std::string::npos || a.size() > 9 || b.size() > 9) {
    throw bad();
  }
  const auto i = static_cast<std::uint32_t>(std::stoul(a));
  const auto n = static_cast<std::uint32_t>(std::stoul(b));
  if (n == 0 || i >= n) throw bad();
  return {i, n};
}

GroupedSummary write_summary_files(const fs::path& dir, const Scenario& scenario,
                                   const std::vector<Score>& scores, const BatchInfo& info) {
  const double min_separation_m = swarm_min_separation_m(scenario);
  GroupedSummary grouped = summarize_grouped(scores, min_separation_m);
  write_text_file_atomically(dir / results_files::kSummary, summary_file_json(grouped, info).dump(2) + "\n");
  if (scenario.vehicles.size() > 1) {
    write_text_file_atomically(dir / results_files::kSwarm,
                               swarm_jsonl(grouped.swarm_runs, LineIdentity{scenario_digest(scenario), scenario.master_seed},
                                           min_separation_m));
  }
  TableInfo table;
  table.batch = info;
  table.declarator_parameters = labels_of(scenario);
  write_text_file_atomically(dir / results_files::kTable, table_markdown(grouped, table));
  return grouped;
}

BatchResult run_batch(const Scenario& scenario, const BatchOptions& options, const RunFunction& run) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.out_dir.empty()) throw BatchError("no output folder given");
  if (options.shard_count == 0 || options.shard_index >= options.shard_count) {
    throw BatchError("shard index must be below the shard count");
  }
  const fs::path dir = options.out_dir;
  const std::shared_ptr<const FolderLock> lock =
      options.folder_lock ? options.folder_lock : std::make_shared<FolderLock>(dir, "plume run");
  BatchResult result;

  const json shard = batch_json(options.shard_index, options.shard_count);
  check_folder_is_this_batch(dir, scenario, shard);
  const std::vector<std::uint32_t> order =
      shard_run_indices(scenario.runs, options.shard_index, options.shard_count);
  const fs::path runs_path = dir / results_files::kRuns;
  // Every line is checked before anything is written, so a refused folder is left as it was.
  const CheckedRuns resumed = check_runs_file(runs_path, scenario, order);
  write_folder_identity(dir, scenario, shard);
  // Only an unfinished run (or half a line) follows the complete runs; it runs again.
  if (resumed.file_bytes > resumed.bytes) fs::resize_file(runs_path, resumed.bytes);
  std::error_code ignored;
  fs::remove_all(dir / results_files::kTempDir, ignored);  // scratch files of a killed batch

  const std::size_t first = resumed.runs;
  result.runs_in_shard = static_cast<std::uint32_t>(order.size());
  result.runs_resumed = static_cast<std::uint32_t>(first);

  // Progress shows successes per declarator over (run, vehicle) pairs so far.
  std::vector<std::pair<std::string, std::uint32_t>> successes;
  std::mutex progress_mutex;
  auto count = [&successes](const std::vector<Score>& scores) {
    for (const Score& s : scores) {
      auto it = std::find_if(successes.begin(), successes.end(),
                             [&](const auto& e) { return e.first == s.declarator; });
      if (it == successes.end()) it = successes.insert(successes.end(), {s.declarator, 0});
      it->second += s.outcome == Outcome::kSuccess ? 1U : 0U;
    }
  };
  const auto vehicles_n = static_cast<std::uint32_t>(scenario.vehicles.size());
  count(resumed.scores);

  Progress progress(stderr, options.progress, result.runs_in_shard, result.runs_resumed);
  const std::size_t to_run = order.size() - first;
  try {
    OrderedRunsWriter writer(runs_path, LineIdentity{scenario_digest(scenario), scenario.master_seed});
    const ScoringParams scoring = scoring_params(scenario);
    std::atomic<std::size_t> next{first};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::uint32_t done = result.runs_resumed;

    auto worker = [&] {
      for (;;) {
        const std::size_t k = next.fetch_add(1);
        if (k >= order.size() || failed.load()) return;
        try {
          const std::uint32_t index = order[k];
          RunOptions run_options;
          run_options.record_trace = index < options.trace_runs;
          const RunResult r = run(scenario, index, run_seed_for(scenario, index), run_options);
          if (run_options.record_trace) {
            for (const VehicleRunResult& v : r.vehicles) write_trace_csv(trace_path(dir, index, v.id), v);
          }
          std::vector<Score> scores = score_run(scoring, r);
          {
            std::lock_guard<std::mutex> lock(progress_mutex);
            count(scores);
          }
          writer.submit(k - first, std::move(scores));
          std::lock_guard<std::mutex> lock(progress_mutex);
          ++done;
          progress.update(done, successes, done * vehicles_n);
        } catch (...) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          if (!failed.exchange(true)) error = std::current_exception();
          return;
        }
      }
    };

    unsigned jobs = options.jobs ? options.jobs : std::max(1U, std::thread::hardware_concurrency());
    jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(to_run, 1)));
    if (to_run == 0) {
      progress.update(done, successes, done * vehicles_n);
    } else if (jobs <= 1) {
      worker();
    } else {
      std::vector<std::thread> threads;
      for (unsigned t = 0; t < jobs; ++t) threads.emplace_back(worker);
      for (auto& t : threads) t.join();
    }
    progress.finish();
    if (error) std::rethrow_exception(error);
    writer.finish();
  } catch (const WriteError& e) {
    throw WriteError(std::string(e.what()) + "; " + dir.string() +
                     " keeps every run written before: run the same command again to resume it");
  }
  fs::remove(dir / results_files::kTempDir, ignored);

  result.runs_executed = static_cast<std::uint32_t>(to_run);
  // The summaries come from the lines on disk, checked once more.
  CheckedRuns written = check_runs_file(runs_path, scenario, order);
  if (written.runs != order.size()) {
    throw std::runtime_error(runs_path.string() + " holds " + std::to_string(written.runs) + " of " +
                             std::to_string(order.size()) + " runs after the batch");
  }
  result.scores = std::move(written.scores);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  BatchInfo info;
  info.scenario = scenario.name;
  info.master_seed = scenario.master_seed;
  info.runs = scenario.runs;
  info.shard_index = options.shard_index;
  info.shard_count = options.shard_count;
  info.wall_time_s = result.wall_time_s;
  result.summary = write_summary_files(dir, scenario, result.scores, info);
  return result;
}

BatchResult merge_shards(const std::vector<fs::path>& shard_dirs, const fs::path& out_dir,
                         std::shared_ptr<const FolderLock> out_lock) {
  const auto t0 = std::chrono::steady_clock::now();
  if (shard_dirs.empty()) throw BatchError("merge: no shard folders given");
  for (const fs::path& dir : shard_dirs) {
    std::error_code ec;
    if (fs::exists(out_dir) && fs::equivalent(dir, out_dir, ec)) throw BatchError("merge: the output folder is one of the shards");
    if (!fs::is_directory(dir)) throw BatchError("merge: " + dir.string() + ": no such results folder");
  }
  if (!out_lock) out_lock = std::make_shared<FolderLock>(out_dir, "plume merge");
  BatchResult result;
  // No shard may change while it is read.
  std::vector<std::unique_ptr<FolderLock>> shard_locks;
  for (const fs::path& dir : shard_dirs) shard_locks.push_back(std::make_unique<FolderLock>(dir, "plume merge"));

  std::optional<Scenario> scenario;
  std::map<std::uint32_t, std::vector<Score>> by_run;
  double wall_time_s = 0.0;
  std::uint32_t shard_count = 0;
  std::vector<bool> seen_shard;
  for (const fs::path& dir : shard_dirs) {
    const Scenario s = load_scenario_file(dir / results_files::kScenario);
    if (!scenario) {
      scenario = s;
    } else if (identity_of(s) != identity_of(*scenario) || s.runs != scenario->runs) {
      throw BatchError("merge: " + dir.string() + " holds a different scenario from " +
                       shard_dirs.front().string());
    }
    const json b = read_json_file(dir / results_files::kBatch);
    const auto count = whole_number_at<std::uint32_t>(b, "shard_count");
    const auto index = whole_number_at<std::uint32_t>(b, "shard_index");
    if (shard_count == 0) {
      shard_count = count;
      seen_shard.assign(count, false);
    } else if (count != shard_count) {
      throw BatchError("merge: " + dir.string() + " is one of " + std::to_string(count) +
                       " shards, the others of " + std::to_string(shard_count));
    }
    if (index >= count || seen_shard[index]) {
      throw BatchError("merge: shard " + std::to_string(index) + " given twice");
    }
    seen_shard[index] = true;
    const std::vector<std::uint32_t> order = shard_run_indices(s.runs, index, count);
    CheckedRuns kept = check_runs_file(dir / results_files::kRuns, s, order);
    if (kept.runs != order.size()) {
      throw BatchError("merge: " + dir.string() + " has " + std::to_string(kept.runs) + " of its " +
                       std::to_string(order.size()) + " runs; rerun `plume run` into it to finish the shard");
    }
    for (Score& sc : kept.scores) by_run[sc.run].push_back(std::move(sc));
    if (fs::exists(dir / results_files::kSummary)) {
      wall_time_s += read_json_file(dir / results_files::kSummary).value("wall_time_s", 0.0);
    }
  }
  for (std::uint32_t i = 0; i < shard_count; ++i) {
    if (!seen_shard[i]) {
      throw BatchError("merge: shard " + std::to_string(i) + "/" + std::to_string(shard_count) +
                       " is missing");
    }
  }
  const LineIdentity identity{scenario_digest(*scenario), scenario->master_seed};
  std::string text;
  for (auto& [run, scores] : by_run) {
    for (const Score& sc : scores) text += score_to_json_line(sc, identity) + '\n';
  }

  // The output is new, or an earlier merge of this same batch (which the
  // shards then reproduce line for line); anything else is another batch.
  const json whole = batch_json(0, 1);
  const fs::path runs_path = out_dir / results_files::kRuns;
  if (!is_fresh_results_folder(out_dir)) {
    check_folder_is_this_batch(out_dir, *scenario, whole);
    const Scenario earlier = load_scenario_file(out_dir / results_files::kScenario);
    std::ifstream in(runs_path, std::ios::binary);
    const std::string existing((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (earlier.runs != scenario->runs || text.compare(0, existing.size(), existing) != 0) {
      throw BatchError("merge: " + out_dir.string() + " holds another batch's results (" +
                       std::to_string(earlier.runs) + " runs, lines the shards do not reproduce); "
                       "choose a new --out");
    }
  }
  write_folder_identity(out_dir, *scenario, whole);
  write_text_file_atomically(runs_path, text);

  const CheckedRuns written = check_runs_file(runs_path, *scenario, shard_run_indices(scenario->runs, 0, 1));
  result.scores = written.scores;
  result.runs_in_shard = scenario->runs;
  result.runs_resumed = static_cast<std::uint32_t>(written.runs);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  BatchInfo info;
  info.scenario = scenario->name;
  info.master_seed = scenario->master_seed;
  info.runs = scenario->runs;
  info.wall_time_s = wall_time_s;
  result.summary = write_summary_files(out_dir, *scenario, result.scores, info);
  return result;
}

}  // namespace plume::scenarios
