#include "scenarios/scenario_digest.h"

#include <cstdint>
#include <cstdio>

#include "scenarios/results_revision.h"
#include "scenarios/scenario_loader.h"

namespace plume::scenarios {

std::string scenario_digest(const Scenario& scenario) {
  nlohmann::json j = scenario_to_json(scenario);
  j.erase("runs");
  j.erase("master_seed");
  j.erase("expect");  // what a batch is judged by does not change its runs
  j["results_revision"] = kResultsRevision;  // the code that makes the runs
  // nlohmann::json keeps object keys sorted, so equal scenarios dump equally.
  return fnv1a_hex(j.dump());
}

std::string fnv1a_hex(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a offset basis
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace plume::scenarios
