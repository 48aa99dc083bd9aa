// A frozen filament gives bounded velocities over many steps (docs/method.md#superposition-eq-9).
// A small tank of still water (0.5 x 0.5 x 0.3 m, 4,800 liquid particles at 0.025 m) holds a
// horizontal vortex ring of radius 0.08 m (32 nodes, Gamma = 1e-2 m^2/s, delta = h / 2) that
// never moves. A pipeline of the WCSPH stages with one stage in
// between, removeInducedVelocity + addInducedVelocity of the ring over the whole liquid, runs
// 1,000 steps. kReplace keeps |v| below the SPH speed of the same tank without the ring plus
// twice the ring's largest induced speed; kAccumulate (Eq. 9 read as an increment) grows to many
// times that. A second test holds a ring the particles resolve and measures how much of its flow
// the liquid keeps (docs/method_choices.md, "Shedding mode" and "Pressure force on p - p_ref").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>

#include "../runner/scene_paths.h"
#include "core/simulation_state.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "synthesis/induced_velocity_superposition.h"
#include "variants/variant_registry.h"
#include "variants/wcsph_stages.h"
#include "vortex/biot_savart.h"

namespace wake {
namespace {

constexpr int kSteps = 1000;

SceneConfig smallTank() {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["time"]["relaxation_time"] = 0.0;  // the lattice start the measurements below used
  doc["fluid"]["pressure_reference"] = "absolute";
  doc["tank"]["max"] = {0.5, 0.5, 0.5};
  doc["liquid_blocks"][0]["max"] = {0.5, 0.5, 0.3};
  return parseScene(doc, test::scenePath("hydrostatic_quick"));
}

struct FrozenRing {
  FilamentSet ring;
  WakeParameters::Superposition mode = WakeParameters::Superposition::kReplace;
  SuperpositionWork work;
  double max_induced = 0.0;  // m/s, largest |u'| applied over the run
};

// A horizontal ring of `nodes` nodes around `centre` (m), radius `radius` (m), circulation
// `gamma` (m^2/s), core radius `core` (m).
struct RingShape {
  Vec3 centre{0.25, 0.25, 0.15};
  double radius = 0.08, gamma = 1e-2, core = 0.025;
  int nodes = 32;
};

std::shared_ptr<FrozenRing> makeRing(WakeParameters::Superposition mode, const RingShape& shape) {
  auto r = std::make_shared<FrozenRing>();
  std::vector<Vec3> nodes;
  for (int k = 0; k < shape.nodes; ++k) {
    const double a = 2.0 * std::numbers::pi * k / shape.nodes;
    nodes.push_back(shape.centre +
                    Vec3{shape.radius * std::cos(a), shape.radius * std::sin(a), 0.0});
  }
  r->ring.add(nodes, shape.gamma, shape.core);
  r->mode = mode;
  return r;
}

std::shared_ptr<FrozenRing> makeRing(WakeParameters::Superposition mode) {
  return makeRing(mode, RingShape{});
}

VariantRegistry registryWith(const std::shared_ptr<FrozenRing>& ring) {
  VariantRegistry registry = makeDefaultRegistry();
  registry.add(
      {"frozen_ring", "frozen ring", "WCSPH + the induced velocity of a fixed ring (test only)",
       [ring](SimulationState& state) {
         state.liquid.declare(kInducedVelocity);  // as every wake pipeline does
         Pipeline p;
         appendSphForceStages(p, state);
         p.append(
             {"frozen ring", TimingColumn::kTurbulentWakeSynthesis, [ring](SimulationState& s) {
                removeInducedVelocity(s.liquid, ring->mode);
                const InducedVelocityField field = [&](std::span<const Vec3> x, std::span<Vec3> u) {
                  inducedVelocity(ring->ring, x, u);
                };
                const SuperpositionResult r =
                    addInducedVelocity(s.liquid, s.domain, field, ring->work, 0.0);
                ring->max_induced = std::max(ring->max_induced, r.max_induced_speed);
              }});
         appendSphIntegrationStages(p, state);
         return p;
       }});
  return registry;
}

// Max |v| over all liquid, and over the liquid within 0.04 m of the ring's core circle (where
// |u'| is largest; the tank's own sloshing is largest at the walls and the surface).
struct Speeds {
  double all = 0.0, near_ring = 0.0;
};
Speeds maxLiquidSpeed(const SimulationState& s) {
  Speeds out;
  for (std::size_t i = 0; i < s.liquid.size(); ++i) {
    const Vec3& x = s.liquid.position[i];
    const double v = norm(s.liquid.velocity[i]);
    out.all = std::max(out.all, v);
    const double from_core = std::hypot(std::hypot(x.x - 0.25, x.y - 0.25) - 0.08, x.z - 0.15);
    if (from_core < 0.04) out.near_ring = std::max(out.near_ring, v);
  }
  return out;
}

// Mean vertical velocity (total, and the ring's u') of the liquid within 0.04 m of the ring's
// centre, where the ring's induced velocity is axial (Gamma / 2R = 0.0625 m/s at the centre) and
// the mean over some 20 particles averages the tank's particle noise out.
struct AxisFlow {
  double total = 0.0, induced = 0.0;  // m/s
};
AxisFlow axisFlow(const SimulationState& s) {
  AxisFlow out;
  const std::vector<Vec3>* induced = s.liquid.find(kInducedVelocity);  // none for plain WCSPH
  int count = 0;
  for (std::size_t i = 0; i < s.liquid.size(); ++i) {
    if (norm(s.liquid.position[i] - Vec3{0.25, 0.25, 0.15}) > 0.04) continue;
    out.total += s.liquid.velocity[i].z;
    out.induced += induced ? (*induced)[i].z : 0.0;
    ++count;
  }
  if (count > 0) out.total /= count, out.induced /= count;
  return out;
}

struct RunPeaks {
  AxisFlow axis;       // after the last step
  double all = 0.0;    // m/s, max |v| after any step
  double early = 0.0;  // m/s, max |v| near the ring over the first 50 steps
  double late = 0.0;   // m/s, max |v| near the ring over the second half
  int steps = 0;
};

// Runs up to kSteps steps; stops early once |v| passes `stop_above` or the run faults.
RunPeaks run(const std::string& variant, const VariantRegistry& registry, double stop_above) {
  Simulation sim(smallTank(), variant, registry, 1);
  RunPeaks peaks;
  try {
    while (peaks.steps < kSteps && peaks.all <= stop_above) {
      sim.step();
      const Speeds v = maxLiquidSpeed(sim.state());
      peaks.all = std::max(peaks.all, v.all);
      if (++peaks.steps > kSteps / 2) peaks.late = std::max(peaks.late, v.near_ring);
      if (peaks.steps <= 50) peaks.early = std::max(peaks.early, v.near_ring);
    }
    peaks.axis = axisFlow(sim.state());
  } catch (const std::exception& e) {
    std::printf("%s stopped at step %d: %s\n", variant.c_str(), peaks.steps, e.what());
  }
  return peaks;
}

TEST(FrozenFilament, ReplaceStaysBoundedAccumulateGrows) {
  const auto replace = makeRing(WakeParameters::Superposition::kReplace);
  const auto accumulate = makeRing(WakeParameters::Superposition::kAccumulate);
  const RunPeaks sph = run("wcsph", registryWith(replace), 1e9);
  ASSERT_EQ(sph.steps, kSteps);
  const RunPeaks replaced = run("frozen_ring", registryWith(replace), 1e9);
  ASSERT_EQ(replaced.steps, kSteps);
  const double u_max = replace->max_induced;
  // The accumulating run stops once it is clearly unbounded (20 x the replace run's peak).
  const RunPeaks accumulated = run("frozen_ring", registryWith(accumulate), 20.0 * replaced.all);
  std::printf(
      "max |v| over %d steps (near the ring: steps 1-50, 501-1000): without ring %.3e (%.3e, "
      "%.3e) m/s; ring's max |u'| %.3e m/s; kReplace %.3e (%.3e, %.3e) m/s; kAccumulate reached "
      "%.3e m/s after %d steps\n",
      kSteps, sph.all, sph.early, sph.late, u_max, replaced.all, replaced.early, replaced.late,
      accumulated.all, accumulated.steps);
  std::printf("after %d steps, mean v_z at the ring's centre: total %.4e, the ring's u' %.4e m/s\n",
              kSteps, replaced.axis.total, replaced.axis.induced);
  ASSERT_GT(u_max, 1e-2);  // the ring acts on the liquid
  EXPECT_LT(replaced.all, sph.all + 2.0 * u_max);
  EXPECT_LT(replaced.late, sph.late + 2.0 * u_max);
  // The ring's part is present, once, in the velocity near it. Later the SPH part opposes it:
  // the mean v_z at the ring's centre, printed above, falls from u' to about -0.3 u' within
  // 0.4 s (open; docs/method_choices.md, "Shedding mode"; this mean includes the tank's own
  // settling flow). Measured in a closed box without gravity at alpha 0, where the tank itself
  // stays still: the superposed ring and the same ring given once as initial velocity evolve alike
  // (R = 3.2 spacings, core 1 spacing: both lose the centre flow within 0.55 s; R = 8 spacings,
  // core 2: both keep 0.74 of it after 1,000 steps). The SPH treats u' as resolved flow, so a u'
  // below the resolution cannot outlive what the SPH does to resolved flow of that size; acting
  // with viscosity on v - u' only changed nothing measurable at alpha 0.02.
  EXPECT_GT(replaced.early, 0.5 * u_max);
  EXPECT_LT(replaced.early, sph.early + 2.0 * u_max);
  EXPECT_GT(accumulated.all, 10.0 * replaced.all);
}

// The share of a flow u the liquid carries: sum_i v_i . u_i / sum_i u_i . u_i over all liquid,
// u_i = u_of(i) (1: the velocity holds u in full; 0: none of it; the weight u^2 puts the measure
// where the ring acts). 0 when u is 0 everywhere.
template <typename FlowOf>
double shareOf(const LiquidParticles& f, FlowOf u_of) {
  double vu = 0.0, uu = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 u = u_of(i);
    vu += dot(f.velocity[i], u);
    uu += squaredNorm(u);
  }
  return uu > 0.0 ? vu / uu : 0.0;
}

// hydrostatic_quick's tank (0.6 x 0.6 m, 0.5 m deep, 11,520 particles at 0.025 m) with gravity g
// (m/s^2, downwards), the artificial viscosity on v - u' (the default) or on v, and the pressure
// force on the absolute pressure (the default) or on p - p_ref (fluid.pressure_reference
// "hydrostatic") with its level at `level` (m; NaN: the loader's default, which in this still
// tank is the block's top, 0.5 m).
struct TankSetting {
  double g = 9.81;
  bool viscosity_on_induced = false;
  bool hydrostatic_reference = false;
  double level = 0.5;
  const char* precision = "double";  // discretisation.precision
};

SceneConfig openTank(const TankSetting& t) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["time"]["relaxation_time"] = 0.0;  // the lattice start the measurements below used
  doc["fluid"]["gravity"] = {0.0, 0.0, -t.g};
  doc["fluid"]["viscosity_on_induced"] = t.viscosity_on_induced;
  doc["fluid"]["pressure_reference"] = t.hydrostatic_reference ? "hydrostatic" : "absolute";
  if (t.hydrostatic_reference && !std::isnan(t.level)) doc["fluid"]["still_surface_z"] = t.level;
  doc["discretisation"]["precision"] = t.precision;
  return parseScene(doc, test::scenePath("hydrostatic_quick"));
}

// R = 4.8 spacings, core 2 spacings, 48 nodes, Gamma = 0.05 m^2/s, in the middle of openTank.
RingShape resolvedRing() {
  RingShape shape;
  shape.centre = {0.3, 0.3, 0.25};
  shape.radius = 0.12;
  shape.gamma = 0.05;
  shape.core = 0.05;
  shape.nodes = 48;
  return shape;
}

double keptShareAfter(int steps, const TankSetting& tank) {
  const auto ring = makeRing(WakeParameters::Superposition::kReplace, resolvedRing());
  Simulation sim(openTank(tank), "frozen_ring", registryWith(ring), 2);
  for (int k = 0; k < steps; ++k) sim.step();
  const LiquidParticles& f = sim.state().liquid;
  return shareOf(f, [&](std::size_t i) { return f.field(kInducedVelocity)[i]; });
}

// u' survives the SPH step (docs/method.md#superposition-eq-9). A ring resolved by the particles
// (resolvedRing: |u'| up to 0.167 m/s) held in the middle of the tank for 1,000 steps (0.66 s).
// - Without gravity the liquid rests at zero pressure and keeps the ring's flow: measured 0.965
//   (axis flow 1.04 u'); with the viscosity on the whole velocity (fluid.viscosity_on_induced),
//   0.743, falling steadily.
// - Under gravity, with the absolute pressure, 0.374 after 300 steps (0.2 s), then negative. The
//   cause, measured (throwaway experiments, not in the repo): gravity 2 m/s^2 slows the
//   loss as 1 / sqrt(g), a speed of sound of 60 instead of 30 m/s does not change it, it is linear
//   in Gamma (0.005 and 0.05 alike), image rings about the floor, walls and surface do not change
//   it, and with gravity off a uniform 2,500 Pa (rho0 g at the ring's depth) added to the Tait
//   pressure in a closed box reproduces it. So it is the pressure level: the symmetric pressure
//   force pushes each particle with about -(2 p / rho) grad C (C the kernel sum of the particle
//   volumes), and a particle arrangement that u' shears is pulled back as by a shear modulus of
//   order p. Particle shifting (Lind et al. 2012 with Sun et al. 2017's anti-clustering term,
//   A = 0.01) did not change the loss; the pressure-difference form was unstable at the surface.
// - Under gravity with fluid.pressure_reference "hydrostatic" at the still surface (the pair sums
//   see p - p_ref, whose background is the dynamic pressure only): measured 0.854 after 1,000
//   steps. At the level the loader gives a scene with flow, one support radius (0.05 m) lower,
//   0.277: the 490 Pa left in the pair sums below it stiffen the arrangement again (the absolute
//   pressure has 2,450 Pa at the ring's depth), so a slow eddy needs the whole background out.
TEST(FrozenFilament, HeldRingKeepsItsFlowWithoutBackgroundPressure) {
  const double kept = keptShareAfter(kSteps, {.g = 0.0});
  const double damped = keptShareAfter(kSteps, {.g = 0.0, .viscosity_on_induced = true});
  const double referenced = keptShareAfter(kSteps, {.hydrostatic_reference = true});
  const double lower = keptShareAfter(kSteps, {.hydrostatic_reference = true, .level = 0.45});
  const double absolute = keptShareAfter(300, {});
  std::printf(
      "share of the ring's flow kept after %d steps: without gravity %.3f (viscosity on v: %.3f); "
      "under gravity with the hydrostatic reference at the surface %.3f, at the default level "
      "%.3f; under gravity with the absolute pressure %.3f after 300 steps\n",
      kSteps, kept, damped, referenced, lower, absolute);
  EXPECT_GE(kept, 0.8);
  EXPECT_LE(kept, 1.1);  // the SPH part does not add to u' either
  EXPECT_LT(damped, kept - 0.1);
  EXPECT_GE(referenced, 0.8);
  EXPECT_LE(referenced, 1.1);
  EXPECT_LT(lower, referenced - 0.2);     // the background left above the level matters
  EXPECT_LT(absolute, referenced - 0.2);  // the option changes what it claims to change
}

// The same ring given once, at t = 0, as the liquid's velocity, and left to plain WCSPH: the share
// sum_i v_i . u0_i / sum_i u0_i . u0_i, u0 the ring's field where particle i started (the ring
// moves 1-2 cm in the run). This is the solver's own behaviour, with no wake stage.
double resolvedShareAfter(int steps, const TankSetting& tank) {
  Simulation sim(openTank(tank), "wcsph", makeDefaultRegistry(), 2);
  const auto ring = makeRing(WakeParameters::Superposition::kReplace, resolvedRing());
  LiquidParticles& f = sim.state().liquid;
  std::vector<Vec3> u0(f.size());
  inducedVelocity(ring->ring, f.position, u0);
  std::vector<Vec3> u0_by_id(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.velocity[i] += u0[i];
    u0_by_id.at(f.id[i]) = u0[i];
  }
  for (int k = 0; k < steps; ++k) sim.step();
  return shareOf(f, [&](std::size_t i) { return u0_by_id.at(f.id[i]); });
}

// Without gravity the resolved ring's flow decays under the artificial viscosity alone (measured
// 0.802 after 600 steps, 0.4 s: alpha = 0.02 acts as nu = alpha h c / 10 = 3e-3 m^2/s, sqrt(nu t)
// = 0.7 spacings of core growth); under gravity with the absolute pressure it is gone by 0.27 s
// and reverses (0.327 at 300 steps, -0.315 at 600), the held ring's loss: the background-pressure
// rigidity stops slow resolved eddies too. With the hydrostatic reference: 0.711 after 600 steps.
// The same with the pair loops in float (discretisation.precision): a slow eddy is where float's
// round-off in the pressure sum, against gravity's 9.81 m/s^2, could show; measured 0.712 against
// the double run's 0.711, held within 0.02 of it.
TEST(FrozenFilament, ResolvedRingAsInitialFlowDecaysOnlyByViscosityWithoutBackgroundPressure) {
  const double without_gravity = resolvedShareAfter(600, {.g = 0.0});
  const double referenced = resolvedShareAfter(600, {.hydrostatic_reference = true});
  const double in_float =
      resolvedShareAfter(600, {.hydrostatic_reference = true, .precision = "float"});
  const double absolute = resolvedShareAfter(300, {});
  std::printf(
      "share of a resolved ring's initial flow: 600 steps without gravity %.3f, under gravity "
      "with the hydrostatic reference %.3f (float pair loops %.3f); 300 steps under gravity with "
      "the absolute pressure %.3f\n",
      without_gravity, referenced, in_float, absolute);
  EXPECT_NEAR(in_float, referenced, 0.02);
  EXPECT_GE(without_gravity, 0.7);
  EXPECT_LE(without_gravity, 1.0);
  EXPECT_GE(referenced, 0.65);
  EXPECT_LE(referenced, 1.0);
  EXPECT_LT(absolute, referenced - 0.2);
}

}  // namespace
}  // namespace wake
