// The mechanisms behind rows of the bad-input table (docs/robustness.md "Bad input and faults"),
// one test each: the checked JSON parser, the memory estimate, empty liquid blocks, a clock that
// does not advance, a stop during the settling, a frame interval far below the step, a run stopped
// by an error, unusable checkpoint values and paths that name one file.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "core/fault_check.h"
#include "runner/checkpoint.h"
#include "runner/hdf5_output.h"
#include "runner/output_paths.h"
#include "runner/run_loop.h"
#include "runner/scene_builder.h"
#include "runner/simulation.h"
#include "scene/json_reader.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "variants/variant_registry.h"

namespace wake {
namespace {

namespace fs = std::filesystem;

// 1,000 liquid particles in a closed 1 m tank: quick to build and step.
nlohmann::json smallTank() {
  return nlohmann::json::parse(R"({
    "name": "t",
    "discretisation": {"support_radius": 0.1, "spacing": 0.05},
    "tank": {"min": [0, 0, 0], "max": [1, 1, 1]},
    "liquid_blocks": [{"min": [0, 0, 0], "max": [0.5, 0.5, 0.5]}]
  })");
}

// The SceneError's key ("" if `f` throws none).
template <class F>
std::string sceneErrorKey(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.key();
  }
  return "";
}

fs::path freshFolder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string statusOf(const std::string& h5, std::string* message = nullptr) {
  H5::H5File f(h5, H5F_ACC_RDONLY);
  H5::Group root = f.openGroup("/");
  auto read = [&](const char* name) {
    H5::Attribute a = root.openAttribute(name);
    std::string v;
    a.read(a.getStrType(), v);
    return v;
  };
  if (message) *message = read("message");
  return read("status");
}

TEST(HostileInput, DuplicateKeysAreRefusedWithTheirPath) {
  EXPECT_EQ(sceneErrorKey([] { parseSceneDocument(R"({"a": {"b": 1, "b": 2}})", "s.json"); }),
            "a.b");
  EXPECT_EQ(
      sceneErrorKey([] { parseSceneDocument(R"({"x": [{"k": 1}, {"k": 1, "k": 2}]})", "s.json"); }),
      "x[1].k");
  // Equal keys in different objects are no duplicates.
  EXPECT_NO_THROW(parseSceneDocument(R"({"a": {"k": 1}, "b": {"k": 1}})", "s.json"));
}

TEST(HostileInput, NestingIsBoundedWhileParsingAndInMemory) {
  auto nested = [](int depth) {
    return "{\"a\": " + std::string(depth - 1, '[') + std::string(depth - 1, ']') + "}";
  };
  EXPECT_NO_THROW(parseSceneDocument(nested(kMaxSceneDepth), "s.json"));
  // The key names where the limit is passed: "a" and the 63 arrays around the refused one.
  std::string key = "a";
  for (int k = 1; k < kMaxSceneDepth; ++k) key += "[0]";
  EXPECT_EQ(sceneErrorKey([&] { parseSceneDocument(nested(kMaxSceneDepth + 1), "s.json"); }), key);
  EXPECT_FALSE(sceneErrorKey([&] { parseSceneDocument(nested(150000), "s.json"); }).empty());
  // A document built in memory (the Python module passes one) is refused before it is copied.
  nlohmann::json deep = smallTank();
  nlohmann::json chain = nlohmann::json::array();
  for (int k = 0; k < 150000; ++k) chain = nlohmann::json::array({std::move(chain)});
  deep["deep"] = std::move(chain);
  EXPECT_EQ(sceneErrorKey([&] { parseScene(deep, "s.json"); }), "<top>");
}

TEST(HostileInput, ParticleCountsAreEstimatedBeforeAllocation) {
  nlohmann::json doc = smallTank();
  doc["discretisation"] = {{"support_radius", 2e-4}, {"spacing", 1e-4}};  // 1.25e11 particles
  try {
    parseScene(doc, "s.json");
    FAIL() << "a scene beyond the machine's memory was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "discretisation.spacing");
    EXPECT_NE(std::string(e.what()).find("at 1024 bytes per particle"), std::string::npos)
        << e.what();
  }
}

TEST(HostileInput, EveryLiquidBlockMustGiveParticles) {
  nlohmann::json doc = smallTank();
  doc["liquid_blocks"].push_back({{"min", {0.6, 0.6, 0.0}}, {"max", {0.9, 0.9, 0.01}}});
  const SceneConfig scene = parseScene(doc, "s.json");
  EXPECT_EQ(sceneErrorKey([&] { buildInitialState(scene); }), "liquid_blocks[1]");
}

TEST(HostileInput, AStepThatDoesNotAdvanceTheClockIsAFault) {
  nlohmann::json doc = smallTank();
  doc["fluid"]["gravity"] = {0.0, 0.0, -1e300};
  Simulation sim(parseScene(doc, "s.json"), "wcsph", makeDefaultRegistry(), 1);
  try {
    sim.step();
    FAIL() << "a step of dt = 0 passed";
  } catch (const SimulationFault& e) {
    EXPECT_NE(std::string(e.what()).find("does not advance the clock"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("the force bound"), std::string::npos) << e.what();
  }
}

TEST(HostileInput, TheSettlingStopsWhenAStopIsRequested) {
  nlohmann::json doc = smallTank();
  doc["time"]["relaxation_time"] = 100.0;  // minutes of settling if nothing stopped it
  const std::atomic<bool> stop{true};
  EXPECT_THROW(
      Simulation(parseScene(doc, "s.json"), "wcsph", makeDefaultRegistry(), 1, true, &stop),
      StartInterrupted);
}

TEST(HostileInput, AFrameIntervalFarBelowTheStepDoesNotHang) {
  // As the Python module may pass it: runSimulation itself never loops once per interval.
  const fs::path d = freshFolder("wake_hostile_interval");
  Simulation sim(parseScene(smallTank(), "s.json"), "wcsph", makeDefaultRegistry(), 1);
  Hdf5Output out((d / "run.h5").string(), sim, "test");
  RunLimits limits;
  limits.steps = 3;
  limits.output_interval = 1e-300;
  const RunResult r = runSimulation(sim, out, limits, nullptr);
  EXPECT_EQ(r.status, RunStatus::kCompleted);
  EXPECT_EQ(r.frames, 4);  // the start and every step
}

TEST(HostileInput, ARunStoppedByAnErrorIsMarkedFailedAndLeavesNoTemporaryFile) {
  const fs::path d = freshFolder("wake_hostile_failed");
  const std::string h5 = (d / "run.h5").string();
  const fs::path ckpt = d / "run.h5.ckpt";
  fs::create_directory(ckpt);  // rename() of the written .tmp over a folder fails
  {
    Simulation sim(parseScene(smallTank(), "s.json"), "wcsph", makeDefaultRegistry(), 1);
    Hdf5Output out(h5, sim, "test");
    RunLimits limits;
    limits.steps = 3;
    limits.output_interval = 1.0;
    limits.checkpoint_every = 1;
    limits.checkpoint_path = ckpt.string();
    EXPECT_THROW(runSimulation(sim, out, limits, nullptr), std::runtime_error);
  }
  std::string message;
  EXPECT_EQ(statusOf(h5, &message), "failed");
  EXPECT_NE(message.find("cannot rename"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(ckpt.string() + ".tmp"));
}

TEST(HostileInput, CheckpointValuesAreChecked) {
  const fs::path d = freshFolder("wake_hostile_checkpoint");
  Simulation sim(parseScene(smallTank(), "s.json"), "wcsph", makeDefaultRegistry(), 1);
  const Checkpoint good = makeCheckpoint(sim, 0.01, 0.01);
  auto refusal = [&](auto change) -> std::string {
    Checkpoint c = good;
    change(c);
    const std::string path = (d / "c.ckpt").string();
    writeCheckpoint(path, c);
    try {
      readCheckpoint(path);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal([](Checkpoint&) {}), "");
  EXPECT_NE(refusal([&](Checkpoint& c) { c.time = nan; }).find("time = nan"), std::string::npos);
  EXPECT_NE(refusal([&](Checkpoint& c) { c.output_interval = nan; }).find("output interval"),
            std::string::npos);
  EXPECT_NE(refusal([](Checkpoint& c) { c.threads = -1; }).find("threads = -1"), std::string::npos);
  EXPECT_NE(refusal([](Checkpoint& c) { c.step = -5; }).find("step = -5"), std::string::npos);
}

TEST(HostileInput, PathsThatNameOneFileCollide) {
  const fs::path d = freshFolder("wake_hostile_paths");
  fs::create_directory(d / "sub");
  const std::string a = (d / "run.h5").string(), b = (d / "sub" / ".." / "run.h5").string();
  EXPECT_NE(pathCollision({{"--out", a, true}, {"--checkpoint", b, true}}), "");
  EXPECT_EQ(pathCollision({{"--out", a, true}, {"--checkpoint", a + ".ckpt", true}}), "");
  // Two inputs may be one file; only what is written must not collide.
  EXPECT_EQ(pathCollision({{"the scene file", a, false}, {"--resume", b, false}}), "");
  EXPECT_EQ(unwritableReason((d / "none" / "x.h5").string()),
            "the folder '" + (d / "none").string() + "' does not exist");
  EXPECT_EQ(unwritableReason((d / "sub").string()), "'" + (d / "sub").string() + "' is a folder");
  EXPECT_EQ(unwritableReason(a), "");
}

}  // namespace
}  // namespace wake
