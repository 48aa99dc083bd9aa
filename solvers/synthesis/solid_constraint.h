// Keeps filament nodes out of solids: the tank's walls and the obstacles. A node moves with
// the liquid's SPH velocity less the u' the wake itself put into the liquid
// (liquid_velocity_sampling.h); next to a wall the liquid cannot follow u' into it, so the
// difference carries nodes into the wall. Measured on the paper bunny after 10 s without this:
// 21 % of all nodes below the floor (18 % deeper than 0.1 m) and 11 % more than 0.05 m inside the
// bunny, held there in the slow near-wall liquid. A node inside a solid is put back onto its
// face, as the liquid it moves with would be by the wall's pressure.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/simulation_state.h"
#include "core/vec3.h"

namespace wake {

class SolidConstraint {
 public:
  // Moves each of `points` (M positions, m, in place) that lies in a solid onto its face:
  //  - tank walls: clamped into state.tank_interior, the walls' inner faces;
  //  - obstacles: the obstacle sample b nearest to the point gives the local face, the plane
  //    through x_b with normal n_b (surface samples sit on the face); a point behind it by
  //    d = -(x - x_b).n_b > 0 moves by d n_b. Only samples within reach count: twice the
  //    obstacles' median sample spacing, at most the liquid spacing (nodes move a few mm per
  //    step and are corrected every step, so a deeper point does not occur).
  // The nearest sample is looked up in a voxel map per obstacle, built at the first call in the
  // obstacle's reference frame (rigid translation on its path: the map moves with it), voxels of
  // half the reach holding the sample nearest to their centre. A fixed-radius neighbour query
  // per node cost as much as sampling the liquid velocity there; the lookup is O(1).
  // Returns how many points were moved; `moved`, when not empty (one entry per point), gets 1
  // for each point moved and 0 for the others. Throws std::invalid_argument on a size mismatch.
  std::size_t apply(std::span<Vec3> points, const SimulationState& state,
                    std::span<std::uint8_t> moved = {});

  // m; 0 before the first apply() or without obstacles.
  double reach() const { return reach_; }

 private:
  // One obstacle's samples in its reference frame and their voxel map.
  struct Body {
    std::size_t first_slot = 0;   // boundary slot of sample 0 (an obstacle's slots are contiguous)
    std::vector<Vec3> reference;  // sample positions at the reference placement, m
    Vec3 origin;                  // voxel (0, 0, 0)'s lower corner, reference frame, m
    std::array<int, 3> dims{};
    std::vector<std::int32_t> nearest;  // per voxel: sample index, -1 if none within reach
  };
  void build(const SimulationState& state);

  bool built_ = false;
  double reach_ = 0.0, voxel_ = 0.0;  // m
  std::vector<Body> bodies_;
};

}  // namespace wake
