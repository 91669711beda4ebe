#include "scenarios/runs_check.h"

#include <algorithm>
#include <string>
#include <utility>

#include "scenarios/batch_error.h"
#include "scenarios/results_runs.h"
#include "scenarios/results_revision.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/single_run.h"

namespace plume::scenarios {

namespace fs = std::filesystem;

CheckedRuns check_runs_file(const fs::path& path, const Scenario& scenario, const std::vector<std::uint32_t>& order) {
  RunsFileContent content;
  try {
    content = read_runs_jsonl(path);
  } catch (const std::exception& e) {
    throw BatchError(std::string(e.what()) + " (not a line plume writes; the folder needs repair, or use another --out)");
  }
  using Pair = std::pair<std::string, std::string>;
  std::vector<Pair> expected;
  for (const VehicleSpec& v : scenario.vehicles) {
    for (const std::string& d : declarator_names(v)) expected.emplace_back(v.id, d);
  }
  std::sort(expected.begin(), expected.end());
  const std::size_t per_run = expected.size();
  const LineIdentity identity{scenario_digest(scenario), scenario.master_seed};

  CheckedRuns out;
  std::error_code ec;
  out.file_bytes = fs::exists(path, ec) ? fs::file_size(path, ec) : 0;
  if (per_run == 0) return out;
  std::vector<Pair> seen;
  for (std::size_t line = 0; line < content.scores.size(); ++line) {
    const Score& s = content.scores[line];
    const std::string where = path.string() + ":" + std::to_string(line + 1) + ": ";
    const std::size_t k = line / per_run;
    if (k >= order.size()) {
      throw BatchError(where + "a line past the " + std::to_string(order.size()) + " runs of this batch (" +
                       std::to_string(content.scores.size()) + " lines, " + std::to_string(per_run) + " per run)");
    }
    const std::optional<LineIdentity>& id = content.identities[line];
    if (!id) {
      throw BatchError(where + "the line has no scenario_digest and master_seed: an older plume wrote it; "
                       "finish the batch with that plume, or run into a new --out (plume report still reads it)");
    }
    if (id->scenario_digest != identity.scenario_digest) {
      throw BatchError(where + "written for scenario digest " + id->scenario_digest + ", but " + scenario.name +
                       " has digest " + identity.scenario_digest +
                       " (another scenario's results, or another build's whose runs differ: this plume makes results "
                       "revision " + std::to_string(kResultsRevision) + "; run into a new --out)");
    }
    if (id->master_seed != identity.master_seed) {
      throw BatchError(where + "written with master seed " + std::to_string(id->master_seed) + ", expected " +
                       std::to_string(identity.master_seed));
    }
    if (s.run != order[k]) {
      throw BatchError(where + "expected run " + std::to_string(order[k]) + ", found run " + std::to_string(s.run));
    }
    const std::uint64_t seed = run_seed_for(scenario, s.run);
    if (s.seed != seed) {
      throw BatchError(where + "run " + std::to_string(s.run) + " has seed " + std::to_string(s.seed) +
                       ", expected " + std::to_string(seed) + " (derived from master seed " +
                       std::to_string(scenario.master_seed) + ")");
    }
    seen.emplace_back(s.vehicle, s.declarator);
    if (seen.size() == per_run) {
      std::sort(seen.begin(), seen.end());
      if (seen != expected) {
        throw BatchError(path.string() + ":" + std::to_string(line + 2 - per_run) + ": run " + std::to_string(s.run) +
                         " does not hold one line per vehicle and declarator of the scenario");
      }
      seen.clear();
      out.runs = k + 1;
    }
  }
  const std::size_t kept = out.runs * per_run;
  out.scores.assign(content.scores.begin(), content.scores.begin() + static_cast<std::ptrdiff_t>(kept));
  out.bytes = kept ? content.line_end_bytes[kept - 1] : 0;
  return out;
}

}  // namespace plume::scenarios
