// Ghost boundary pressure (sph/boundary_pressure.h) and the energy budget (sph/energy_budget.h)
// against exact answers: the lattice sum that defines kappa_b, Tait's internal energy in closed
// form, and the energy that the inviscid equations conserve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/simulation_state.h"
#include "runner/scene_builder.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "sph/akinci_boundary.h"
#include "sph/boundary_pressure.h"
#include "sph/energy_budget.h"
#include "sph/neighbour_update.h"
#include "sph/summation_density.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

// One thread: these runs take seconds each and CTest runs two tests at once on two cores, where
// two-thread runs wait at every barrier for a descheduled thread (measured: 7 min instead of
// 40 s). Results do not depend on the thread count
// (DamBreak.ResultsAreIdenticalForOneAndTwoThreads).
constexpr int kThreads = 1;

nlohmann::json restingTank(const std::string& boundary_pressure, double alpha) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  // The lattice start and the absolute pressure these boundary models were measured with.
  doc["time"]["relaxation_time"] = 0.0;
  doc["fluid"]["pressure_reference"] = "absolute";
  doc["fluid"]["boundary_pressure"] = boundary_pressure;
  doc["fluid"]["viscosity_alpha"] = alpha;
  doc["fluid"]["boundary_viscosity_alpha"] = alpha;
  return doc;
}

// The resting tank's liquid on the tank's own lattice at rest density (not compressed), with the
// given kernel, its neighbour lists built.
struct RestLattice {
  SceneConfig scene;
  std::unique_ptr<SimulationState> state;
};
RestLattice restLattice(const char* kernel) {
  nlohmann::json doc = restingTank("ghost", 0.0);
  doc["liquid_blocks"][0]["hydrostatic"] = false;
  doc["discretisation"]["kernel"] = kernel;
  RestLattice r{parseScene(doc, "<resting tank>"), nullptr};
  r.state = buildInitialState(r.scene);
  updateLiquidNeighbours(*r.state);
  updateBoundaryNeighbours(*r.state);
  return r;
}

// A liquid block of rest density on the tank's own lattice, filling the tank's floor: the ghost
// density of a floor particle sums the same lattice that kappa_b was made from, so it is rho0
// to round-off wherever the block covers the particle's whole support, with either kernel.
TEST(GhostBoundaryPressure, RestLatticeGivesRestDensityOnTheFloor) {
  for (const char* kernel : {"cubic_spline", "wendland_c2"}) {
    SCOPED_TRACE(kernel);
    const RestLattice lattice = restLattice(kernel);
    const SceneConfig& scene = lattice.scene;
    SimulationState& state = *lattice.state;
    computeBoundaryPressure(state);
    const BoundaryParticles& b = state.boundary;
    const double h = scene.sph.support_radius, rho0 = scene.sph.rest_density;
    int checked = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Vec3 x = b.position[k];
      const bool floor_face = x.z < 0.0 && x.z > -scene.sph.spacing;
      const bool inland = x.x > h && x.x < 0.6 - h && x.y > h && x.y < 0.6 - h;
      if (!floor_face || !inland) continue;
      EXPECT_NEAR(b.density[k], rho0, 1e-12 * rho0) << "slot " << k;
      EXPECT_NEAR(b.pressure[k], 0.0,
                  1e-9 * rho0 * scene.sph.speed_of_sound * scene.sph.speed_of_sound)
          << "slot " << k;
      ++checked;
    }
    EXPECT_GT(checked, 100);
    // Second-layer wall particles: no resting liquid reaches them, so no ghost pressure.
    for (std::size_t k = 0; k < b.size(); ++k)
      if (b.position[k].z < -scene.sph.spacing) {
        ASSERT_EQ(b.fill_scale[k], 0.0) << "slot " << k;
      }
  }
}

// A liquid particle whose support lies inside the start lattice (mass rho0 s^3, walls of volume
// s^3 continuing it) reads the kernel's lattice sum: 0.99997 rho0 with the cubic spline, and rho0
// with Wendland C2, whose excess (1.0338) the summation takes off (sph/summation_density.h).
// Without it Wendland would start 3.4 % compressed: a Tait pressure of 0.04 rho0 c^2 (34 kPa at
// c = 30 m/s, seven times the hydrostatic pressure at the floor of this 0.5 m tank).
TEST(ScenePreparation, StartLatticeSumsRestDensityWithEitherKernel) {
  for (const char* kernel : {"cubic_spline", "wendland_c2"}) {
    const RestLattice lattice = restLattice(kernel);
    const SceneConfig& scene = lattice.scene;
    const std::unique_ptr<SimulationState>& state = lattice.state;
    computeSummationDensity(*state);
    const LiquidParticles& f = state->liquid;
    const double h = scene.sph.support_radius, rho0 = scene.sph.rest_density;
    const bool wendland = scene.sph.kernel_shape == KernelShape::kWendlandC2;
    const double expected =
        wendland ? rho0 : rho0 * latticeDensitySum(state->kernel, scene.sph.spacing);
    if (!wendland) {
      EXPECT_NEAR(expected / rho0, 0.99997, 1e-5);
    }
    double top = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) top = std::max(top, f.position[i].z);
    int checked = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec3 x = f.position[i];
      const bool inside =
          x.x > h && x.x < 0.6 - h && x.y > h && x.y < 0.6 - h && x.z > h && x.z < top - h;
      if (!inside) continue;
      ASSERT_NEAR(f.density[i], expected, 1e-12 * rho0) << kernel << ", particle " << i;
      ++checked;
    }
    EXPECT_GT(checked, 1000) << kernel;
    EXPECT_EQ(scene.resolved["discretisation"]["kernel"], kernel);
  }
}

// kappa_b = rho0 / F_b in closed form. A floor particle (wall lattice continues the liquid's,
// h = 2 s) sees the first liquid layer at height s: 9 lattice points within h, at r = s, sqrt(2) s
// (4 of them) and sqrt(3) s (4), W = sigma (1/4, 2 (1 - 1/sqrt 2)^3, 2 (1 - sqrt 3/2)^3),
// sigma = 1 / (pi s^3): kappa = pi / (1/4 + 8 (1 - 1/sqrt 2)^3 + 8 (1 - sqrt 3/2)^3) = 6.6807.
// A particle on the floor's edge with a side wall reaches three points (r = sqrt 2 s, sqrt 3 s
// twice): F_b = 0.019 rho0 < kMinimumFill rho0, so it carries no ghost pressure.
TEST(GhostBoundaryPressure, FillScaleOfFaceAndEdgeParticlesInClosedForm) {
  const SceneConfig scene = parseScene(restingTank("ghost", 0.0), "<resting tank>");
  auto state = buildInitialState(scene);
  const BoundaryParticles& b = state->boundary;
  const double s = scene.sph.spacing, pi = std::acos(-1.0);
  const double a = 1.0 - 1.0 / std::sqrt(2.0), c = 1.0 - 0.5 * std::sqrt(3.0);
  const double face_exact = pi / (0.25 + 8.0 * a * a * a + 8.0 * c * c * c);
  int faces = 0, edges = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const Vec3 x = b.position[k];
    if (std::abs(x.z + 0.5 * s) > 1e-9 || x.y < 2 * s || x.y > 0.6 - 2 * s) continue;
    if (x.x > 2 * s && x.x < 0.6 - 2 * s) {
      EXPECT_NEAR(b.fill_scale[k], face_exact, 1e-12 * face_exact) << "slot " << k;
      ++faces;
    }
    if (std::abs(x.x + 0.5 * s) < 1e-9) {
      EXPECT_EQ(b.fill_scale[k], 0.0) << "slot " << k;
      ++edges;
    }
  }
  EXPECT_GT(faces, 100);
  EXPECT_GT(edges, 10);
}

// e(rho) = int p / rho^2: its derivative is p / rho^2 (central difference, second order).
TEST(EnergyBudget, TaitInternalEnergyIsThePressureIntegral) {
  SphParameters p;
  p.clamp_negative_pressure = false;
  for (const double gamma : {1.0, 3.0, 7.0}) {
    p.tait_exponent = gamma;
    const double B = p.rest_density * p.speed_of_sound * p.speed_of_sound / gamma;
    for (const double x : {0.97, 1.0, 1.004, 1.03}) {
      const double rho = x * p.rest_density, d = 1e-4 * p.rest_density;
      const double derivative =
          (taitInternalEnergy(rho + d, p, false) - taitInternalEnergy(rho - d, p, false)) / (2 * d);
      const double pressure = B * (std::pow(x, gamma) - 1.0);
      EXPECT_NEAR(derivative, pressure / (rho * rho), 1e-6 * B / (rho * rho)) << gamma << " " << x;
    }
    EXPECT_EQ(taitInternalEnergy(p.rest_density, p, false), 0.0);
    EXPECT_GT(taitInternalEnergy(0.98 * p.rest_density, p, false), 0.0);
    EXPECT_EQ(taitInternalEnergy(0.98 * p.rest_density, p, true), 0.0);
  }
}

double energyDrift(const std::string& boundary_pressure, double seconds) {
  nlohmann::json doc = restingTank(boundary_pressure, 0.0);
  doc["time"] = {{"mode", "fixed"}, {"dt", 2e-4}, {"end_time", seconds}};
  Simulation sim(parseScene(doc, "<resting tank>"), "wcsph", makeDefaultRegistry(), kThreads);
  sim.step();  // densities by summation from here on
  const double e0 = energyBudget(sim.state()).total();
  double drift = 0.0;
  while (sim.state().time < seconds) {
    sim.step();
    drift = std::max(drift, std::abs(energyBudget(sim.state()).total() - e0));
  }
  return drift;
}

// With alpha = 0 every pressure force of the ghost form (and of Akinci's Eq. 10 alone) derives
// from E: a resting tank keeps E to a hundredth of its internal energy (~0.9 J here) over half a
// second at a fixed small dt (measured: ghost 0.007 J, akinci 0.028 J). Pressure mirroring is not
// such a gradient: the same tank gains energy (measured: +116 J by 0.3 s, then it blows up). The
// defect the ghost option fixes.
TEST(EnergyBudget, InviscidRestingTankConservesEnergyUnlessPressureIsMirrored) {
  const double ghost = energyDrift("ghost", 0.5), mirrored = energyDrift("mirrored", 0.3);
  const double akinci = energyDrift("akinci", 0.5);
  std::printf("energy drift: ghost %.4g J, akinci %.4g J over 0.5 s, mirrored %.4g J over 0.3 s\n",
              ghost, akinci, mirrored);
  EXPECT_LT(ghost, 0.01);
  // Akinci's column settles (its bottom layer must compress to twice the hydrostatic
  // pressure), so it moves more and the integrator's error is larger: measured 0.028 J.
  EXPECT_LT(akinci, 0.05);
  EXPECT_GT(mirrored, 10.0);
}

// What the ghost term adds to Akinci's Eq. 10: the boundary's own pressure. Without it
// (`akinci`) the wall pushes with half the force a liquid neighbour at the same pressure would,
// so the bottom layer of a resting column compresses until its pressure is about twice the
// hydrostatic value; the ghost term gives the hydrostatic value. Mean over 1-2 s at the scene's
// alpha 0.02, as in HydrostaticTank; bottom layer by initial lattice position.
double bottomLayerPressureRatio(const std::string& boundary_pressure) {
  nlohmann::json doc = restingTank(boundary_pressure, 0.02);
  const SceneConfig scene = parseScene(doc, "<resting tank>");
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), kThreads);
  const LiquidParticles& f = sim.state().liquid;
  const double s = scene.sph.spacing;
  std::vector<bool> bottom(f.size());
  double count = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if ((bottom[f.id[i]] = f.position[i].z < s)) count += 1.0;
  const double area = 0.6 * 0.6;
  const double depth = (static_cast<double>(f.size()) - 0.5 * count) * s * s * s / area;
  double sum = 0.0;
  int samples = 0;
  while (sim.state().time < 2.0) {
    sim.step();
    if (sim.state().time < 1.0) continue;
    double p = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (bottom[f.id[i]]) p += f.pressure[i];
    sum += p / count;
    ++samples;
  }
  return sum / samples / (scene.sph.rest_density * -scene.sph.gravity.z * depth);
}

TEST(GhostBoundaryPressure, GivesTheHydrostaticBottomLayerWhereAkinciAloneDoublesIt) {
  const double ghost = bottomLayerPressureRatio("ghost");
  const double akinci = bottomLayerPressureRatio("akinci");
  std::printf("bottom layer p / (rho0 g depth): ghost %.3f, akinci %.3f\n", ghost, akinci);
  EXPECT_NEAR(ghost, 1.0, 0.05);
  EXPECT_GT(akinci, 1.5);
}

}  // namespace
}  // namespace wake
