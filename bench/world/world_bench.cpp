// World step speed at the paper profile in steady state (after a 120 s
// spin-up, ~400 live filaments): one step plus, per vehicle, one
// concentration query and one flow query. Run:
//   build-*/bin/bench_world --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <vector>

#include "world/normal_stream.h"
#include "world/plume_model.h"

namespace {

using plume::world::PlumeModel;
using plume::world::PlumeParams;

// range(0): vehicles; range(1): release rate, filaments/s (10 = the paper profile).
void BM_WorldStep(benchmark::State& state) {
  const auto vehicles = static_cast<int>(state.range(0));
  PlumeParams params;
  if (state.range(1) > 0) params.filaments.release_rate_hz = static_cast<double>(state.range(1));
  PlumeModel model(params, 20240611);
  model.advance(120.0);
  std::vector<Eigen::Vector2d> poses;
  // Inside the area (the first six as before: 40, 50, ... 90 m downstream).
  for (int v = 0; v < vehicles; ++v) poses.emplace_back(40.0 + 10.0 * (v % 6), 2.0 * (v % 24) - 1.0);
  double sink = 0.0;
  double filaments = 0.0;
  for (auto _ : state) {
    model.step();
    for (const auto& p : poses) {
      sink += model.concentration(p);
      sink += model.velocity(p).x();
    }
    filaments += static_cast<double>(model.filament_count());
  }
  benchmark::DoNotOptimize(sink);
  const auto steps = static_cast<double>(state.iterations());
  // Seconds per step, printed with an SI prefix (e.g. "5.2u" = 5.2 us).
  state.counters["time_per_step"] = benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["filaments"] = filaments / steps;
  state.counters["vehicles"] = vehicles;
  state.counters["release_hz"] = params.filaments.release_rate_hz;
}
// The paper profile with 1, 3, 10 vehicles (BM_WorldStep/1/ is the headline figure).
BENCHMARK(BM_WorldStep)->Args({1, 0})->Args({3, 0})->Args({10, 0})->MinTime(2.0);
// Scaling (README "Measurements"): with vehicles at 10 filaments/s, with the
// release rate (so the live filaments) at 1 vehicle.
BENCHMARK(BM_WorldStep)->Name("BM_WorldStepScaleVehicles")->Args({1, 10})->Args({3, 10})->Args({10, 10})->Args({32, 10})->MinTime(1.0);
BENCHMARK(BM_WorldStep)->Name("BM_WorldStepScaleRelease")->Args({1, 5})->Args({1, 10})->Args({1, 20})->Args({1, 40})->MinTime(1.0);

// The parts alone, to see where the time goes.
void BM_FlowFieldStep(benchmark::State& state) {
  PlumeParams p;
  plume::world::FlowField flow(p.flow, p.area, 7);
  for (auto _ : state) flow.step(p.dt_s);
  state.counters["time_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FlowFieldStep)->MinTime(1.0);

void BM_Concentration(benchmark::State& state) {
  PlumeModel model(PlumeParams{}, 20240611);
  model.advance(120.0);
  double sink = 0.0;
  for (auto _ : state) sink += model.concentration({40.0, 0.0});
  benchmark::DoNotOptimize(sink);
  state.counters["filaments"] = static_cast<double>(model.filament_count());
}
BENCHMARK(BM_Concentration)->MinTime(1.0);

}  // namespace



namespace {
void BM_RngNormal(benchmark::State& state) {
  plume::world::Rng rng(3);
  double sink = 0.0;
  for (auto _ : state) sink += rng.normal();
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_RngNormal);
// The filaments' draws: 3 per filament per step, ~1200 at the paper profile.
void BM_NormalStream1200(benchmark::State& state) {
  plume::world::NormalStream normals(3);
  std::vector<float> out(1200);
  for (auto _ : state) {
    normals.fill(out.data(), out.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["time_per_draw"] =
      benchmark::Counter(static_cast<double>(state.iterations() * out.size()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NormalStream1200);
void BM_RngU64(benchmark::State& state) {
  plume::world::Rng rng(3);
  std::uint64_t sink = 0;
  for (auto _ : state) sink += rng.next_u64();
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_RngU64);
}  // namespace
BENCHMARK_MAIN();
