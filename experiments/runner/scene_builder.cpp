#include "runner/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "mesh/cylinder_mesh.h"
#include "mesh/mesh_sampler.h"
#include "scene/scene_error.h"
#include "sph/akinci_boundary.h"
#include "sph/boundary_pressure.h"
#include "sph/tait_equation_of_state.h"

namespace wake {

std::vector<double> wallAxisCoordinates(double lo, double hi, double spacing, int outside_lo,
                                        int outside_hi) {
  const int steps = std::max(1, static_cast<int>(std::lround((hi - lo) / spacing)));
  const double d = (hi - lo) / steps;
  std::vector<double> c;
  for (int k = -outside_lo; k < steps + outside_hi; ++k) c.push_back(lo + (k + 0.5) * d);
  return c;
}

void sampleTankWalls(const Tank& tank, double spacing, BoundaryParticles& boundary) {
  // Wall particles sit half a spacing behind each inner face and continue the liquid's lattice
  // into the wall: the first liquid layer is then one spacing from the first wall layer, which
  // gives rest density there (at half a spacing it would be ~40 % too dense).
  const int layers = tank.wall_layers;
  const double lattice_volume = tank.akinci_volumes ? 0.0 : spacing * spacing * spacing;
  auto axis = [&](int a) {
    const int lo = tank.open[2 * a] ? 0 : layers, hi = tank.open[2 * a + 1] ? 0 : layers;
    return wallAxisCoordinates(tank.min[a], tank.max[a], spacing, lo, hi);
  };
  const std::vector<double> xs = axis(0), ys = axis(1), zs = axis(2);
  // -1 / +1 when index i on axis a lies in its low / high wall, 0 inside the tank.
  auto side = [&](int a, std::size_t i, std::size_t n) -> int {
    const auto l = static_cast<std::size_t>(layers);
    if (!tank.open[2 * a] && i < l) return -1;
    if (!tank.open[2 * a + 1] && i >= n - l) return +1;
    return 0;
  };
  for (std::size_t k = 0; k < zs.size(); ++k) {
    const int sz = side(2, k, zs.size());
    for (std::size_t j = 0; j < ys.size(); ++j) {
      const int sy = side(1, j, ys.size());
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const int sx = side(0, i, xs.size());
        if (sx == 0 && sy == 0 && sz == 0) continue;  // inside the tank
        // The normal points from the wall into the tank; corners average their faces.
        Vec3 n{-static_cast<double>(sx), -static_cast<double>(sy), -static_cast<double>(sz)};
        boundary.add({xs[i], ys[j], zs[k]}, n / norm(n), 0, lattice_volume);
      }
    }
  }
}

void fillLiquidBlock(const LiquidBlock& block, const SphParameters& sph, LiquidParticles& liquid) {
  const double s = sph.spacing;
  const double mass = sph.rest_density * s * s * s;
  auto count = [&](int a) {
    return std::max(0, static_cast<int>(std::floor((block.max[a] - block.min[a]) / s + 1e-9)));
  };
  const int nx = count(0), ny = count(1), nz = count(2);
  // Layer heights and densities. A hydrostatic block starts compressed as Tait's equation
  // demands under its own weight, rho(d) = rho0 (1 + rho0 g d / B)^(1/gamma) at depth d, so the
  // column does not first fall and then ring acoustically for seconds.
  std::vector<double> z(nz), rho(nz, sph.rest_density);
  const double top = block.min.z + nz * s;
  const double stiffness = taitStiffness(sph);
  const double g = -sph.gravity.z;
  double zk = top;  // walk down from the surface, each layer's thickness s rho0 / rho
  for (int k = nz - 1; k >= 0; --k) {
    if (block.hydrostatic) {
      const double depth = top - (zk - 0.5 * s);
      rho[k] = sph.rest_density *
               std::pow(1.0 + sph.rest_density * g * depth / stiffness, 1.0 / sph.tait_exponent);
    }
    const double thickness = s * sph.rest_density / rho[k];
    z[k] = zk - 0.5 * thickness;
    zk -= thickness;
  }
  if (block.hydrostatic) {  // keep the bottom layer half a spacing above the block's floor
    const double shift = block.min.z + 0.5 * s - z[0];
    for (double& zz : z) zz += shift;
  }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 x{block.min.x + (i + 0.5) * s, block.min.y + (j + 0.5) * s, z[k]};
        liquid.add(x, block.velocity, mass, rho[k], static_cast<std::uint32_t>(liquid.size()));
      }
}

void jitterStart(double fraction, double spacing, std::uint64_t seed, LiquidParticles& liquid) {
  if (!(fraction > 0.0)) return;
  // A stream of its own (the obstacles' sampling takes seed + 7919 (k + 1)), drawn in particle
  // order: the same seed gives the same start for any thread count.
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double amplitude = fraction * spacing;
  for (Vec3& x : liquid.position) {
    x.x += amplitude * unit(rng);
    x.y += amplitude * unit(rng);
    x.z += amplitude * unit(rng);
  }
}

TriangleMesh placedObstacleMesh(const SceneConfig& scene, std::size_t k) {
  const ObstacleConfig& o = scene.obstacles[k];
  TriangleMesh mesh;
  try {
    mesh = o.shape == "cylinder" ? makeCylinderMesh(o.radius, o.height, o.segments)
                                 : readTriangleMesh(o.mesh_file);
  } catch (const std::exception& e) {
    throw SceneError(scene.file, "obstacles[" + std::to_string(k) + "]", e.what());
  }
  MeshPlacement placement = o.placement;
  if (o.shape == "cylinder") placement.centre_base = false;  // its base centre is its origin
  applyPlacement(placement, mesh);
  return mesh;
}

namespace {

// "[x0, x1] x [y0, y1] x [z0, z1]" for messages.
std::string boxText(const Vec3& lo, const Vec3& hi) {
  std::ostringstream out;
  for (int a = 0; a < 3; ++a) out << (a ? " x [" : "[") << lo[a] << ", " << hi[a] << "]";
  return out.str();
}

// The placed mesh must lie in the tank (walls included; it may stand out of the top by one tank
// height) and its samples must fit in memory: checked before sampling, which allocates
// area / s^2 points (a vertex at 1e300 or scale 1e4 asked for more than any machine has).
void requireObstacleFits(const SceneConfig& scene, std::size_t k, const TriangleMesh& mesh) {
  const ObstacleConfig& o = scene.obstacles[k];
  const std::string key =
      "obstacles[" + std::to_string(k) + "]." + (o.shape == "cylinder" ? "height" : "scale");
  Vec3 lo = scene.domain.min, hi = scene.domain.max;
  hi.z += scene.tank.max.z - scene.tank.min.z;
  for (const Vec3& v : mesh.vertices)
    for (int a = 0; a < 3; ++a)
      if (!(v[a] >= lo[a] && v[a] <= hi[a])) {
        std::ostringstream msg;
        msg << "the placed obstacle reaches (" << v.x << ", " << v.y << ", " << v.z
            << ") m, outside the tank " << boxText(lo, hi)
            << " (its walls included, up to one tank height above the top)";
        throw SceneError(scene.file, key, msg.str());
      }
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) area += triangleArea(mesh, t);
  requireParticleMemory(scene.file, "obstacles[" + std::to_string(k) + "].spacing",
                        area / (o.spacing * o.spacing), "the obstacle's surface samples");
}

}  // namespace

SampledSurface obstacleSurface(const SceneConfig& scene, std::size_t k,
                               ObstacleGeometry* geometry) {
  const ObstacleConfig& o = scene.obstacles[k];
  const TriangleMesh mesh = placedObstacleMesh(scene, k);
  requireObstacleFits(scene, k, mesh);
  // Each obstacle gets its own stream of the scene's seed, so adding one leaves others as they
  // were.
  SampledSurface surface =
      sampleMesh(mesh, o.spacing, scene.flow_velocity, scene.seed + 7919 * (k + 1));
  if (geometry) {
    geometry->inside = std::make_shared<MeshInsideTest>(mesh);
    geometry->bbox_min = surface.bbox_min;
    geometry->bbox_max = surface.bbox_max;
    geometry->path = o.path;
  }
  return surface;
}

void addObstacle(const SceneConfig& scene, std::size_t k, const SampledSurface& surface,
                 SimulationState& state) {
  const auto body = static_cast<std::uint16_t>(k + 1);
  BoundaryParticles& b = state.boundary;
  const std::size_t first = b.size();
  for (std::size_t i = 0; i < surface.positions.size(); ++i)
    b.add(surface.positions[i], surface.normals[i], body);
  for (std::size_t i = 0; i < surface.positions.size(); ++i)
    b.characteristic_length[first + i] = surface.characteristic_length[i];
  const ObstacleConfig& o = scene.obstacles[k];
  if (o.path.moves())
    state.moving_bodies.push_back(
        {body, first, surface.positions.size(), surface.positions, o.path});
}

void removeLiquidAtObstacles(const SceneConfig& scene, const std::vector<ObstacleGeometry>& bodies,
                             const BoundaryParticles& boundary, LiquidParticles& liquid,
                             std::vector<std::uint32_t>* kept_ids) {
  std::vector<Vec3> obstacle_points;
  for (std::size_t b = 0; b < boundary.size(); ++b)
    if (boundary.body[b] != 0) obstacle_points.push_back(boundary.position[b]);
  if (kept_ids) *kept_ids = liquid.id;
  if (obstacle_points.empty()) return;
  // Closer than 3/4 spacing to an obstacle's surface, or inside it: the first liquid layer then
  // sits about one spacing from the surface, as at the tank walls.
  const double clearance = 0.75 * scene.sph.spacing;
  NeighbourSearch grid(scene.domain.min, scene.domain.max, clearance);
  grid.build(obstacle_points);
  NeighbourLists near;
  grid.query(liquid.position, near);
  std::vector<std::uint8_t> remove(liquid.size(), 0);
  for (std::size_t i = 0; i < liquid.size(); ++i) remove[i] = near.of(i).empty() ? 0 : 1;
  for (const ObstacleGeometry& g : bodies)
    for (std::size_t i = 0; i < liquid.size(); ++i)
      if (!remove[i] && g.contains(liquid.position[i])) remove[i] = 1;
  liquid.removeIf(remove);
  if (kept_ids) *kept_ids = liquid.id;
  // Ids stay 0..N-1 in lattice order, so frames of different scenes line up.
  for (std::size_t i = 0; i < liquid.size(); ++i) liquid.id[i] = static_cast<std::uint32_t>(i);
}

ChannelFlow makeChannel(const SceneConfig& scene, const LiquidParticles& liquid) {
  const ChannelConfig& cc = *scene.channel;
  const double s = scene.sph.spacing;
  ChannelFlow c;
  c.speed = cc.speed;
  c.inflow_x = scene.tank.min.x;
  c.buffer_length = cc.buffer_length;
  c.outflow_x = cc.outflow_x;
  c.newest_layer_x = c.inflow_x + 0.5 * s;
  c.next_id = static_cast<std::uint32_t>(liquid.size());
  // One layer of a hydrostatic block across the inflow section gives the injected lattice.
  LiquidParticles layer;
  LiquidBlock section{{scene.tank.min.x, scene.tank.min.y, scene.tank.min.z},
                      {scene.tank.min.x + s, scene.tank.max.y, scene.tank.min.z + cc.depth},
                      {cc.speed, 0.0, 0.0},
                      true};
  fillLiquidBlock(section, scene.sph, layer);
  for (std::size_t i = 0; i < layer.size(); ++i) {
    if (i == 0 || layer.position[i].z != layer.position[i - 1].z) {
      if (std::find(c.layer_z.begin(), c.layer_z.end(), layer.position[i].z) == c.layer_z.end()) {
        c.layer_z.push_back(layer.position[i].z);
        c.layer_density.push_back(layer.density[i]);
      }
    }
    if (layer.position[i].z == layer.position[0].z) c.layer_y.push_back(layer.position[i].y);
  }
  return c;
}

void setBoundaryFillScales(const SceneConfig& scene, const std::vector<ObstacleGeometry>& bodies,
                           SimulationState& state) {
  const Domain interior = state.tank_interior;
  // The liquid's region: inside the tank (strictly: a lattice point on a face is wall), outside
  // every obstacle where it stands at t = 0.
  const auto in_liquid = [&](const Vec3& q) {
    for (int a = 0; a < 3; ++a)
      if (!(q[a] > interior.min[a] && q[a] < interior.max[a])) return false;
    for (const ObstacleGeometry& g : bodies)
      if (g.contains(q)) return false;
    return true;
  };
  // Tank walls continue the liquid's lattice (sampleTankWalls): its own lattice is the rest
  // state there. An obstacle's surface cuts the lattice anywhere: two interleaved lattices (a
  // body-centred one) average out where it cuts.
  const double s = scene.sph.spacing;
  const Vec3 wall_shifts[] = {{0.0, 0.0, 0.0}};
  const Vec3 obstacle_shifts[] = {{0.0, 0.0, 0.0}, {0.5 * s, 0.5 * s, 0.5 * s}};
  computeBoundaryFillScales(state, in_liquid, scene.tank.min, wall_shifts, obstacle_shifts);
}

namespace {

// The state with its neighbour grids; a grid too large for the kernel radius is bad input.
std::unique_ptr<SimulationState> emptyState(const SceneConfig& scene) {
  // The grid covers walls and liquid domain with one kernel radius to spare on every side.
  const double margin = scene.tank.wall_layers * scene.sph.spacing + scene.sph.support_radius;
  const Vec3 pad{margin, margin, margin};
  Domain grid_box{scene.domain.min - pad, scene.domain.max + pad};
  try {
    return std::make_unique<SimulationState>(scene.sph, scene.time_step, scene.domain, grid_box);
  } catch (const std::invalid_argument& e) {
    throw SceneError(scene.file, "discretisation.support_radius",
                     std::string(e.what()) + " (the grid's cells are h wide over the tank " +
                         boxText(grid_box.min, grid_box.max) + ")");
  }
}

// Each block must give liquid: one thinner than a spacing, or all inside an obstacle, would run
// an empty block silently. `first` holds each block's first id (ids are still in fill order).
void requireLiquidInEveryBlock(const SceneConfig& scene, const std::vector<std::uint32_t>& first,
                               const std::vector<std::uint32_t>& ids, bool after_obstacles) {
  std::vector<std::size_t> count(first.size(), 0);
  for (const std::uint32_t id : ids) {
    const auto b = std::upper_bound(first.begin(), first.end(), id) - first.begin() - 1;
    ++count[static_cast<std::size_t>(b)];
  }
  for (std::size_t b = 0; b < count.size(); ++b) {
    if (count[b] > 0) continue;
    const LiquidBlock& block = scene.liquid_blocks[b];
    std::ostringstream msg;
    msg << "the block " << boxText(block.min, block.max) << " gives no liquid particles: "
        << (after_obstacles ? "every one lies inside an obstacle or within 3/4 spacing of it"
                            : "it is thinner than one spacing")
        << " (spacing " << scene.sph.spacing
        << " m; allowed: at least one lattice point per block, outside the obstacles)";
    throw SceneError(scene.file, "liquid_blocks[" + std::to_string(b) + "]", msg.str());
  }
}

}  // namespace

std::unique_ptr<SimulationState> buildInitialState(const SceneConfig& scene,
                                                   std::vector<ObstacleGeometry>* geometry) {
  auto state = emptyState(scene);
  std::vector<ObstacleGeometry> local_geometry;
  if (!geometry) geometry = &local_geometry;
  state->fault_limits = scene.fault_limits;
  // The parameters of the variants' own stages (their declared sections), read when a pipeline
  // is built.
  state->components.assignFrom(scene.parameters);
  state->resort_interval = scene.resort_interval;
  sampleTankWalls(scene.tank, scene.sph.spacing, state->boundary);
  for (int a = 0; a < 3; ++a) {
    constexpr double kOpen = std::numeric_limits<double>::infinity();
    state->tank_interior.min[a] = scene.tank.open[2 * a] ? -kOpen : scene.tank.min[a];
    state->tank_interior.max[a] = scene.tank.open[2 * a + 1] ? kOpen : scene.tank.max[a];
  }
  std::vector<std::uint32_t> first_ids;
  for (const LiquidBlock& b : scene.liquid_blocks) {
    first_ids.push_back(static_cast<std::uint32_t>(state->liquid.size()));
    fillLiquidBlock(b, scene.sph, state->liquid);
  }
  requireLiquidInEveryBlock(scene, first_ids, state->liquid.id, false);
  jitterStart(scene.start_jitter, scene.sph.spacing, scene.seed, state->liquid);
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    addObstacle(scene, k, obstacleSurface(scene, k, &geometry->emplace_back()), *state);
  std::vector<std::uint32_t> kept_ids;
  removeLiquidAtObstacles(scene, *geometry, state->boundary, state->liquid, &kept_ids);
  requireLiquidInEveryBlock(scene, first_ids, kept_ids, true);
  // What each section derives from the sampled scene, on every run whatever its variant.
  for (const SceneSection& section : scene.sections)
    if (section.prepare) section.prepare(*state);
  if (scene.channel) state->channel = makeChannel(scene, state->liquid);
  // Static boundaries get their grid and Akinci volumes once, here, so frame 0 already has them.
  state->boundary_grid.build(state->boundary.position);
  computeBoundaryVolumes(*state);
  if (scene.sph.boundary_pressure == BoundaryPressure::kGhost)
    setBoundaryFillScales(scene, *geometry, *state);
  state->boundary_moved = false;
  return state;
}

}  // namespace wake
