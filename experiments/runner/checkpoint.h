// A checkpoint: everything a run needs to continue bit-identically after it was stopped or
// killed. It holds the scene document and variant (to rebuild the pipeline, the neighbour grids
// and the obstacle meshes), the run loop's frame cadence, and the evolving part of the state in
// array slot order (so the Z-order re-sorting continues from the same particle order). What it
// holds of the liquid and of the variant's elements is what their declarations mark
// kInCheckpoint (core/field_info.h), stored by name: a variant's own fields need no line here.
//
// File format (native byte order; a checkpoint is for the machine that wrote it):
//   8 bytes "WAKECKPT", u32 format version, u32 byte-order mark 0x01020304,
//   u64 payload size, u64 FNV-1a hash of the payload, then the payload.
// The file is written beside its path and renamed over it, so a kill at any moment leaves
// either the previous checkpoint or the new one, never half a file.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/channel_flow.h"
#include "core/field_table.h"
#include "core/simulation_state.h"
#include "core/vec3.h"

namespace wake {

class Simulation;

// An unreadable, damaged or mismatched checkpoint: wake-run exits with code 2 on it.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An element group's checkpointed columns (core/field_table.h).
struct StoredGroup {
  std::string name;
  std::vector<StoredColumn> columns;
};

struct Checkpoint {
  std::string scene_document;  // the scene JSON as given (SceneConfig::document), dumped
  std::string scene_origin;    // where it was read from; mesh files resolve against it
  std::string variant;
  int threads = 0;
  double output_interval = 0.0;  // s, the frame interval of the checkpointed run
  double next_output = 0.0;      // s, simulated time of its next frame

  std::int64_t step = 0;
  double time = 0.0;  // s
  double dt = 0.0;    // s, the last step's
  StepStatistics stats;
  // Every liquid field marked kInCheckpoint (the SPH fields and the declared ones), one row per
  // particle each, in slot order.
  std::vector<StoredColumn> liquid;
  std::vector<Vec3> boundary_position, boundary_velocity;  // m, m/s
  std::vector<double> boundary_volume, boundary_psi;       // m^3, kg
  std::optional<ChannelFlow> channel;
  std::vector<StoredGroup> groups;  // the variant's element groups (filaments, vortex particles)

  // The liquid column `name`; throws std::invalid_argument if there is none of that type.
  template <class T>
  const std::vector<T>& liquidColumn(std::string_view name) const {
    return storedColumn<T>(liquid, name);
  }
  const StoredGroup* group(std::string_view name) const {
    for (const StoredGroup& g : groups)
      if (g.name == name) return &g;
    return nullptr;
  }
};

// Captures the simulation's state and the run loop's cadence.
Checkpoint makeCheckpoint(const Simulation& sim, double output_interval, double next_output);

// Throws CheckpointError (or std::runtime_error on an I/O failure).
void writeCheckpoint(const std::string& path, const Checkpoint& c);
Checkpoint readCheckpoint(const std::string& path);

// Overwrites the evolving part of `state` (built from the same scene and variant) with the
// checkpoint's. Throws CheckpointError if the checkpoint does not fit the state (e.g. another
// boundary count, a liquid field or element group the variant does not declare).
void restoreCheckpoint(const Checkpoint& c, SimulationState& state);

}  // namespace wake
