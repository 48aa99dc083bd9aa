// Biot-Savart throughput (paper Eq. 10 with the Rosenhead-Moore core, and the exact segment
// integral): point-segment interactions per second, M points x S segments, 1 and 2 threads.
// The paper-sized case is 60 K liquid points in the wake region against 2 K filament segments;
// target 3e8 interactions/s with 2 threads in double. The Barnes-Hut tree (opening_angle > 0) is
// timed beside the direct sum on the same case, with its error.
#include <benchmark/benchmark.h>

#include <cmath>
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

// range(3): Barnes-Hut opening angle x 100 (0 = direct sum). For the tree the counter
// interactions_per_s counts the direct sum's M x S pairs, so it reads as the equivalent direct
// throughput; relative_l2 is its error against the direct sum (computed once, outside the timing).
void BM_InducedVelocity(benchmark::State& state, wake::BiotSavartMethod method) {
  const auto points = static_cast<std::size_t>(state.range(0));
  const auto segments = static_cast<std::size_t>(state.range(1));
  const wake::BiotSavartOptions options{method, static_cast<int>(state.range(2)),
                                        static_cast<double>(state.range(3)) / 100.0};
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
  if (options.opening_angle > 0.0) {
    std::vector<wake::Vec3> direct(points);
    wake::inducedVelocity(c.filaments, c.points, direct, {method, options.threads, 0.0});
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < points; ++i) {
      num += wake::squaredNorm(u[i] - direct[i]);
      den += wake::squaredNorm(direct[i]);
    }
    state.counters["relative_l2"] = std::sqrt(num / den);
  }
}

// Wall time, not the main thread's CPU time, is what the OpenMP loop saves.
// The paper-sized direct case, and the paper bunny's wake after 2.5 s (11 K liquid particles in
// Cv, 5.6 K segments) direct and through the tree at theta = 0.3, 0.5, 0.7.
void cases(benchmark::internal::Benchmark* b) {
  b->ArgNames({"points", "segments", "threads", "theta_x100"});
  for (long t : {1L, 2L}) b->Args({60000, 2048, t, 0});
  for (long theta : {0L, 30L, 50L, 70L}) b->Args({11200, 5600, 2, theta});
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}
BENCHMARK_CAPTURE(BM_InducedVelocity, midpoint, wake::BiotSavartMethod::kMidpoint)->Apply(cases);
BENCHMARK_CAPTURE(BM_InducedVelocity, exact_segment, wake::BiotSavartMethod::kExactSegment)
    ->Apply(cases);

}  // namespace

BENCHMARK_MAIN();
