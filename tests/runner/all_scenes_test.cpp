// Every shipped scene builds and runs a few steps with every registered variant (CI sizes and
// paper sizes alike), and reports its particle counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "runner/scene_config.h"
#include "runner/simulation.h"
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

TEST_P(EveryScene, RunsThreeStepsWithEveryVariant) {
  const SceneConfig scene = loadSceneFile(GetParam());
  for (const std::string& variant : makeDefaultRegistry().names()) {
    Simulation sim(scene, variant, makeDefaultRegistry(), 2);
    std::printf("%s / %s: %zu liquid + %zu boundary particles\n", scene.name.c_str(),
                variant.c_str(), sim.state().fluid.size(), sim.state().boundary.size());
    for (int k = 0; k < 3; ++k) ASSERT_NO_THROW(sim.step()) << variant << " step " << k;
    EXPECT_EQ(sim.liquidInsideObstacles(), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryScene, ::testing::ValuesIn(sceneFiles()),
                         [](const auto& param_info) {
                           return std::filesystem::path(param_info.param).stem().string();
                         });

}  // namespace
}  // namespace wake
