// The "surface_tension" scene section and the wcsph_st variant: values reach the state, the
// stage sits between the SPH forces and integration, sigma = 0 leaves it out, bad values name
// their key.
#include <gtest/gtest.h>

#include <algorithm>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "surface/surface_tension_parameters.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

nlohmann::json smallScene() {
  return {{"name", "st"},
          {"discretisation", {{"support_radius", 0.1}}},
          {"tank", {{"min", {0.0, 0.0, 0.0}}, {"max", {0.5, 0.5, 0.5}}}},
          {"liquid_blocks", {{{"min", {0.0, 0.0, 0.0}}, {"max", {0.3, 0.3, 0.3}}}}}};
}

TEST(SurfaceTensionScene, SectionReachesTheStateAndThePipeline) {
  nlohmann::json doc = smallScene();
  doc["surface_tension"] = {
      {"sigma", 0.5}, {"threshold", 7.0}, {"curvature", "normalised"}, {"delta_scale", 1.0}};
  Simulation sim(parseScene(doc, "st"), "wcsph_st", makeDefaultRegistry(), 1);
  const SurfaceTensionParameters& p = sim.state().components.get<SurfaceTensionParameters>();
  EXPECT_EQ(p.sigma, 0.5);
  EXPECT_EQ(p.threshold, 7.0);
  EXPECT_EQ(p.curvature, SurfaceTensionParameters::Curvature::kNormalised);
  EXPECT_EQ(p.delta_scale, 1.0);
  const Pipeline& pipe = sim.pipeline();
  ASSERT_TRUE(pipe.has("surface tension"));
  const std::size_t st = pipe.indexOf("surface tension");
  EXPECT_EQ(pipe.stages()[st].column, TimingColumn::kSurfaceTension);
  EXPECT_LT(pipe.indexOf("pressure and viscosity forces"), st);
  EXPECT_GT(pipe.indexOf("integration"), st);
  for (int k = 0; k < 3; ++k) ASSERT_NO_THROW(sim.step());
}

TEST(SurfaceTensionScene, DefaultsAndZeroSigma) {
  const SceneConfig plain = parseScene(smallScene(), "st");
  ASSERT_NE(plain.parameters.find<SurfaceTensionParameters>(), nullptr);
  EXPECT_EQ(plain.parameters.find<SurfaceTensionParameters>()->sigma, 0.0728);
  EXPECT_EQ(plain.parameters.find<SurfaceTensionParameters>()->curvature,
            SurfaceTensionParameters::Curvature::kTangential);
  EXPECT_EQ(plain.resolved["surface_tension"]["sigma"], 0.0728);
  EXPECT_TRUE(
      Simulation(plain, "wcsph_st", makeDefaultRegistry(), 1).pipeline().has("surface tension"));
  EXPECT_FALSE(
      Simulation(plain, "wcsph", makeDefaultRegistry(), 1).pipeline().has("surface tension"));
  nlohmann::json doc = smallScene();
  doc["surface_tension"] = {{"sigma", 0.0}};
  EXPECT_FALSE(Simulation(parseScene(doc, "st"), "wcsph_st", makeDefaultRegistry(), 1)
                   .pipeline()
                   .has("surface tension"));
}

TEST(SurfaceTensionScene, BadValuesNameTheirKey) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"sigma", -1.0}, {"curvature", "mean"}, {"delta_scale", 0.0}, {"sigmaa", 1.0}}) {
    nlohmann::json doc = smallScene();
    doc["surface_tension"] = {{key, value}};
    try {
      parseScene(doc, "st");
      ADD_FAILURE() << key << " = " << value << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key(), "surface_tension." + key);
    }
  }
}

}  // namespace
}  // namespace wake
