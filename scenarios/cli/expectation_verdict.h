#pragma once
// After plume run (a whole batch) and plume merge: judge the scenario's
// expectations on the folder's summary.json, print one line each, write the
// JUnit file if asked, and give the exit status (0, or kExitExpectation).

#include <filesystem>
#include <string>

#include "scenarios/scenario.h"

namespace plume::scenarios {

// Exit status of a batch whose results were written but an expectation failed.
inline constexpr int kExitExpectation = 4;

int judge_expectations(const Scenario& scenario, const std::filesystem::path& results_dir,
                       const std::string& junit_path);

}  // namespace plume::scenarios
