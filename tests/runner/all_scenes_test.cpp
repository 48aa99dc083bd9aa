// Every shipped scene builds and runs a few steps with every registered variant (CI sizes and
// paper sizes alike), reports its particle counts, and its flow stays the scene's (below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

std::vector<std::string> sceneFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(WAKE_SCENE_DIR))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class EveryScene : public ::testing::TestWithParam<std::string> {};

// After three steps, every variant's flow is still the same scene's: the largest density ratio
// stays below 1.10 (measured: 1.0947 at the start of the paper-size channel and towed scenes,
// whose first steps at dt of about 4.4 ms compress the liquid against the obstacles; <= 1.044 at
// the quick sizes; <= 1.005 in the tanks), and the largest speed is wcsph's within 1 % + 1 mm/s
// (the wake and turbulence stages add little in three steps: measured at most 0.46 %, vorticity
// confinement on the towed paper cylinder, and 0.3 mm/s, surface tension on the dam breaks).
// The still-water scenes settle for 1 s before t = 0 (hundreds of steps, a minute per variant on
// hydrostatic_large): here 0.02 s of it, so that each variant runs through the settling; the
// settling itself is measured in StartRelaxation.* and StillWater.*.
TEST_P(EveryScene, RunsThreeStepsWithEveryVariant) {
  SceneConfig scene = loadSceneFile(GetParam());
  scene.relaxation_time = std::min(scene.relaxation_time, 0.02);
  double wcsph_speed = -1.0;
  for (const std::string& variant : makeDefaultRegistry().names()) {
    Simulation sim(scene, variant, makeDefaultRegistry(), 2);
    std::printf("%s / %s: %zu liquid + %zu boundary particles\n", scene.name.c_str(),
                variant.c_str(), sim.state().liquid.size(), sim.state().boundary.size());
    for (int k = 0; k < 3; ++k) ASSERT_NO_THROW(sim.step()) << variant << " step " << k;
    EXPECT_EQ(sim.liquidInsideObstacles(), 0u);
    const StepStatistics& st = sim.state().stats;
    std::printf("  after 3 steps: max speed %.4f m/s, max rho/rho0 %.5f\n", st.max_speed,
                st.max_density_ratio);
    EXPECT_LT(st.max_density_ratio, 1.10) << variant;
    if (variant == "wcsph") wcsph_speed = st.max_speed;
    ASSERT_GE(wcsph_speed, 0.0) << "the registry lists wcsph first";
    EXPECT_NEAR(st.max_speed, wcsph_speed, 0.01 * wcsph_speed + 1e-3) << variant;
  }
}

// discretisation.precision "float" with every variant, on the towed quick cylinder (a moving
// obstacle: the boundary velocities enter the float friction term): three steps each, no fault,
// and the largest speed within 1e-4 (relative) and density ratio within 1e-5 of the same variant
// in double (measured: at most 8e-6 of 0.250 m/s, and < 1e-6), which catches a float
// path that computes something else or leaves a term out.
TEST(EveryVariant, RunsInFloatLikeInDouble) {
  nlohmann::json doc = test::sceneDocument("cylinder_moving_quick");
  const SceneConfig dbl = parseScene(doc, test::scenePath("cylinder_moving_quick"));
  doc["discretisation"]["precision"] = "float";
  const SceneConfig flt = parseScene(doc, test::scenePath("cylinder_moving_quick"));
  for (const std::string& variant : makeDefaultRegistry().names()) {
    Simulation a(dbl, variant, makeDefaultRegistry(), 1);
    Simulation b(flt, variant, makeDefaultRegistry(), 1);
    for (int k = 0; k < 3; ++k) {
      ASSERT_NO_THROW(a.step()) << variant << " step " << k;
      ASSERT_NO_THROW(b.step()) << variant << " step " << k;
    }
    const StepStatistics &da = a.state().stats, &fb = b.state().stats;
    std::printf("%s: max speed %.6f / %.6f m/s, max rho/rho0 %.6f / %.6f (double / float)\n",
                variant.c_str(), da.max_speed, fb.max_speed, da.max_density_ratio,
                fb.max_density_ratio);
    EXPECT_NEAR(fb.max_speed, da.max_speed, 1e-4 * da.max_speed) << variant;
    EXPECT_NEAR(fb.max_density_ratio, da.max_density_ratio, 1e-5) << variant;
    EXPECT_EQ(b.liquidInsideObstacles(), 0u) << variant;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryScene, ::testing::ValuesIn(sceneFiles()),
                         [](const auto& param_info) {
                           return std::filesystem::path(param_info.param).stem().string();
                         });

}  // namespace
}  // namespace wake
