#pragma once
// A short name for "the same scenario": 16 hex digits of FNV-1a (64 bit) over
// the resolved scenario's JSON without `runs` (a batch may be extended) and
// without `master_seed` (every runs.jsonl line carries that itself), with the
// results revision of this build (results_revision.h). It guards results
// against mixing by mistake; it is no defence against forgery.

#include <string>
#include <string_view>

#include "scenarios/scenario.h"

namespace plume::scenarios {

std::string scenario_digest(const Scenario& scenario);

// 16 hex digits of FNV-1a (64 bit) of `text`: the digest's hash.
std::string fnv1a_hex(std::string_view text);

}  // namespace plume::scenarios
