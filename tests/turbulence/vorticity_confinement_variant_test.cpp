// The "vorticity_confinement" scene section and variant: the value reaches the state and is
// recorded, the stage sits between the SPH forces and integration in the wake synthesis column,
// epsilon = 0 is plain WCSPH bit for bit, a bad value names its key, and the stage does what it
// claims: a swirling block keeps more of its swirl than under plain WCSPH.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "swirl_scene.h"
#include "turbulence/vorticity_confinement_parameters.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

TEST(VorticityConfinementScene, SectionReachesTheStateAndThePipeline) {
  nlohmann::json doc = smallScene();
  doc["vorticity_confinement"] = {{"epsilon", 0.25}};
  const SceneConfig scene = parseScene(doc, "vc");
  EXPECT_EQ(scene.resolved["vorticity_confinement"]["epsilon"], 0.25);
  Simulation sim(scene, "vorticity_confinement", makeDefaultRegistry(), 1);
  EXPECT_EQ(sim.state().components.get<VorticityConfinementParameters>().epsilon, 0.25);
  const Pipeline& pipe = sim.pipeline();
  ASSERT_TRUE(pipe.has("vorticity confinement"));
  const std::size_t vc = pipe.indexOf("vorticity confinement");
  EXPECT_EQ(pipe.stages()[vc].column, TimingColumn::kTurbulentWakeSynthesis);
  EXPECT_LT(pipe.indexOf("pressure and viscosity forces"), vc);
  EXPECT_GT(pipe.indexOf("integration"), vc);
  // The default is recorded even when the section is absent.
  const SceneConfig plain = parseScene(smallScene(), "vc");
  EXPECT_EQ(plain.resolved["vorticity_confinement"]["epsilon"],
            VorticityConfinementParameters{}.epsilon);
}

TEST(VorticityConfinementScene, ZeroEpsilonIsPlainWcsph) {
  nlohmann::json doc = smallScene();
  doc["vorticity_confinement"] = {{"epsilon", 0.0}};
  Simulation a(parseScene(doc, "vc"), "vorticity_confinement", makeDefaultRegistry(), 1);
  EXPECT_FALSE(a.pipeline().has("vorticity confinement"));
  expectPlainWcsph(doc, "vorticity_confinement", 20);
}

TEST(VorticityConfinementScene, BadEpsilonNamesItsKey) {
  for (const double bad : {-0.1, 11.0}) {
    nlohmann::json doc = smallScene();
    doc["vorticity_confinement"] = {{"epsilon", bad}};
    try {
      parseScene(doc, "vc.json");
      ADD_FAILURE() << "accepted epsilon " << bad;
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("vorticity_confinement.epsilon"), std::string::npos) << what;
      EXPECT_NE(what.find("vc.json"), std::string::npos) << what;
    }
  }
  nlohmann::json doc = smallScene();
  doc["vorticity_confinement"] = {{"epsylon", 0.1}};
  EXPECT_THROW(parseScene(doc, "vc.json"), SceneError);
}

// A Lamb-Oseen swirl about the block's vertical axis (Gamma 0.2 m^2/s, sigma 0.1 m) decays
// under the artificial viscosity and the walls' friction; confinement pushes along the swirl
// where |omega| falls off, so more of L_z is left after 300 steps (0.12 s): measured 1.0184 of
// the start against 0.9844 for wcsph.
TEST(VorticityConfinementScene, SwirlKeepsMoreAngularMomentum) {
  const double plain = swirlKept(smallScene(), "wcsph", 300);
  const double confined = swirlKept(smallScene(), "vorticity_confinement", 300);
  std::printf("L_z kept after 0.12 s: wcsph %.4f, vorticity_confinement %.4f\n", plain, confined);
  EXPECT_GT(confined, plain + 0.02);
}

}  // namespace
}  // namespace wake
