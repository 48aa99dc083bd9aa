// The artificial viscosity acts on the SPH part of the velocity, v - u'
// (sph/pressure_viscosity_forces.cpp), unless fluid.viscosity_on_induced: on a moving resting
// tank, the accelerations with velocity v + w and u' = w equal those with velocity v and no u'
// (to round-off), and with viscosity_on_induced they equal those with velocity v + w and no u'.
// w is a shear, so the viscosity does act on it: the two modes differ.
#include <gtest/gtest.h>

#include <cmath>

#include "core/induced_velocity.h"
#include "core/simulation_state.h"
#include "runner/scene_builder.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "sph/akinci_boundary.h"
#include "sph/boundary_pressure.h"
#include "sph/neighbour_update.h"
#include "sph/pressure_viscosity_forces.h"
#include "sph/summation_density.h"

namespace wake {
namespace {

// What the liquid of the tank moves with: v alone; v + w, all of it resolved; v + w with u' = w.
enum class Motion { kResolved, kBothResolved, kWInduced };

std::vector<Vec3> accelerations(bool on_induced, Motion motion) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["fluid"]["viscosity_alpha"] = 0.5;
  doc["fluid"]["viscosity_on_induced"] = on_induced;
  auto state = buildInitialState(parseScene(doc, "<tank>"));
  LiquidParticles& f = state->liquid;
  std::vector<Vec3>& induced = f.declare(kInducedVelocity);  // the test plays the wake stage
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 v{0.25 * f.position[i].z, 0.0, 0.0};
    const Vec3 w{0.0, 2.0 * f.position[i].x, 0.0};  // a shear the viscosity acts on
    f.velocity[i] = motion == Motion::kResolved ? v : v + w;
    induced[i] = motion == Motion::kWInduced ? w : Vec3{};
  }
  updateLiquidNeighbours(*state);
  updateBoundaryNeighbours(*state);
  computeSummationDensity(*state);
  computeBoundaryPressure(*state);
  computePressureViscosityForces(*state);
  return f.acceleration;
}

double maxDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, norm(a[i] - b[i]));
  return d;
}

TEST(InducedViscosity, ActsOnTheSphPartUnlessAskedOtherwise) {
  const std::vector<Vec3> sph_only = accelerations(false, Motion::kResolved);
  const std::vector<Vec3> split = accelerations(false, Motion::kWInduced);
  const std::vector<Vec3> whole = accelerations(false, Motion::kBothResolved);
  const std::vector<Vec3> damped = accelerations(true, Motion::kWInduced);  // u' damped as SPH flow
  ASSERT_EQ(split.size(), sph_only.size());
  const double scale = maxDifference(whole, sph_only);  // what the viscosity does to w
  EXPECT_GT(scale, 1e-3);
  EXPECT_LT(maxDifference(split, sph_only), 1e-12 * (1.0 + scale));
  EXPECT_LT(maxDifference(damped, whole), 1e-12 * (1.0 + scale));
}

}  // namespace
}  // namespace wake
