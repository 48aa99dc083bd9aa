// WCSPH cost per stage (and the CSF surface tension stage) at 10 K, 60 K and 240 K liquid particles
// (a resting block in a closed tank, spacing h/2: ~33 neighbours), 1 and 2 threads; density,
// forces and the full step also per kernel shape (kernel 0: cubic spline, 1: Wendland C2) and per
// precision of the pair loops (the *ByPrecision cases; precision 0: double, 1: float,
// discretisation.precision), the cubic spline.
// Counters: ms per call and seconds per particle, so "cost per particle stays flat" can be read off
// directly.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>

#include "core/radius_scan.h"
#include "resting_block.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "sph/akinci_boundary.h"
#include "sph/neighbour_update.h"
#include "sph/pressure_viscosity_forces.h"
#include "sph/summation_density.h"
#include "surface/csf_surface_tension.h"
#include "variants/variant_registry.h"

namespace {

// range(0) particles, range(1) threads and, with `per_kernel`, range(2) the kernel shape.
std::unique_ptr<wake::Simulation> makeBlock(const benchmark::State& st, bool per_kernel) {
  const bool wendland = per_kernel && st.range(2) == 1;
  return wake::bench::makeRestingBlock(st.range(0), static_cast<int>(st.range(1)), {},
                                       wendland ? "wendland_c2" : "cubic_spline");
}

void report(benchmark::State& st, const wake::Simulation& sim) {
  const double n = static_cast<double>(sim.state().liquid.size());
  st.counters["liquid"] = n;
  st.counters["neighbours"] = static_cast<double>(sim.state().liquid_neighbours.totalPairs()) / n;
  // 1 where the neighbour search's distance scan runs 8-wide (AVX-512), 0 for the scalar build.
  st.counters["avx512_scan"] = wake::radius_scan::vectorised() ? 1.0 : 0.0;
  // Seconds per particle per call (printed with an SI prefix, e.g. 350n).
  st.counters["s_per_particle"] =
      benchmark::Counter(n * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// range(0) particles, range(1) threads, range(2) the precision (0 double, 1 float).
std::unique_ptr<wake::Simulation> makeBlockByPrecision(const benchmark::State& st) {
  return wake::bench::makeRestingBlock(st.range(0), static_cast<int>(st.range(1)), {},
                                       "cubic_spline", st.range(2) == 1 ? "float" : "double");
}

// `stage` timed on the state of `sim` (a block from makeBlock or makeBlockByPrecision).
template <class F>
void runStage(benchmark::State& st, std::unique_ptr<wake::Simulation> sim, F stage) {
  for (auto _ : st) stage(sim->state());
  report(st, *sim);
}

// The whole step of `sim`, every stage of its variant.
void runSteps(benchmark::State& st, std::unique_ptr<wake::Simulation> sim) {
  for (auto _ : st) sim->step();
  report(st, *sim);
}

void BM_NeighbourSearch(benchmark::State& st) {
  runStage(st, makeBlock(st, false), wake::updateLiquidNeighbours);
}
void BM_BoundaryNeighbours(benchmark::State& st) {
  runStage(st, makeBlock(st, false), wake::updateBoundaryNeighbours);
}
void BM_Density(benchmark::State& st) {
  runStage(st, makeBlock(st, true), wake::computeSummationDensity);
}
void BM_Forces(benchmark::State& st) {
  runStage(st, makeBlock(st, true), wake::computePressureViscosityForces);
}

// The CSF stage (Eqs. 11-14) on the same block: its colour pass over every particle's
// neighbours, then curvature and force on the surface set (the block's six faces).
void BM_SurfaceTension(benchmark::State& st) {
  const wake::Stage stage = wake::makeSurfaceTensionStage(wake::SurfaceTensionParameters{});
  runStage(st, makeBlock(st, false), stage.run);
}

void BM_DensityByPrecision(benchmark::State& st) {
  runStage(st, makeBlockByPrecision(st), wake::computeSummationDensity);
}
void BM_ForcesByPrecision(benchmark::State& st) {
  runStage(st, makeBlockByPrecision(st), wake::computePressureViscosityForces);
}
void BM_FullStepByPrecision(benchmark::State& st) {
  runSteps(st, makeBlockByPrecision(st));
}

void BM_FullStep(benchmark::State& st) {
  runSteps(st, makeBlock(st, true));
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {10000L, 60000L, 240000L})
    for (long t : {1L, 2L}) b->Args({n, t});
  b->ArgNames({"particles", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

void sizesAndKernels(benchmark::internal::Benchmark* b) {
  for (long n : {10000L, 60000L, 240000L})
    for (long t : {1L, 2L})
      for (long k : {0L, 1L}) b->Args({n, t, k});
  b->ArgNames({"particles", "threads", "kernel"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

// 1 and 2 threads: the float loops gain more on one thread (docs/performance.md "Precision").
void sizesAndPrecisions(benchmark::internal::Benchmark* b) {
  for (long n : {10000L, 60000L, 240000L})
    for (long t : {1L, 2L})
      for (long p : {0L, 1L}) b->Args({n, t, p});
  b->ArgNames({"particles", "threads", "precision"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_NeighbourSearch)->Apply(sizes);
BENCHMARK(BM_BoundaryNeighbours)->Apply(sizes);
BENCHMARK(BM_Density)->Apply(sizesAndKernels);
BENCHMARK(BM_Forces)->Apply(sizesAndKernels);
BENCHMARK(BM_SurfaceTension)->Apply(sizes);
BENCHMARK(BM_FullStep)->Apply(sizesAndKernels);
BENCHMARK(BM_DensityByPrecision)->Apply(sizesAndPrecisions);
BENCHMARK(BM_ForcesByPrecision)->Apply(sizesAndPrecisions);
BENCHMARK(BM_FullStepByPrecision)->Apply(sizesAndPrecisions);

}  // namespace

BENCHMARK_MAIN();
