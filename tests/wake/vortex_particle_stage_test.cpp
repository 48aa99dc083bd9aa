// The vortex particle variant (Shao et al. 2013, reconstructed) on the static cylinder channel:
// one emission event checked against a brute-force oracle (every separation point's nearest
// liquid particle found by a loop over all liquid; the count of distinct ones, and the total
// vortex strength sum_p omega_p V_p = sum_s Gamma_s l_s e_s of
// docs/method.md#vortex-particle-method as assumed in synthesis/vortex_particle_stages.h), and the
// emission clock over a run (elements only on the first step at or after each k / f).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "../runner/scene_paths.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/filament_emission.h"
#include "synthesis/vortex_particle_stages.h"
#include "synthesis/wake_parameters.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"
#include "vortex/separation_detection.h"
#include "vortex/vortex_particle_method.h"

namespace wake {
namespace {

SceneConfig cylinder(double frequency) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  doc["wake"] = {{"critical_reynolds", 500.0}, {"emission_frequency", frequency}};
  return parseScene(doc, test::scenePath("cylinder_static_quick"));
}

TEST(VortexParticleStage, OneEventMatchesBruteForce) {
  Simulation sim(cylinder(5.0), "vortex_particle", makeDefaultRegistry(), 1);
  for (int k = 0; k < 30; ++k) sim.step();
  SimulationState& s = sim.state();
  s.liquid_grid.build(s.liquid.position);
  SeparationResult sep;
  detectSeparation(s, wakeState(s).parameters.critical_reynolds, sep);
  ASSERT_GT(sep.points.size(), 10u);

  // Oracle: nearest liquid by brute force, slabs per body, strength per point.
  const Vec3 e =
      wakeState(s).parameters.flow_velocity / norm(wakeState(s).parameters.flow_velocity);
  const double slab = wakeState(s).parameters.slabWidth();
  std::map<std::uint16_t, std::set<long>> slabs;
  for (const std::uint32_t b : sep.points)
    slabs[s.boundary.body[b]].insert(
        static_cast<long>(std::floor(dot(e, s.boundary.position[b]) / slab)));
  std::set<std::uint32_t> nearest;
  Vec3 strength{};
  for (const std::uint32_t b : sep.points) {
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t j = 0;
    for (std::uint32_t i = 0; i < s.liquid.size(); ++i) {
      const double d2 = squaredNorm(s.liquid.position[i] - s.boundary.position[b]);
      if (d2 < best) best = d2, j = i;
    }
    ASSERT_LT(std::sqrt(best), s.kernel.supportRadius());  // wetted points have liquid within h
    nearest.insert(j);
    const Vec3 u = sep.mean_relative_velocity[b];
    const Vec3 axis = cross(s.boundary.normal[b], u);
    const double gamma = squaredNorm(u) / (2.0 * wakeState(s).parameters.emission_frequency);
    const double d =
        2.0 * wakeState(s).parameters.section_half_width;  // l_s = (2 d0)^2 / (slab n_slabs)
    const double length = d * d / (slab * static_cast<double>(slabs[s.boundary.body[b]].size()));
    strength += axis / norm(axis) * (gamma * length);
  }

  const std::size_t before = wakeState(s).vortex_particles.size();
  NeighbourLists scratch;
  const std::size_t added = shedVortexParticles(s, sep, scratch);
  EXPECT_EQ(added, nearest.size());
  EXPECT_EQ(wakeState(s).vortex_particles.size(), before + added);
  Vec3 shed{};
  for (std::size_t p = before; p < wakeState(s).vortex_particles.size(); ++p) {
    shed += wakeState(s).vortex_particles.omega[p] * wakeState(s).vortex_particles.volume[p];
    EXPECT_EQ(wakeState(s).vortex_particles.birth_time[p], s.time);
  }
  EXPECT_LT(norm(shed - strength), 1e-12 * norm(strength)) << "total vortex strength, m^3/s";
}

TEST(VortexParticleStage, EmitsOnlyAtEvents) {
  constexpr double kFrequency = 10.0;
  Simulation sim(cylinder(kFrequency), "vortex_particle", makeDefaultRegistry(), 1);
  SimulationState& s = sim.state();
  double events = 0.0;
  int emitting = 0;
  for (int step = 0; step < 250; ++step) {
    const double t0 = s.time;
    const std::size_t before = wakeState(s).vortex_particles.size();
    sim.step();
    const double due = std::floor(t0 * kFrequency + 1e-9);
    const bool event = due > events;
    events = std::max(events, due);
    const WakeDiagnostics& d = wakeState(s).diagnostics;
    EXPECT_EQ(event, d.elements_emitted > 0) << "step " << step << " at t = " << t0;
    emitting += d.elements_emitted > 0;
    // Between events the particle count can only fall (removal outside Cv or the liquid).
    if (!event) {
      EXPECT_LE(wakeState(s).vortex_particles.size(), before);
    }
    EXPECT_EQ(d.vortex_particles, wakeState(s).vortex_particles.size());
    for (const Vec3& x : wakeState(s).vortex_particles.position)
      EXPECT_TRUE(wakeState(s).region.contains(x));
  }
  EXPECT_EQ(emitting, static_cast<int>(events)) << "one emitting step per event";
  EXPECT_GE(emitting, 10);
}

// Vortex particles stay out of the floor and the cylinder (solid_constraint.h): 250 steps of
// the low-Re cylinder at f = 10, every particle checked after every step. The cylinder: radius
// 0.5 m about x = 5, y = 4, samples 0.125 m apart, so a particle put back onto a sample's tangent
// plane lies at most ~4 mm inside the true circle; particles below its bottom cap's samples
// (z < 0.1 m) sit in the cap's contact with the floor, where the floor clamp has the last word.
TEST(VortexParticleStage, ParticlesStayOutOfSolids) {
  Simulation sim(cylinder(10.0), "vortex_particle", makeDefaultRegistry(), 1);
  const SimulationState& s = sim.state();
  double lowest = 1e9, closest = 1e9;
  std::size_t seen = 0;
  for (int step = 0; step < 250; ++step) {
    sim.step();
    for (const Vec3& p : wakeState(s).vortex_particles.position) {
      lowest = std::min(lowest, p.z);
      if (p.z > 0.1) closest = std::min(closest, std::hypot(p.x - 5.0, p.y - 4.0));
    }
    seen = std::max(seen, wakeState(s).vortex_particles.size());
  }
  std::printf("up to %zu particles; lowest z = %.4f m, closest to the axis %.4f m\n", seen, lowest,
              closest);
  ASSERT_GT(seen, 100u);
  EXPECT_GE(lowest, 0.0);
  EXPECT_GE(closest, 0.5 - 0.005);
}

// The full method's scene keys: recorded with their defaults (the nominal mu / rho0 for the
// strength exchange's nu), and a bad choice names its key.
TEST(VortexParticleStage, FullMethodKeysAreReadAndRecorded) {
  nlohmann::json doc = test::sceneDocument("cylinder_static_quick");
  const SceneConfig plain = parseScene(doc, "c.json");
  EXPECT_EQ(plain.resolved["wake"]["vortex_particle_method"], "baseline");
  EXPECT_DOUBLE_EQ(plain.resolved["wake"]["vortex_viscosity"].get<double>(),
                   plain.sph.dynamic_viscosity / plain.sph.rest_density);
  doc["wake"]["vortex_particle_method"] = "full";
  doc["wake"]["vortex_viscosity"] = 0.002;
  const SceneConfig full = parseScene(doc, "c.json");
  EXPECT_EQ(full.section<WakeParameters>().vortex_particle_method,
            WakeParameters::VortexParticleMethod::kFull);
  EXPECT_EQ(full.section<WakeParameters>().vortex_viscosity, 0.002);
  doc["wake"]["vortex_particle_method"] = "fully";
  try {
    parseScene(doc, "c.json");
    ADD_FAILURE() << "accepted vortex_particle_method \"fully\"";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("wake.vortex_particle_method"), std::string::npos)
        << e.what();
  }
}

// kFull moves each particle by dt times what the other particles induce on it, on top of the
// baseline's SPH velocity (vortex/vortex_particle_method.h): the advection stage run on the same
// state with either method, the difference in position compared with blobVelocityAndGradient of
// the particles before the step.
TEST(VortexParticleStage, FullMethodAddsTheParticlesMutualInduction) {
  Simulation sim(cylinder(10.0), "vortex_particle", makeDefaultRegistry(), 1);
  for (int k = 0; k < 120; ++k) sim.step();
  SimulationState& s = sim.state();
  ASSERT_GT(wakeState(s).vortex_particles.size(), 20u);
  const VortexParticles before = wakeState(s).vortex_particles;
  const WakeStages stages = makeVortexParticleStages();
  wakeState(s).parameters.vortex_particle_method = WakeParameters::VortexParticleMethod::kBaseline;
  stages.advection.run(s);
  const VortexParticles baseline = wakeState(s).vortex_particles;
  wakeState(s).vortex_particles = before;
  wakeState(s).parameters.vortex_particle_method = WakeParameters::VortexParticleMethod::kFull;
  stages.advection.run(s);
  const VortexParticles full = wakeState(s).vortex_particles;
  ASSERT_EQ(baseline.size(), before.size()) << "a particle left: pick another step";
  ASSERT_EQ(full.size(), before.size());
  std::vector<Vec3> own(before.size());
  std::vector<Mat3> gradient(before.size());
  blobVelocityAndGradient(before, before.position, wakeState(s).parameters.core_radius, own,
                          gradient);
  double worst = 0.0, largest = 0.0, omega_change = 0.0;
  for (std::size_t p = 0; p < before.size(); ++p) {
    worst = std::max(worst, norm(full.position[p] - baseline.position[p] - own[p] * s.dt));
    largest = std::max(largest, norm(own[p] * s.dt));
    omega_change = std::max(omega_change, norm(full.omega[p] - baseline.omega[p]));
  }
  std::printf(
      "%zu particles: mutual induction moves them up to %.3g m in the step (error %.2g m); "
      "omega differs by up to %.3g 1/s\n",
      before.size(), largest, worst, omega_change);
  EXPECT_GT(largest, 1e-7);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(omega_change, 0.0);  // stretched by the total field, strength exchanged
}

}  // namespace
}  // namespace wake
