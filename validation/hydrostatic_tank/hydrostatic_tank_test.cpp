// The hydrostatic tank settles to p = rho0 g depth (exact answer) within 5 %, per particle layer
// and averaged over the second half of the run, in every layer below the top two. The depth of a
// layer is that of the liquid resting on it, (mass above) / (rho0 A): statics in its plainest
// form (the pressure carries the weight above), and independent of where the jittering top
// particles happen to be. Run with both kernels (discretisation.kernel).
// Wendland C2 (h = 2 s) leaves the layers' pressures alternating about the exact answer, most at
// the floor and fading upwards (measured: 0.938 1.070 0.965 1.052 0.979 1.041 ... 1.004 1.024
// in layers 0-13): the symmetric pressure gradient reaches only the layers l +- 1 within h, so an
// odd-even pattern carries no net force; with the spline it stays within the 5 %. Wendland's
// bounds: each layer within 10 %, and the mean of each two adjacent layers within 2.5 % (measured
// at most 1.4 %); the spline's: each layer within 5 % (measured 0.969-1.010). Two more runs have
// the pressure force on p - p_ref (fluid.pressure_reference "hydrostatic"); they guard against
// harm (a wrong sign or level of the body force shifts every layer), while what the reference
// changes, the background pressure's rigidity, is shown by tests/wake/frozen_filament_test.cpp:
// - with the level at the still surface (0.5 m) the pressure itself must still carry the weight,
//   to the spline's 5 % (measured 0.963-1.007: the ghosts' clamp of p_b - p_ref at 0 keeps only
//   the positive half of the walls' fluctuation);
// - with the loader's default level one support radius lower (0.45 m) every layer's pressure
//   exceeds rho0 g depth by about the same amount: measured 22-65 Pa, mean 53 Pa (1.3 % at the
//   floor, 7.6 % in the top asserted layer). The pair sums cannot follow p_ref's kink at the
//   level: across it their sum of the kinked p_ref differs from its exact gradient, the
//   difference pushes down on the layers there, and the pressure below carries it as a uniform
//   offset (about rho0 g h / 10), which exerts no force. So the bounds: the layers' mean excess
//   below rho0 g h / 4, and each layer's excess within 49 Pa of that mean (1 % of rho0 g times
//   the liquid's 0.5 m).
// One more runs the spline with the pair loops in float (discretisation.precision "float"), to
// the spline's 5 % per layer: float's round-off must not move the statics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <string>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

struct TankCase {
  const char* name;
  const char* kernel;
  const char* pressure_reference;
  double level = -1.0;               // m, fluid.still_surface_z; < 0: the loader's default
  const char* precision = "double";  // discretisation.precision
};

class HydrostaticTank : public testing::TestWithParam<TankCase> {};

TEST_P(HydrostaticTank, SettlesToHydrostaticPressurePerLayer) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["discretisation"]["kernel"] = GetParam().kernel;
  doc["fluid"]["pressure_reference"] = GetParam().pressure_reference;
  doc["discretisation"]["precision"] = GetParam().precision;
  if (GetParam().level >= 0.0) doc["fluid"]["still_surface_z"] = GetParam().level;
  const SceneConfig scene = parseScene(doc, test::scenePath("hydrostatic_quick"));
  const double s = scene.sph.spacing, rho0 = scene.sph.rest_density, g = -scene.sph.gravity.z;
  const LiquidBlock block = scene.liquid_blocks.at(0);
  const double area = (block.max.x - block.min.x) * (block.max.y - block.min.y);
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  const LiquidParticles& f = sim.state().liquid;

  // Layer of each particle by id, from the initial lattice.
  std::vector<int> layer_of_id(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    layer_of_id[f.id[i]] = static_cast<int>(std::lround((f.position[i].z - block.min.z) / s - 0.5));
  const int layers = *std::max_element(layer_of_id.begin(), layer_of_id.end()) + 1;
  std::vector<double> count(layers, 0.0), mass(layers, 0.0), depth(layers, 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    count[layer_of_id[f.id[i]]] += 1.0;
    mass[layer_of_id[f.id[i]]] += f.mass[i];
  }
  double above = 0.0;  // kg in the layers above, plus half of this one
  for (int l = layers - 1; l >= 0; --l) {
    depth[l] = (above + 0.5 * mass[l]) / (rho0 * area);
    above += mass[l];
  }

  std::vector<double> ratio_sum(layers, 0.0);
  int samples = 0;
  const double end = scene.end_time;
  while (sim.state().time < end) {
    sim.step();
    if (sim.state().time < 0.5 * end || sim.state().step % 10 != 0) continue;
    std::vector<double> p(layers, 0.0);
    for (std::size_t i = 0; i < f.size(); ++i) p[layer_of_id[f.id[i]]] += f.pressure[i];
    for (int l = 0; l < layers; ++l) ratio_sum[l] += (p[l] / count[l]) / (rho0 * g * depth[l]);
    ++samples;
  }
  ASSERT_GT(samples, 10);
  const bool wendland = scene.sph.kernel_shape == KernelShape::kWendlandC2;
  // With the level below the top, the excess p - rho0 g depth (Pa) is bounded as a uniform offset.
  const bool below = scene.sph.pressure_reference == PressureReference::kHydrostatic &&
                     scene.sph.still_surface_z < block.max.z;
  double mean_excess = 0.0;
  for (int l = 0; l < layers - 2; ++l)
    mean_excess += (ratio_sum[l] / samples - 1.0) * rho0 * g * depth[l] / (layers - 2);
  if (below) {
    std::printf("%s: mean excess over rho0 g depth %.1f Pa\n", GetParam().name, mean_excess);
    EXPECT_LT(std::abs(mean_excess), 0.25 * rho0 * g * scene.sph.support_radius);
  }
  for (int l = 0; l < layers - 2; ++l) {
    const double ratio = ratio_sum[l] / samples;
    RecordProperty("layer_" + std::to_string(l), std::to_string(ratio));
    std::printf("%s, layer %2d: p / (rho0 g depth) = %.4f\n", GetParam().name, l, ratio);
    if (below) {
      const double excess = (ratio - 1.0) * rho0 * g * depth[l];
      EXPECT_NEAR(excess, mean_excess, 0.01 * rho0 * g * (block.max.z - block.min.z))
          << "layer " << l << " (0 = bottom) of " << layers;
      continue;
    }
    EXPECT_NEAR(ratio, 1.0, wendland ? 0.10 : 0.05)
        << "layer " << l << " (0 = bottom) of " << layers;
    if (wendland && l + 1 < layers - 2) {
      const double pair = 0.5 * (ratio + ratio_sum[l + 1] / samples);
      EXPECT_NEAR(pair, 1.0, 0.025) << "layers " << l << ", " << l + 1;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kernels, HydrostaticTank,
    testing::Values(
        TankCase{"cubic_spline", "cubic_spline", "absolute"},
        TankCase{"wendland_c2", "wendland_c2", "absolute"},
        TankCase{"cubic_spline_hydrostatic_reference", "cubic_spline", "hydrostatic", 0.5},
        // One support radius (0.05 m) below the still surface: the level of a scene with flow.
        TankCase{"cubic_spline_hydrostatic_reference_below", "cubic_spline", "hydrostatic", 0.45},
        TankCase{"cubic_spline_float", "cubic_spline", "absolute", -1.0, "float"}),
    [](const testing::TestParamInfo<TankCase>& c) { return std::string(c.param.name); });

}  // namespace
}  // namespace wake
