#include "variants/wcsph_stages.h"

#include "core/fault_check.h"
#include "core/simulation_state.h"
#include "sph/akinci_boundary.h"
#include "sph/boundary_pressure.h"
#include "sph/channel_flow_stages.h"
#include "sph/neighbour_update.h"
#include "sph/obstacle_motion.h"
#include "sph/pressure_viscosity_forces.h"
#include "sph/summation_density.h"
#include "sph/symplectic_euler.h"
#include "sph/tait_equation_of_state.h"
#include "sph/time_step_control.h"

namespace wake {

void appendSphForceStages(Pipeline& p, const SimulationState& state) {
  if (!state.moving_bodies.empty())
    p.append({"obstacle motion", TimingColumn::kCollisionDetection, moveObstacles});
  appendSphDensityAndForceStages(p, state);
}

void appendSphDensityAndForceStages(Pipeline& p, const SimulationState& state) {
  p.append({"neighbour search", TimingColumn::kSphSolver, updateLiquidNeighbours});
  p.append(
      {"boundary neighbourhoods", TimingColumn::kCollisionDetection, updateBoundaryNeighbours});
  p.append({"density", TimingColumn::kSphSolver, computeSummationDensity});
  if (state.sph.boundary_pressure == BoundaryPressure::kGhost && state.boundary.size() > 0)
    p.append({"boundary pressure", TimingColumn::kSphSolver, computeBoundaryPressure});
  p.append({"equation of state", TimingColumn::kSphSolver, computeTaitPressure});
  p.append(
      {"pressure and viscosity forces", TimingColumn::kSphSolver, computePressureViscosityForces});
}

void appendSphIntegrationStages(Pipeline& p, const SimulationState& state,
                                std::vector<Stage> after_time_step) {
  if (state.channel) p.append({"channel buffers", TimingColumn::kSphSolver, driveChannelBuffers});
  p.append({"time step", TimingColumn::kSphSolver, chooseTimeStep});
  for (Stage& stage : after_time_step) p.append(std::move(stage));
  p.append({"integration", TimingColumn::kSphSolver, integrateSymplecticEuler});
  if (state.channel)
    p.append({"inflow and outflow", TimingColumn::kSphSolver, exchangeChannelLiquid});
  p.append({"fault check", TimingColumn::kSphSolver,
            [](SimulationState& s) { checkForFaults(s, s.fault_limits); }});
}

Pipeline makeWcsphPipeline(SimulationState& state) {
  Pipeline p;
  appendSphForceStages(p, state);
  appendSphIntegrationStages(p, state);
  return p;
}

}  // namespace wake
