// discretisation.start_jitter (runner/scene_builder.h jitterStart): the start lattice moved by at
// most the fraction of the spacing along each axis, uniformly (mean displacement near 0, mean
// |displacement| near a s / 2, the uniform distribution's), the same for the same seed and
// different for another; 0 leaves the lattice bit for bit; the key is recorded and its range
// enforced.
#include <gtest/gtest.h>

#include <cmath>

#include "runner/scene_builder.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "scene_paths.h"

namespace wake {
namespace {

std::vector<Vec3> startPositions(double jitter, std::uint64_t seed) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["discretisation"]["start_jitter"] = jitter;
  doc["seed"] = seed;
  return buildInitialState(parseScene(doc, "jitter.json"))->liquid.position;
}

TEST(StartJitter, MovesEachParticleUniformlyWithinTheFractionOfTheSpacing) {
  const SceneConfig scene = parseScene(test::sceneDocument("hydrostatic_quick"), "x.json");
  const double s = scene.sph.spacing, a = 0.1;
  const std::vector<Vec3> lattice = startPositions(0.0, 1);
  EXPECT_EQ(lattice, buildInitialState(scene)->liquid.position);  // 0: the lattice as it was
  const std::vector<Vec3> moved = startPositions(a, 1);
  ASSERT_EQ(moved.size(), lattice.size());
  double mean = 0.0, mean_abs = 0.0;
  for (std::size_t i = 0; i < moved.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = moved[i][c] - lattice[i][c];
      ASSERT_LE(std::abs(d), a * s * (1.0 + 1e-12)) << i;
      mean += d;
      mean_abs += std::abs(d);
    }
  const double n = 3.0 * static_cast<double>(moved.size());
  // n is about 20,000 draws: the standard error of the mean is a s / sqrt(3 n), 0.004 a s.
  EXPECT_NEAR(mean / n, 0.0, 0.02 * a * s);
  EXPECT_NEAR(mean_abs / n, 0.5 * a * s, 0.02 * a * s);
  EXPECT_EQ(moved, startPositions(a, 1));
  EXPECT_NE(moved, startPositions(a, 2));
}

TEST(StartJitter, IsRecordedAndRangeChecked) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  EXPECT_EQ(parseScene(doc, "x.json").resolved["discretisation"]["start_jitter"], 0.0);
  doc["discretisation"]["start_jitter"] = 0.3;
  try {
    parseScene(doc, "x.json");
    ADD_FAILURE() << "accepted start_jitter 0.3";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("discretisation.start_jitter"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wake
