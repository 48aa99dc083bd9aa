// A scene as read from its JSON file: geometry, parameters, output cadence. All lengths in m,
// times in s, velocities in m/s. `resolved` holds every value used, defaults included, and is
// written verbatim to the output's metadata.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/fault_check.h"
#include "core/prescribed_path.h"
#include "core/scene_section.h"
#include "core/simulation_state.h"
#include "core/sph_parameters.h"
#include "core/state_components.h"
#include "core/vec3.h"
#include "mesh/mesh_placement.h"
#include "variants/variant_registry.h"

namespace wake {

// A box of liquid filled on a cubic lattice of the scene's spacing, first layer half a spacing
// inside each face.
struct LiquidBlock {
  Vec3 min, max;
  Vec3 velocity;             // initial velocity, m/s
  bool hydrostatic = false;  // start compressed by its own weight (gravity along -z)
};

// A rectangular tank whose inner faces are the box [min, max]: walls of `wall_layers` layers of
// boundary particles at the scene's spacing, the first half a spacing behind each face.
// An open face has no wall (the top of a tank; both ends of a channel).
struct Tank {
  enum Face { kXMin, kXMax, kYMin, kYMax, kZMin, kZMax };
  Vec3 min, max;
  int wall_layers = 2;
  std::array<bool, 6> open{false, false, false, false, false, true};  // by Face
  // false (default): wall volumes V_b = s^3, exact for a lattice wall of >= 2 layers;
  // true: Akinci's 1 / sum_k W_bk (see BoundaryParticles::known_volume).
  bool akinci_volumes = false;
};

// An obstacle: a procedural cylinder or a closed mesh file, placed, sampled at its own spacing
// (Akinci volumes from neighbour sums), optionally moving on a prescribed path.
struct ObstacleConfig {
  std::string name;
  std::string shape = "cylinder";     // "cylinder" or "mesh"
  double radius = 0.5, height = 1.0;  // cylinder, m
  int segments = 64;                  // cylinder polygon sides
  std::string mesh_file;              // mesh: resolved path
  MeshPlacement placement;            // applied to the mesh (cylinder: translation only)
  double spacing = 0.0;               // boundary particle spacing, m
  PrescribedPath path = PrescribedPath::rest();
};

// Open channel (core/channel_flow.h): inflow at the tank's x-min face, outflow before x-max.
struct ChannelConfig {
  double speed = 1.0;          // v0, m/s along +x
  double buffer_length = 1.0;  // m
  double outflow_x = 0.0;      // m
  double depth = 1.0;          // liquid depth of the injected layers, m above tank.min.z
};

struct SceneConfig {
  std::string file;  // the path it was read from ("" for an in-memory scene)
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  std::string default_variant = "wcsph";

  SphParameters sph;
  TimeStepParameters time_step;
  FaultLimits fault_limits;
  // The declared sections' structs (core/scene_section.h), one per section by type, e.g.
  // parameters.find<MicropolarParameters>(); the builder hands them to the state's components.
  StateComponents parameters;
  // The struct of declared section P, e.g. scene.section<WakeParameters>(); throws
  // std::out_of_range when the scene was read without that section.
  template <class P>
  const P& section() const {
    if (const P* p = parameters.find<P>()) return *p;
    throw std::out_of_range("the scene was read without the section of this parameter struct");
  }
  // The sections the scene was read with (the registry's), whose prepare hooks the builder runs.
  std::vector<SceneSection> sections;
  int resort_interval = 20;
  // discretisation.start_jitter: each start particle moved by up to this fraction of the spacing
  // along each axis, uniformly at random from the scene's seed; 0 keeps the lattice. A run's
  // realisation: seeds then differ in the start, so statistics can be given over several.
  double start_jitter = 0.0;

  Tank tank;
  Domain domain;  // liquid must stay inside: the tank's inner box, extended by the headroom
  std::vector<LiquidBlock> liquid_blocks;
  std::vector<ObstacleConfig> obstacles;
  std::optional<ChannelConfig> channel;
  Vec3 flow_velocity{1.0, 0.0, 0.0};  // v0 of the liquid relative to the obstacles, m/s (Eq. 4)

  double end_time = 1.0;          // s, default run length
  double output_interval = 0.02;  // s of simulated time between frames
  // s of settling the start lattice under damped dynamics before t = 0
  // (sph/start_relaxation.h); 0: the run starts from the lattice as built.
  double relaxation_time = 0.0;
  double relaxation_damping = 5.0;  // gamma of the settling's dv/dt = a - gamma v, 1/s

  // What the loader accepted but the user should change (a deprecated key's old name), one line
  // each naming the file and the key; wake-run prints them, the Python module warns with them.
  std::vector<std::string> notices;

  nlohmann::json resolved;
  // The document as given, unresolved: a checkpoint stores it, so a resumed run re-reads exactly
  // what the interrupted run read.
  nlohmann::json document;
};

// The smallest time step a run may take, s: a millionth of h / c, the time sound crosses one
// support radius (a CFL step is about 0.4 h / c). A step below it (or one that rounds away,
// time + dt == time) would not bring the run to its end: the run stops with a fault naming the
// bound that made the step so small. Frame intervals and fixed steps are refused below it.
double minimumTimeStep(const SphParameters& sph);

// What a particle is estimated to need while a run steps, bytes: its fields (about 200 B for the
// liquid), about 60 neighbour entries of 8 B, its grid entry, and the copies that sorting and
// output make. Scenes are checked against the machine's memory with it before any allocation.
constexpr double kBytesPerParticle = 1024.0;

// The machine's physical memory, bytes (sysconf; 0 if unknown).
double physicalMemoryBytes();

// Throws SceneError naming `key` if `particles` particles (`what`, e.g. "the liquid blocks and
// tank walls") would need more than the machine's memory at kBytesPerParticle, or overflow the
// 32-bit particle ids.
void requireParticleMemory(const std::string& file, const std::string& key, double particles,
                           const std::string& what);

// Reads and validates a scene file; throws SceneError naming the file, the key and the allowed
// range on any problem (unknown key, wrong type, value out of range, inconsistent geometry).
// `overrides` ("dotted.key=value", wake-run --set) replace or add single values of the document
// first; a value that is not JSON is taken as a string ("wake.emission=sections"). A malformed
// assignment, or a key through a value that is not an object, is a SceneError naming it.
// `sections`: the sections variants declare (variants/variant_registry.h), each read and checked
// by its declaration; by default those of every variant this build registers.
SceneConfig loadSceneFile(const std::string& path, const std::vector<std::string>& overrides = {},
                          const std::vector<SceneSection>& sections = defaultSceneSections());
// Same for a JSON document already in memory; `origin` names it in error messages.
SceneConfig parseScene(const nlohmann::json& document, const std::string& origin,
                       const std::vector<SceneSection>& sections = defaultSceneSections());

}  // namespace wake
