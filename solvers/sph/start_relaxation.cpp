#include "sph/start_relaxation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/induced_velocity.h"
#include "core/pipeline.h"
#include "core/simulation_state.h"
#include "sph/energy_budget.h"
#include "sph/time_step_control.h"

namespace wake {
namespace {

double potentialEnergy(const SimulationState& s) {
  const EnergyBudget e = energyBudget(s);
  return e.gravitational + e.internal + e.wall_internal;
}

}  // namespace

StartRelaxationReport relaxStart(SimulationState& state, const Pipeline& forces, double duration,
                                 double damping) {
  StartRelaxationReport report;
  if (!(duration > 0.0)) return report;
  LiquidParticles& f = state.liquid;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
  // Initial velocities by id: the neighbour search re-sorts the arrays.
  std::uint32_t max_id = 0;
  for (std::uint32_t id : f.id) max_id = std::max(max_id, id);
  std::vector<Vec3> initial(f.size() == 0 ? 0 : max_id + 1);
  for (std::size_t i = 0; i < f.size(); ++i) initial[f.id[i]] = f.velocity[i];
  std::fill(f.velocity.begin(), f.velocity.end(), Vec3{});
  if (std::vector<Vec3>* induced = f.attached.find(kInducedVelocity))
    std::fill(induced->begin(), induced->end(), Vec3{});

  const double t0 = state.time;
  double first_potential = 0.0;
  StepTimes times;
  while (state.time - t0 < duration) {
    forces.run(state, times);
    chooseTimeStep(state);
    if (report.steps == 0) first_potential = potentialEnergy(state);
    ++report.steps;
    const double dt = state.dt;
    // Symplectic Euler's kick, then the damping term's exact decay over the step (stable for
    // any gamma dt), then the drift.
    const double decay = std::exp(-damping * dt);
    double max_aa = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max_aa)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      f.velocity[i] = (f.velocity[i] + f.acceleration[i] * dt) * decay;
      f.position[i] += f.velocity[i] * dt;
      max_aa = std::max(max_aa, squaredNorm(f.acceleration[i]));
    }
    report.final_max_acceleration = std::sqrt(max_aa);
    state.time += dt;
    state.step += 1;
  }
  report.released_energy = first_potential - potentialEnergy(state);
  report.final_max_speed = state.stats.max_speed;

  for (std::size_t i = 0; i < f.size(); ++i) f.velocity[i] = initial[f.id[i]];
  std::fill(f.acceleration.begin(), f.acceleration.end(), Vec3{});
  state.time = t0;
  state.step = 0;
  state.dt = 0.0;
  state.stats = StepStatistics{};
  return report;
}

}  // namespace wake
