// One full run of the paper's scenario on the pure cores (spin-up, mission,
// return home or T_max), and the per-run cost of scoring and writing it.
// `plume run scenarios/paper_table1.json --jobs 2` takes about
// 1000 x (time of BM_PaperRun) / 2 on two free cores.
#include <benchmark/benchmark.h>

#include "scenarios/results_runs.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/single_run.h"

namespace {

using namespace plume::scenarios;

const Scenario& paper() {
  static const Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/paper_table1.json");
  return s;
}

void BM_PaperRun(benchmark::State& state) {
  const Scenario& s = paper();
  std::uint32_t i = 0;
  double mission_s = 0.0;
  for (auto _ : state) {
    const RunResult r = run_single(s, i, run_seed_for(s, i), {});
    mission_s += r.end_t_s;
    ++i;
    benchmark::DoNotOptimize(r);
  }
  state.counters["mission_s"] = benchmark::Counter(mission_s / static_cast<double>(i));
}
BENCHMARK(BM_PaperRun)->Unit(benchmark::kMillisecond)->Iterations(8);

void BM_ScoreAndFormatRun(benchmark::State& state) {
  const Scenario& s = paper();
  const RunResult r = run_single(s, 0, run_seed_for(s, 0), {});
  const ScoringParams p = scoring_params(s);
  const LineIdentity identity{scenario_digest(s), s.master_seed};
  for (auto _ : state) {
    std::string lines;
    for (const Score& sc : score_run(p, r)) lines += score_to_json_line(sc, identity);
    benchmark::DoNotOptimize(lines);
  }
}
BENCHMARK(BM_ScoreAndFormatRun)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
