// Turns a scene description into the initial simulation state: liquid lattice, tank walls.
#pragma once

#include <memory>
#include <vector>

#include "core/simulation_state.h"
#include "mesh/mesh_sampler.h"
#include "scene/scene_config.h"

namespace wake {

// Cell-centred lattice coordinates along one axis: lo + (k + 1/2) d for the whole steps d of
// about `spacing` that fit in [lo, hi], plus outside_lo / outside_hi more beyond each end.
std::vector<double> wallAxisCoordinates(double lo, double hi, double spacing, int outside_lo,
                                        int outside_hi);

// Appends the tank's wall particles (body 0) to `boundary`.
void sampleTankWalls(const Tank& tank, double spacing, BoundaryParticles& boundary);

// Appends a block's liquid particles with mass rho0 s^3; ids continue from liquid.size().
void fillLiquidBlock(const LiquidBlock& block, const SphParameters& sph, LiquidParticles& liquid);

// Moves every liquid particle by up to fraction x spacing (m) along each axis, uniformly at
// random from `seed` (discretisation.start_jitter); nothing for fraction 0.
void jitterStart(double fraction, double spacing, std::uint64_t seed, LiquidParticles& liquid);

// What the runner keeps of an obstacle to count liquid particles inside it each frame.
struct ObstacleGeometry {
  std::shared_ptr<const MeshInsideTest> inside;  // the placed mesh at t = 0
  Vec3 bbox_min, bbox_max;                       // m, at t = 0
  PrescribedPath path = PrescribedPath::rest();

  // Whether x (m, in the body's position at t = 0) lies inside the mesh; the box test first
  // spares the mesh query for points far from the body.
  bool contains(const Vec3& x) const {
    const bool in_box = x.x >= bbox_min.x && x.x <= bbox_max.x && x.y >= bbox_min.y &&
                        x.y <= bbox_max.y && x.z >= bbox_min.z && x.z <= bbox_max.z;
    return in_box && inside->contains(x);
  }
};

// Obstacle k's closed mesh at its placement (throws SceneError naming it for a bad mesh).
TriangleMesh placedObstacleMesh(const SceneConfig& scene, std::size_t k);
// Samples obstacle k of the scene (throws SceneError naming it for a bad mesh); fills geometry
// if given.
SampledSurface obstacleSurface(const SceneConfig& scene, std::size_t k, ObstacleGeometry* geometry);
// Appends its boundary particles as body k + 1 (and a moving body if its path moves).
void addObstacle(const SceneConfig& scene, std::size_t k, const SampledSurface& surface,
                 SimulationState& state);
// Removes liquid inside obstacles (`bodies`, at t = 0) or within 3/4 spacing of their boundary
// particles; renumbers the ids 0..N-1. kept_ids, if given, gets the ids the kept particles had.
void removeLiquidAtObstacles(const SceneConfig& scene, const std::vector<ObstacleGeometry>& bodies,
                             const BoundaryParticles& boundary, LiquidParticles& liquid,
                             std::vector<std::uint32_t>* kept_ids = nullptr);
// Inflow lattice and bookkeeping of an open channel.
ChannelFlow makeChannel(const SceneConfig& scene, const LiquidParticles& liquid);

// The initial state: tank walls, liquid blocks, obstacles (sampled with CGAL), channel.
// Obstacle geometry for inside-counting goes to `geometry` when it is not null.
std::unique_ptr<SimulationState> buildInitialState(
    const SceneConfig& scene, std::vector<ObstacleGeometry>* geometry = nullptr);

}  // namespace wake
