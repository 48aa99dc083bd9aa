#include "sph/obstacle_motion.h"

#include "core/simulation_state.h"

namespace wake {

void moveObstacles(SimulationState& state) {
  BoundaryParticles& b = state.boundary;
  // Placed at the step's start time t: the forces of this step are computed from the liquid at
  // t, so the walls must be where they are at t too.
  const double t = state.time;
  for (const MovingBody& body : state.moving_bodies) {
    const Vec3 offset = body.path.offset(t);
    const Vec3 velocity = body.path.velocity(t);
    for (std::size_t k = 0; k < body.count; ++k) {
      b.position[body.first + k] = body.reference[k] + offset;
      b.velocity[body.first + k] = velocity;
    }
  }
  state.boundary_moved = true;
}

}  // namespace wake
