// Checkpoints: the file round-trips every field, damage is detected, and a run resumed from a
// checkpoint (appending to the interrupted run's output) ends bit-identical to an uninterrupted
// run, particle order included, with the output's frames and step rows continuing seamlessly.
#include "runner/checkpoint.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "runner/hdf5_output.h"
#include "runner/run_loop.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "scene_paths.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

// Another run's scene for the refusals below: the resting tank from its lattice (its shipped
// settling would take seconds and is not what these tests are about).
SceneConfig otherRunScene() {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["time"]["relaxation_time"] = 0.0;
  return parseScene(doc, test::scenePath("hydrostatic_quick"));
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

std::vector<double> readColumn(const std::string& path, const std::string& dataset) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::DataSet d = f.openDataSet(dataset);
  hsize_t rows = 0;
  d.getSpace().getSimpleExtentDims(&rows);
  std::vector<double> v(rows);
  if (rows > 0) d.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

// A small dam break (1,200 liquid particles), so the runs below take a few seconds; it is given
// as a document, because a resumed run re-reads the scene from the checkpoint's copy.
SceneConfig smallDamBreak() {
  nlohmann::json doc = test::sceneDocument("dam_break_quick");
  doc["tank"]["max"] = {0.8, 0.3, 0.5};
  doc["liquid_blocks"][0]["max"] = {0.25, 0.3, 0.4};
  return parseScene(doc, test::scenePath("dam_break_quick"));
}

void expectSameState(const SimulationState& a, const SimulationState& b) {
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.dt, b.dt);
  ASSERT_EQ(a.liquid.size(), b.liquid.size());
  // Slot by slot, not by id: the Z-order re-sorting must have produced the same order.
  for (std::size_t i = 0; i < a.liquid.size(); ++i) {
    ASSERT_EQ(a.liquid.id[i], b.liquid.id[i]) << "slot " << i;
    ASSERT_EQ(a.liquid.position[i], b.liquid.position[i]) << "slot " << i;
    ASSERT_EQ(a.liquid.velocity[i], b.liquid.velocity[i]) << "slot " << i;
    ASSERT_EQ(a.liquid.density[i], b.liquid.density[i]) << "slot " << i;
    ASSERT_EQ(a.liquid.pressure[i], b.liquid.pressure[i]) << "slot " << i;
  }
}

TEST(Checkpoint, RoundTripsEveryField) {
  const SceneConfig scene = loadSceneFile(test::scenePath("cylinder_static_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  for (int k = 0; k < 3; ++k) sim.step();
  const std::string path = tempPath("wake_checkpoint_roundtrip.ckpt");
  writeCheckpoint(path, makeCheckpoint(sim, 0.01, 0.02));
  const Checkpoint c = readCheckpoint(path);
  const SimulationState& s = sim.state();
  EXPECT_EQ(c.variant, "wcsph");
  EXPECT_EQ(nlohmann::json::parse(c.scene_document), scene.document);
  EXPECT_TRUE(std::filesystem::path(c.scene_origin).is_absolute());
  EXPECT_EQ(c.output_interval, 0.01);
  EXPECT_EQ(c.next_output, 0.02);
  EXPECT_EQ(c.step, 3);
  EXPECT_EQ(c.time, s.time);
  EXPECT_EQ(c.dt, s.dt);
  EXPECT_EQ(c.stats.dt_cfl, s.stats.dt_cfl);
  EXPECT_EQ(c.liquidColumn<Vec3>("positions"), s.liquid.position);
  EXPECT_EQ(c.liquidColumn<Vec3>("velocities"), s.liquid.velocity);
  EXPECT_EQ(c.liquidColumn<Vec3>("acceleration"), s.liquid.acceleration);
  EXPECT_EQ(c.liquidColumn<double>("mass"), s.liquid.mass);
  EXPECT_EQ(c.liquidColumn<double>("density"), s.liquid.density);
  EXPECT_EQ(c.liquidColumn<double>("pressure"), s.liquid.pressure);
  EXPECT_EQ(c.liquidColumn<std::uint32_t>("id"), s.liquid.id);
  EXPECT_EQ(c.liquid.size(), 7u);  // plain WCSPH declares no field of its own
  EXPECT_TRUE(c.groups.empty());
  EXPECT_EQ(c.boundary_position, s.boundary.position);
  EXPECT_EQ(c.boundary_velocity, s.boundary.velocity);
  EXPECT_EQ(c.boundary_volume, s.boundary.volume);
  EXPECT_EQ(c.boundary_psi, s.boundary.psi);
  ASSERT_TRUE(c.channel.has_value());  // the channel scene: its injection state must survive
  EXPECT_EQ(c.channel->newest_layer_x, s.channel->newest_layer_x);
  EXPECT_EQ(c.channel->next_id, s.channel->next_id);
  EXPECT_EQ(c.channel->layer_density, s.channel->layer_density);
  EXPECT_EQ(c.channel->injected, s.channel->injected);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Checkpoint, DamagedOrForeignFilesAreRefused) {
  const SceneConfig scene = loadSceneFile(test::scenePath("dam_break_quick"));
  Simulation sim(scene, "wcsph", makeDefaultRegistry(), 2);
  const std::string path = tempPath("wake_checkpoint_damage.ckpt");
  writeCheckpoint(path, makeCheckpoint(sim, 0.05, 0.05));
  const auto size = std::filesystem::file_size(path);
  std::string bytes(size, '\0');
  std::ifstream(path, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
  auto writeBytes = [&](const std::string& b) {
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(b.data(), static_cast<std::streamsize>(b.size()));
  };
  std::string flipped = bytes;
  flipped[size / 2] = static_cast<char>(flipped[size / 2] ^ 0x10);
  writeBytes(flipped);
  EXPECT_THROW(readCheckpoint(path), CheckpointError);
  writeBytes(bytes.substr(0, size - 100));
  EXPECT_THROW(readCheckpoint(path), CheckpointError);
  writeBytes("{\"not\": \"a checkpoint\"}");
  EXPECT_THROW(readCheckpoint(path), CheckpointError);
  EXPECT_THROW(readCheckpoint(tempPath("wake_no_such.ckpt")), CheckpointError);

  // A checkpoint of another scene does not fit this state.
  writeBytes(bytes);
  Simulation other(otherRunScene(), "wcsph", makeDefaultRegistry(), 2);
  EXPECT_THROW(restoreCheckpoint(readCheckpoint(path), other.state()), CheckpointError);
}

TEST(Checkpoint, ResumedRunAppendsAndMatchesAnUninterruptedRun) {
  const SceneConfig scene = smallDamBreak();
  ASSERT_EQ(scene.resort_interval, 20);
  RunLimits limits;
  limits.output_interval = 3e-3;  // a frame every ~5 steps
  limits.checkpoint_every = 25;   // the last checkpoint (step 50) is between two re-sorts

  const std::string full_path = tempPath("wake_resume_full.h5");
  Simulation full(scene, "wcsph", makeDefaultRegistry(), 2);
  {
    Hdf5Output out(full_path, full, "full");
    RunLimits l = limits;
    l.steps = 100;
    l.checkpoint_path = tempPath("wake_resume_full.ckpt");
    ASSERT_EQ(runSimulation(full, out, l, nullptr).status, RunStatus::kCompleted);
  }

  // The "interrupted" run goes on to step 60 after its last checkpoint at 50, so its file holds
  // frames and step rows that the resume must cut away.
  const std::string part_path = tempPath("wake_resume_part.h5");
  const std::string ckpt = tempPath("wake_resume_part.ckpt");
  {
    Simulation part(scene, "wcsph", makeDefaultRegistry(), 2);
    Hdf5Output out(part_path, part, "part");
    RunLimits l = limits;
    l.steps = 60;
    l.checkpoint_path = ckpt;
    ASSERT_EQ(runSimulation(part, out, l, nullptr).status, RunStatus::kCompleted);
  }
  ASSERT_EQ(readColumn(part_path, "/steps/step").size(), 60u);

  const Checkpoint c = readCheckpoint(ckpt);
  ASSERT_EQ(c.step, 50);
  Simulation resumed(parseScene(nlohmann::json::parse(c.scene_document), c.scene_origin), c.variant,
                     makeDefaultRegistry(), 1);  // another thread count on purpose
  restoreCheckpoint(c, resumed.state());
  {
    Hdf5Output out(part_path, resumed, "resume", OutputMode::kAppend);
    RunLimits l = limits;
    l.steps = 100;
    l.next_output = c.next_output;
    l.checkpoint_path = ckpt;
    ASSERT_EQ(runSimulation(resumed, out, l, nullptr).status, RunStatus::kCompleted);
  }
  expectSameState(full.state(), resumed.state());

  // The appended file reads like the uninterrupted one: same step rows, dt for dt, same frames.
  const std::vector<double> steps = readColumn(part_path, "/steps/step");
  ASSERT_EQ(steps.size(), 100u);
  for (std::size_t k = 0; k < steps.size(); ++k) ASSERT_EQ(steps[k], static_cast<double>(k + 1));
  EXPECT_EQ(readColumn(part_path, "/steps/dt"), readColumn(full_path, "/steps/dt"));
  EXPECT_EQ(readColumn(part_path, "/steps/time"), readColumn(full_path, "/steps/time"));
  H5::H5File a(full_path, H5F_ACC_RDONLY), b(part_path, H5F_ACC_RDONLY);
  const hsize_t frames = a.openGroup("/frames").getNumObjs();
  ASSERT_EQ(b.openGroup("/frames").getNumObjs(), frames);
  for (hsize_t k = 0; k < frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%06llu", static_cast<unsigned long long>(k));
    double ta = 0, tb = 0;
    a.openGroup(name).openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &ta);
    b.openGroup(name).openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &tb);
    EXPECT_EQ(ta, tb) << name;
  }
  H5::Attribute resumes = b.openGroup("/").openAttribute("resumes");
  std::string log;
  resumes.read(resumes.getStrType(), log);
  EXPECT_EQ(log, "step 50: resume\n");
}

// The scenes with more state than a closed tank: the channel injects and removes particles (ids,
// counts and the injection front must survive), the towed cylinder moves its boundary particles
// and recomputes their volumes. 20 steps, checkpoint, 30 more (re-sorts at steps 20 and 40; the
// channel removes liquid from the start and injects its first layer after ~35 steps).
class CheckpointOfScene : public ::testing::TestWithParam<const char*> {};

TEST_P(CheckpointOfScene, ResumesBitIdentically) {
  const SceneConfig scene = loadSceneFile(test::scenePath(GetParam()));
  Simulation full(scene, "wcsph", makeDefaultRegistry(), 2);
  for (int k = 0; k < 50; ++k) full.step();
  const std::string path = tempPath(std::string("wake_checkpoint_") + GetParam() + ".ckpt");
  {
    Simulation part(scene, "wcsph", makeDefaultRegistry(), 2);
    for (int k = 0; k < 20; ++k) part.step();
    writeCheckpoint(path, makeCheckpoint(part, 1.0, 1.0));
  }
  const Checkpoint c = readCheckpoint(path);
  Simulation resumed(parseScene(nlohmann::json::parse(c.scene_document), c.scene_origin), c.variant,
                     makeDefaultRegistry(), 2);
  restoreCheckpoint(c, resumed.state());
  for (int k = 0; k < 30; ++k) resumed.step();
  expectSameState(full.state(), resumed.state());
  EXPECT_EQ(full.state().boundary.position, resumed.state().boundary.position);
  EXPECT_EQ(full.state().boundary.volume, resumed.state().boundary.volume);
  if (full.state().channel) {
    EXPECT_EQ(full.state().channel->next_id, resumed.state().channel->next_id);
    EXPECT_EQ(full.state().channel->removed, resumed.state().channel->removed);
    EXPECT_GT(c.channel->removed, 0u);                                  // removed before
    EXPECT_GT(resumed.state().channel->injected, c.channel->injected);  // injected after
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, CheckpointOfScene,
                         ::testing::Values("cylinder_static_quick", "cylinder_moving_quick"));

// A settled start (time.relaxation_time): the checkpoint holds the settled state, so the
// resumed simulation is built without settling again (as wake-run --resume does) and still
// continues bit-identically.
TEST(Checkpoint, SettledStartResumesWithoutSettlingAgain) {
  nlohmann::json doc = test::sceneDocument("hydrostatic_quick");
  doc["time"]["relaxation_time"] = 0.02;
  const SceneConfig scene = parseScene(doc, "<settled tank>");
  Simulation full(scene, "wcsph", makeDefaultRegistry(), 2);
  ASSERT_GT(full.relaxation().steps, 0);
  for (int k = 0; k < 30; ++k) full.step();
  const std::string path = tempPath("wake_checkpoint_settled.ckpt");
  {
    Simulation part(scene, "wcsph", makeDefaultRegistry(), 2);
    for (int k = 0; k < 10; ++k) part.step();
    writeCheckpoint(path, makeCheckpoint(part, 1.0, 1.0));
  }
  const Checkpoint c = readCheckpoint(path);
  Simulation resumed(parseScene(nlohmann::json::parse(c.scene_document), c.scene_origin), c.variant,
                     makeDefaultRegistry(), 2, /*settle_start=*/false);
  EXPECT_EQ(resumed.relaxation().steps, 0);
  restoreCheckpoint(c, resumed.state());
  for (int k = 0; k < 20; ++k) resumed.step();
  expectSameState(full.state(), resumed.state());
}

TEST(Checkpoint, AppendingToAnotherRunsFileIsRefused) {
  const std::string path = tempPath("wake_resume_foreign.h5");
  {
    Simulation sim(otherRunScene(), "wcsph", makeDefaultRegistry(), 2);
    Hdf5Output out(path, sim, "other");
  }
  Simulation sim(loadSceneFile(test::scenePath("dam_break_quick")), "wcsph", makeDefaultRegistry(),
                 2);
  EXPECT_THROW(Hdf5Output(path, sim, "resume", OutputMode::kAppend), std::runtime_error);
}

}  // namespace
}  // namespace wake
