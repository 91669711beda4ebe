#include "scenarios/cli/expectation_verdict.h"

#include <cstdio>

#include "scenarios/batch_runner.h"
#include "scenarios/durable_write.h"
#include "scenarios/results_files.h"

namespace plume::scenarios {

int judge_expectations(const Scenario& scenario, const std::filesystem::path& results_dir,
                       const std::string& junit_path) {
  if (scenario.expect.empty() && junit_path.empty()) return 0;
  const std::filesystem::path summary_path = results_dir / results_files::kSummary;
  const nlohmann::json summary = read_json_file(summary_path);
  const std::vector<ExpectationResult> results = check_expectations(scenario.expect, summary);
  std::size_t failed = 0;
  for (const ExpectationResult& r : results) {
    std::printf("%s\n", expectation_line(r).c_str());
    failed += r.passed ? 0 : 1;
  }
  if (!junit_path.empty()) write_text_file_atomically(junit_path, junit_xml(scenario.name, results));
  if (failed) {
    std::fprintf(stderr, "error: %s: %zu of %zu expectations failed (results kept in %s)\n", scenario.name.c_str(),
                 failed, results.size(), results_dir.string().c_str());
    return kExitExpectation;
  }
  return 0;
}

}  // namespace plume::scenarios
