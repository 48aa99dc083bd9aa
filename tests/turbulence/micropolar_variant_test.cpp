// The "micropolar" scene section and variant: the values reach the state and are recorded, the
// two stages sit where the model needs them (coupling with the forces before the time step, the
// micro-rotation update after it, both in the wake synthesis column), coupling_viscosity = 0 is
// plain WCSPH bit for bit, a bad value names its key, the micro-rotation follows its particles
// through the re-sort, and the model does what it claims on the swirling block.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "swirl_scene.h"
#include "turbulence/micropolar.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

TEST(MicropolarScene, SectionReachesTheStateAndThePipeline) {
  nlohmann::json doc = smallScene();
  doc["micropolar"] = {
      {"coupling_viscosity", 0.3}, {"inverse_microinertia", 2.0}, {"spin_viscosity", 0.02}};
  const SceneConfig scene = parseScene(doc, "mp");
  EXPECT_EQ(scene.resolved["micropolar"]["coupling_viscosity"], 0.3);
  EXPECT_EQ(scene.resolved["micropolar"]["inverse_microinertia"], 2.0);
  EXPECT_EQ(scene.resolved["micropolar"]["spin_viscosity"], 0.02);
  Simulation sim(scene, "micropolar", makeDefaultRegistry(), 1);
  EXPECT_EQ(sim.state().components.get<MicropolarParameters>().coupling_viscosity, 0.3);
  EXPECT_EQ(sim.state().components.get<MicropolarParameters>().inverse_microinertia, 2.0);
  EXPECT_EQ(sim.state().components.get<MicropolarParameters>().spin_viscosity, 0.02);
  const Pipeline& pipe = sim.pipeline();
  ASSERT_TRUE(pipe.has("micropolar coupling"));
  ASSERT_TRUE(pipe.has("micro-rotation update"));
  const std::size_t coupling = pipe.indexOf("micropolar coupling");
  const std::size_t update = pipe.indexOf("micro-rotation update");
  EXPECT_EQ(pipe.stages()[coupling].column, TimingColumn::kTurbulentWakeSynthesis);
  EXPECT_EQ(pipe.stages()[update].column, TimingColumn::kTurbulentWakeSynthesis);
  EXPECT_LT(pipe.indexOf("pressure and viscosity forces"), coupling);
  EXPECT_LT(coupling, pipe.indexOf("time step"));
  EXPECT_LT(pipe.indexOf("time step"), update);
  EXPECT_LT(update, pipe.indexOf("integration"));
  // The defaults are recorded even when the section is absent.
  const SceneConfig plain = parseScene(smallScene(), "mp");
  const MicropolarParameters defaults;
  EXPECT_EQ(plain.resolved["micropolar"]["coupling_viscosity"], defaults.coupling_viscosity);
  EXPECT_EQ(plain.resolved["micropolar"]["inverse_microinertia"], defaults.inverse_microinertia);
  EXPECT_EQ(plain.resolved["micropolar"]["spin_viscosity"], defaults.spin_viscosity);
}

TEST(MicropolarScene, ZeroCouplingIsPlainWcsph) {
  nlohmann::json doc = smallScene();
  doc["micropolar"] = {{"coupling_viscosity", 0.0}};
  Simulation a(parseScene(doc, "mp"), "micropolar", makeDefaultRegistry(), 1);
  EXPECT_FALSE(a.pipeline().has("micropolar coupling"));
  EXPECT_FALSE(a.pipeline().has("micro-rotation update"));
  expectPlainWcsph(doc, "micropolar", 20);
}

TEST(MicropolarScene, BadValuesNameTheirKey) {
  const std::pair<const char*, double> cases[] = {{"coupling_viscosity", -0.1},
                                                  {"coupling_viscosity", 11.0},
                                                  {"inverse_microinertia", -1.0},
                                                  {"spin_viscosity", -0.5}};
  for (const auto& [key, bad] : cases) {
    nlohmann::json doc = smallScene();
    doc["micropolar"] = {{key, bad}};
    try {
      parseScene(doc, "mp.json");
      ADD_FAILURE() << "accepted " << key << " = " << bad;
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("micropolar.") + key), std::string::npos) << what;
      EXPECT_NE(what.find("mp.json"), std::string::npos) << what;
    }
  }
  nlohmann::json doc = smallScene();
  doc["micropolar"] = {{"inertia_inverse", 0.5}};
  EXPECT_THROW(parseScene(doc, "mp.json"), SceneError);
}

// The re-sort (every resort_interval steps) permutes every per-particle field: a particle's
// micro-rotation must stay with its id. Give each particle omega_z = its id, no coupling to the
// flow (inverse micro-inertia 0) and no diffusion, and read it back by id after the re-sort.
TEST(MicropolarScene, MicroRotationFollowsItsParticleThroughTheResort) {
  nlohmann::json doc = smallScene();
  doc["micropolar"] = {{"inverse_microinertia", 0.0}, {"spin_viscosity", 0.0}};
  doc["discretisation"]["resort_interval"] = 5;
  Simulation sim(parseScene(doc, "mp"), "micropolar", makeDefaultRegistry(), 1);
  LiquidParticles& f = sim.state().liquid;
  for (std::size_t i = 0; i < f.size(); ++i) f.field(kMicroRotation)[i] = {0.0, 0.0, 1.0 * f.id[i]};
  for (int k = 0; k < 12; ++k) sim.step();
  std::size_t moved = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(f.field(kMicroRotation)[i].z, 1.0 * f.id[i]) << i;
    moved += f.id[i] != i;
  }
  EXPECT_GT(moved, 0u);  // the re-sort did change the order
}

// The swirl of swirl_scene.h under the defaults: the micro-rotation spins up from the swirl's
// vorticity and gives it back through nu_t curl(omega), so less of L_z is lost in 300 steps
// (0.12 s): measured 0.9910 of the start kept against 0.9844 for wcsph, a loss of 0.90 % against
// 1.56 % (0.58 of it). Compared at 300 steps because that is where the comparison is stable:
// between 300 and 450 steps the swirl climbs the walls (0.64 of L_z left at 450) and what is left
// at 600 depends on tiny perturbations (a 2.8e-5 change of the particle mass, tried
// and reverted, moved it from 0.6351 / 0.5573 to 0.5713 / 0.5918, micropolar / wcsph, reversing
// the order), while at 300 steps that change moved the fourth digit only and a 5e-5 change of the
// speed of sound none. Bound: micropolar's loss below 0.75 of wcsph's.
TEST(MicropolarScene, SwirlKeepsMoreAngularMomentum) {
  const double plain = swirlKept(smallScene(), "wcsph", 300);
  const double micropolar = swirlKept(smallScene(), "micropolar", 300);
  std::printf("L_z kept after 0.12 s: wcsph %.4f, micropolar %.4f\n", plain, micropolar);
  EXPECT_LT(1.0 - micropolar, 0.75 * (1.0 - plain));
  EXPECT_GT(micropolar, 0.98);  // the swirl is still the swirl, not a wall collision
}

}  // namespace
}  // namespace wake
