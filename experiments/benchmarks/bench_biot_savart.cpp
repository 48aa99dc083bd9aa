// Biot-Savart throughput (paper Eq. 10 with the Rosenhead-Moore core, and the exact segment
// integral): point-segment interactions per second, M points x S segments, 1 and 2 threads.
// The paper-sized case is 60 K liquid points in the wake region against 2 K filament segments;
// target 3e8 interactions/s with 2 threads in double.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "vortex/biot_savart.h"
#include "vortex/vortex_ring.h"

namespace {

// S segments as 16 rings of S/16 nodes, stacked along a wake; M points spread over the same box.
struct WakeCase {
  wake::FilamentSet filaments;
  std::vector<wake::Vec3> points;
};

WakeCase makeCase(std::size_t point_count, std::size_t segment_count) {
  WakeCase c;
  constexpr std::size_t kRings = 16;
  for (std::size_t r = 0; r < kRings; ++r) {
    const wake::Vec3 centre{0.0, 0.0, 0.5 * static_cast<double>(r)};
    c.filaments.add(wake::sampleRing(centre, 1.0, segment_count / kRings), 1.0, 0.05);
  }
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), z(-0.5, 8.0);
  c.points.resize(point_count);
  for (auto& p : c.points) p = {xy(rng), xy(rng), z(rng)};
  return c;
}

void BM_InducedVelocity(benchmark::State& state, wake::BiotSavartMethod method) {
  const auto points = static_cast<std::size_t>(state.range(0));
  const auto segments = static_cast<std::size_t>(state.range(1));
  const wake::BiotSavartOptions options{method, static_cast<int>(state.range(2))};
  const WakeCase c = makeCase(points, segments);
  std::vector<wake::Vec3> u(points);
  for (auto _ : state) {
    wake::inducedVelocity(c.filaments, c.points, u, options);
    benchmark::DoNotOptimize(u.data());
    benchmark::ClobberMemory();
  }
  const double pairs = static_cast<double>(points) * static_cast<double>(c.filaments.nodeCount());
  state.counters["interactions_per_s"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = static_cast<double>(options.threads);
}

// Wall time, not the main thread's CPU time, is what the OpenMP loop saves.
BENCHMARK_CAPTURE(BM_InducedVelocity, midpoint, wake::BiotSavartMethod::kMidpoint)
    ->ArgNames({"points", "segments", "threads"})
    ->Args({60000, 2048, 1})
    ->Args({60000, 2048, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_InducedVelocity, exact_segment, wake::BiotSavartMethod::kExactSegment)
    ->ArgNames({"points", "segments", "threads"})
    ->Args({60000, 2048, 1})
    ->Args({60000, 2048, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
