// The per-particle 3 x 3 linear algebra of the vortex particle method and the micropolar model
// (solvers/vortex/mat3.h): the corrected SPH velocity gradient (one renormalisation matrix and
// its inverse per point), vortex stretching (one matrix exponential per vortex particle) and the
// micropolar stage's corrected curls (three 3 x 3 sums and one inverse per liquid particle), on
// the resting block of bench_wcsph (spacing 0.02 m, h = 0.04 m) at 10 K and 60 K liquid
// particles, 1 and 2 threads. Counter s_per_item: seconds per point, vortex particle or liquid
// particle. Written to compare the hand-written 3 x 3 code with Eigen's.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "resting_block.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "turbulence/micropolar.h"
#include "variants/variant_registry.h"
#include "vortex/velocity_gradient.h"
#include "vortex/vortex_particle_dynamics.h"

namespace {

std::unique_ptr<wake::Simulation> makeBlock(long particles, int threads) {
  auto sim = wake::bench::makeRestingBlock(particles, threads,
                                           {{"micropolar", {{"coupling_viscosity", 1e-3}}}});
  // A rotating, shearing velocity field, so that every sum is non-trivial.
  wake::LiquidParticles& f = sim->state().liquid;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const wake::Vec3 x = f.position[i];
    f.velocity[i] = {0.3 * x.y - 0.1 * x.z, -0.3 * x.x + 0.2 * x.z * x.z, 0.05 * x.x * x.y};
    f.declare(wake::kMicroRotation)[i] = {0.1 * x.z, 0.2 * x.x, -0.1 * x.y};
  }
  return sim;
}

void perItem(benchmark::State& st, double items) {
  st.counters["s_per_item"] =
      benchmark::Counter(items * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The corrected velocity gradient at every liquid particle's position.
void BM_VelocityGradient(benchmark::State& st) {
  auto sim = makeBlock(st.range(0), static_cast<int>(st.range(1)));
  const wake::SimulationState& s = sim->state();
  std::vector<wake::Mat3> out(s.liquid.size());
  for (auto _ : st) {
    wake::sphVelocityGradient(s.liquid.position, s.liquid, s.liquid_grid, s.kernel, out);
    benchmark::DoNotOptimize(out.data());
  }
  perItem(st, static_cast<double>(out.size()));
}

// exp(G dt) omega for as many vortex particles as the block has liquid particles, G random with
// entries of order 10 1/s and dt = 1e-3 s (one thread: stretchVorticity is serial).
void BM_StretchVorticity(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  wake::VortexParticles vp;
  std::vector<wake::Mat3> g(n);
  for (std::size_t p = 0; p < n; ++p) {
    vp.add({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 1e-6, 0.0);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) g[p](a, b) = u(rng);
  }
  const std::vector<wake::Vec3> start = vp.omega;
  for (auto _ : st) {
    vp.omega = start;
    wake::stretchVorticity(vp, g, 1e-3, 1e6);
    benchmark::DoNotOptimize(vp.omega.data());
  }
  perItem(st, static_cast<double>(n));
}

// The micropolar model's curls of v and omega (and lap omega) of every liquid particle.
void BM_MicropolarCurls(benchmark::State& st) {
  auto sim = makeBlock(st.range(0), static_cast<int>(st.range(1)));
  wake::MicropolarField field;
  for (auto _ : st) {
    wake::computeMicropolarCurls(sim->state(), field);
    benchmark::DoNotOptimize(field.velocity_curl.data());
  }
  perItem(st, static_cast<double>(sim->state().liquid.size()));
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {10000L, 60000L})
    for (long t : {1L, 2L}) b->Args({n, t});
  b->ArgNames({"particles", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_VelocityGradient)->Apply(sizes);
BENCHMARK(BM_StretchVorticity)
    ->Arg(10000)
    ->Arg(60000)
    ->ArgName("particles")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_MicropolarCurls)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
