// What results revision kResultsRevision means: the scored lines of a few
// short runs (one vehicle with the paper's stack; three cooperating ones),
// pinned. A change that alters any run fails here and must bump
// kResultsRevision (scenarios/results_revision.h) and re-pin, so that a
// results folder of the older code is refused on resume, not mixed.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "scenarios/results_revision.h"
#include "scenarios/results_runs.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "scenarios/single_run.h"
#include "test_paths.h"

namespace plume::scenarios {
namespace {

using json = nlohmann::json;

// FNV-1a (scenario_digest.h) over the runs.jsonl lines of runs [0, runs) of a shipped scenario
// cut to a mission of t_max_s; with `cooperative`, every vehicle's third declarator replaced by it.
std::string lines_digest(const char* file, double t_max_s, std::uint32_t runs, const json& cooperative = nullptr) {
  std::ifstream in(testing::source_dir() / "scenarios" / file);
  json doc = json::parse(in);
  doc["mission"]["t_max_s"] = t_max_s;
  if (!cooperative.is_null()) {
    for (json& v : doc["vehicles"]) v["declarators"][2] = cooperative;
  }
  const Scenario s = scenario_from_json(doc, file);
  const LineIdentity identity{"-", s.master_seed};  // the lines, not the digest
  std::string lines;
  std::size_t declared = 0;
  for (std::uint32_t i = 0; i < runs; ++i) {
    for (const Score& score : score_run(scoring_params(s), run_single(s, i, run_seed_for(s, i), {}))) {
      declared += score.outcome == Outcome::kSuccess;
      lines += score_to_json_line(score, identity) + "\n";
    }
  }
  EXPECT_GT(declared, 0u) << file << ": pinned runs that declare nothing would pin little";
  return fnv1a_hex(lines);
}

TEST(ResultsRevision, PinnedRunsAreTheOnesThisRevisionMakes) {
  const std::string bump = "these runs changed: bump kResultsRevision (now " + std::to_string(kResultsRevision) +
                           ") in scenarios/results_revision.h, say why there, and re-pin";
  EXPECT_EQ(lines_digest("paper_table1.json", 400.0, 2), "c171efa05ead1a84") << bump;
  EXPECT_EQ(lines_digest("swarm3_coop.json", 300.0, 1), "37d2f40791b4f565") << bump;
  // swarm3_coop.json with the cooperative declarator it named before
  // swarm_siz_f_mean_flow (swarm_siz_f, eps_F 6 m, N_min 4, ordered by the
  // flow measured now), so that rule's runs stay pinned too.
  const json swarm_siz_f = json::parse(R"({"name": "swarm_siz_f", "params": {"epsilon_m": 6.0, "n_min": 4}})");
  EXPECT_EQ(lines_digest("swarm3_coop.json", 300.0, 1, swarm_siz_f), "2ca47d3faf277c35") << bump;
}

TEST(ResultsRevision, IsPartOfTheScenarioDigest) {
  std::ifstream in(testing::source_dir() / "scenarios" / "smoke.json");
  const Scenario s = scenario_from_json(json::parse(in), "smoke.json");
  // The digest is of the canonical scenario with the revision beside it:
  // the same scenario under another revision has another digest.
  EXPECT_NE(scenario_digest(s), "fe6c78d8758b7a76");  // smoke's digest at revision 2
}

}  // namespace
}  // namespace plume::scenarios
