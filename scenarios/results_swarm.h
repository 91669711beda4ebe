#pragma once
// swarm.jsonl: with several vehicles, one line per (run, declarator group) —
// the per-run figures of score_swarm_runs() (swarm_scoring.h), each line
// starting with the identity runs.jsonl lines carry. Derived from runs.jsonl
// alone and rewritten atomically with summary.json, so a resumed or merged
// batch holds exactly the lines of its runs.jsonl.

#include <string>
#include <vector>

#include "scenarios/results_runs.h"
#include "scenarios/swarm_scoring.h"

namespace plume::scenarios {

std::string swarm_run_to_json_line(const SwarmRunScore& run, const LineIdentity& identity, double min_separation_m);
std::string swarm_jsonl(const std::vector<SwarmRunScore>& runs, const LineIdentity& identity, double min_separation_m);

}  // namespace plume::scenarios
