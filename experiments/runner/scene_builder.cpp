#include "runner/scene_builder.h"

#include <algorithm>
#include <cmath>

#include "sph/akinci_boundary.h"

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
  const std::vector<double> xs = wallAxisCoordinates(tank.min.x, tank.max.x, spacing, layers, layers);
  const std::vector<double> ys = wallAxisCoordinates(tank.min.y, tank.max.y, spacing, layers, layers);
  const std::vector<double> zs =
      wallAxisCoordinates(tank.min.z, tank.max.z, spacing, layers, tank.open_top ? 0 : layers);
  // -1 / +1 when the index lies in the low / high wall on that axis, 0 inside the tank.
  auto side = [&](std::size_t i, std::size_t n, bool has_hi) -> int {
    const auto l = static_cast<std::size_t>(layers);
    if (i < l) return -1;
    if (has_hi && i >= n - l) return +1;
    return 0;
  };
  for (std::size_t k = 0; k < zs.size(); ++k) {
    const int sz = side(k, zs.size(), !tank.open_top);
    for (std::size_t j = 0; j < ys.size(); ++j) {
      const int sy = side(j, ys.size(), true);
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const int sx = side(i, xs.size(), true);
        if (sx == 0 && sy == 0 && sz == 0) continue;  // inside the tank
        // The normal points from the wall into the tank; corners average their faces.
        Vec3 n{-static_cast<double>(sx), -static_cast<double>(sy), -static_cast<double>(sz)};
        boundary.add({xs[i], ys[j], zs[k]}, n / norm(n), 0, lattice_volume);
      }
    }
  }
}

void fillLiquidBlock(const LiquidBlock& block, const SphParameters& sph, FluidParticles& fluid) {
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
  const double stiffness = sph.rest_density * sph.speed_of_sound * sph.speed_of_sound / sph.tait_exponent;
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
        fluid.add(x, block.velocity, mass, rho[k], static_cast<std::uint32_t>(fluid.size()));
      }
}

std::unique_ptr<SimulationState> buildInitialState(const SceneConfig& scene) {
  // The grid covers walls and liquid domain with one kernel radius to spare on every side.
  const double margin = scene.tank.wall_layers * scene.sph.spacing + scene.sph.support_radius;
  const Vec3 pad{margin, margin, margin};
  Domain grid_box{scene.domain.min - pad, scene.domain.max + pad};
  auto state = std::make_unique<SimulationState>(scene.sph, scene.time_step, scene.domain, grid_box);
  state->fault_limits = scene.fault_limits;
  state->resort_interval = scene.resort_interval;
  sampleTankWalls(scene.tank, scene.sph.spacing, state->boundary);
  for (const LiquidBlock& b : scene.liquid_blocks) fillLiquidBlock(b, scene.sph, state->fluid);
  // Static boundaries get their grid and Akinci volumes once, here, so frame 0 already has them.
  state->boundary_grid.build(state->boundary.position);
  computeBoundaryVolumes(*state);
  state->boundary_moved = false;
  return state;
}

}  // namespace wake
