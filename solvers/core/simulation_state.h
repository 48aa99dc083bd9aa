// Everything a pipeline's stages read and write during a step. The experiment runner owns it;
// stages get it by reference. State that outlives a step and that the output and the checkpoint
// must see, but that only some variants have (the wake's elements), is a component
// (core/state_components.h); a stage's scratch space stays in the stage.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/boundary_particles.h"
#include "core/channel_flow.h"
#include "core/fault_check.h"
#include "core/field_table.h"
#include "core/liquid_particles.h"
#include "core/neighbour_lists.h"
#include "core/neighbour_search.h"
#include "core/prescribed_path.h"
#include "core/smoothing_kernel.h"
#include "core/sph_parameters.h"
#include "core/state_components.h"
#include "core/vec3.h"

namespace wake {

// Axis-aligned box that liquid must stay inside; leaving it is a fault.
struct Domain {
  Vec3 min, max;  // m
  bool contains(const Vec3& x) const {
    return x.x >= min.x && x.x <= max.x && x.y >= min.y && x.y <= max.y && x.z >= min.z &&
           x.z <= max.z;
  }
};

// Bounds and extremes measured during a step, for the time-step control and diagnostics.
struct StepStatistics {
  double max_speed = 0.0;          // m/s, max |v| over liquid
  double max_acceleration = 0.0;   // m/s^2, max |a| over liquid
  double dt_cfl = 0.0;             // s, CFL bound of this step
  double dt_force = 0.0;           // s, force bound of this step
  double max_density_ratio = 0.0;  // max rho / rho0
};

// An obstacle that moves rigidly on a prescribed path: its boundary particles are the slots
// [first, first + count) of SimulationState::boundary, at reference + path.offset(t).
struct MovingBody {
  std::uint16_t body = 0;
  std::size_t first = 0, count = 0;
  std::vector<Vec3> reference;  // m, positions at t = 0
  PrescribedPath path = PrescribedPath::rest();
};

struct SimulationState {
  // `box`: where liquid may be; `grid_box`: what the neighbour grids cover (box plus walls).
  SimulationState(const SphParameters& sph_params, const TimeStepParameters& dt_params,
                  const Domain& box, const Domain& grid_box)
      : sph(sph_params),
        time_step(dt_params),
        kernel(sph_params.support_radius, sph_params.kernel_shape),
        domain(box),
        liquid_grid(grid_box.min, grid_box.max, sph_params.support_radius),
        boundary_grid(grid_box.min, grid_box.max, sph_params.support_radius) {}

  SphParameters sph;
  TimeStepParameters time_step;
  FaultLimits fault_limits;
  SmoothingKernel kernel;
  Domain domain;
  // The tank's inner faces (m); an open face (inflow, outflow, the top) lies at infinity. Filament
  // nodes are kept inside it (synthesis/solid_constraint.h). Default: no walls.
  Domain tank_interior{
      {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
       -std::numeric_limits<double>::infinity()},
      {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
       std::numeric_limits<double>::infinity()}};

  LiquidParticles liquid;
  BoundaryParticles boundary;

  NeighbourSearch liquid_grid;            // over liquid positions, rebuilt every step
  NeighbourSearch boundary_grid;          // over boundary positions, rebuilt only when they move
  NeighbourLists liquid_neighbours;       // liquid -> liquid, self included
  NeighbourLists boundary_neighbours;     // liquid -> boundary
  bool boundary_moved = true;             // set by obstacle motion; forces grid and volume rebuild
  std::vector<MovingBody> moving_bodies;  // empty: every boundary particle is static
  std::optional<ChannelFlow> channel;     // open-channel inflow/outflow, if the scene has one

  // What the stages above the SPH keep here without the core knowing their types: the wake's
  // elements and parameters (synthesis/wake_state.h), the surface tension stage's counters.
  StateComponents components;
  // What the variant writes besides the liquid's fields: its per-step counters and per-frame
  // element groups, declared by its pipeline factory (core/field_table.h).
  FieldTable fields;

  int resort_interval = 20;  // re-order particle arrays by Z-order every this many steps
  double time = 0.0;         // s
  double dt = 0.0;           // s, the step being taken
  std::int64_t step = 0;     // steps completed
  StepStatistics stats;
};

}  // namespace wake
