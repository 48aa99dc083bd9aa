// The output file holds metadata, one row per step, frames at the interval, and the static
// boundary; a fixed time step beyond the CFL bound stops the run with the last good frame kept.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "runner/hdf5_output.h"
#include "runner/run_loop.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

std::string readStringAttribute(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = o.openAttribute(name);
  std::string v;
  a.read(a.getStrType(), v);
  return v;
}

hsize_t rowsOf(const H5::H5File& f, const std::string& path) {
  hsize_t dims[2] = {0, 0};
  f.openDataSet(path).getSpace().getSimpleExtentDims(dims);
  return dims[0];
}

TEST(Hdf5Output, WritesMetadataStepsFramesAndBoundary) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "wake_output_test.h5").string();
  SceneConfig scene = loadSceneFile(test::scenePath("dam_break_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  {
    Hdf5Output out(path, sim, "test");
    RunLimits limits;
    limits.steps = 25;
    limits.output_interval = 10 * 6e-4;  // a frame every ~10 steps
    const RunResult r = runSimulation(sim, out, limits, nullptr);
    EXPECT_EQ(r.status, RunStatus::kCompleted);
    EXPECT_EQ(r.steps, 25);
  }
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::Group root = f.openGroup("/");
  EXPECT_EQ(readStringAttribute(root, "variant"), "wcsph");
  EXPECT_EQ(readStringAttribute(root, "status"), "completed");
  EXPECT_FALSE(readStringAttribute(root, "code_version").empty());
  const std::string json = readStringAttribute(f.openGroup("/parameters"), "scene_json");
  EXPECT_EQ(nlohmann::json::parse(json)["discretisation"]["spacing"], 0.025);
  EXPECT_EQ(rowsOf(f, "/steps/step"), 25u);
  EXPECT_EQ(rowsOf(f, "/steps/sph_solver_ms"), 25u);
  EXPECT_EQ(rowsOf(f, "/steps/stage_ms"), 25u);
  EXPECT_EQ(rowsOf(f, "/boundary/positions"), sim.state().boundary.size());
  EXPECT_EQ(rowsOf(f, "/frames/000000/positions"), sim.state().liquid.size());
  const hsize_t frames = f.openGroup("/frames").getNumObjs();
  EXPECT_GE(frames, 3u);  // frame 0, the interval frames and the final one
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(path).replace_extension(".xmf")));
}

TEST(Hdf5Output, FixedStepBeyondTheCflBoundStopsWithTheLastGoodFrame) {
  const std::string path = (std::filesystem::temp_directory_path() / "wake_fault_test.h5").string();
  SceneConfig scene = loadSceneFile(test::scenePath("dam_break_quick"));
  scene.time_step.adaptive = false;
  // The CFL bound at rest is 0.4 h / c = 5.7e-4 s; twice that must be refused at once.
  scene.time_step.fixed_dt =
      2.0 * scene.time_step.cfl * scene.sph.support_radius / scene.sph.speed_of_sound;
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  {
    Hdf5Output out(path, sim, "test");
    RunLimits limits;
    limits.steps = 10;
    limits.output_interval = 1.0;
    const RunResult r = runSimulation(sim, out, limits, nullptr);
    EXPECT_EQ(r.status, RunStatus::kFault);
    EXPECT_NE(r.message.find("exceeds the CFL bound"), std::string::npos) << r.message;
  }
  H5::H5File f(path, H5F_ACC_RDONLY);
  EXPECT_EQ(readStringAttribute(f.openGroup("/"), "status"), "fault");
  EXPECT_EQ(f.openGroup("/frames").getNumObjs(), 1u);
  EXPECT_EQ(rowsOf(f, "/frames/000000/positions"), sim.state().liquid.size());
}

}  // namespace
}  // namespace wake
