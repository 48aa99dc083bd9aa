// The runner's output file (HDF5, readable by h5py; ParaView opens it through the XDMF sidecar).
//
// Layout (N liquid particles in a frame, B boundary particles, S steps, K pipeline stages):
//   /                      attrs: format, code_version, build_type, build_flags, compiler,
//                          variant, variant_label, registry_variants and registry_labels
//                          (the registry's names and labels in order), scene_name,
//                          scene_file, threads, seed, command_line,
//                          scene_hash (FNV-1a of the resolved scene, 16 hex digits: a resume
//                          appends only to a file of the same hash), status ("running",
//                          "completed", "fault", "interrupted", "failed": stopped by an
//                          error, the message says which), message
//   /parameters            attr scene_json: every scene value used, defaults included
//   /pipeline              attrs stage_names, stage_columns (K strings each)
//   /boundary/positions    (B, 3) m        /boundary/normals (B, 3)   /boundary/volume (B,) m^3
//   /boundary/body         (B,) int        written once (static boundaries)
//   /frames/NNNNNN/        attrs time (s), step, liquid_inside_obstacles; the liquid's declared
//                          per-frame fields, rows sorted by particle id: id (N,), positions
//                          (N, 3) m, velocities (N, 3) m/s, density (N,) kg/m^3, pressure (N,)
//                          Pa, and the fields the variant's stages declare (micropolar:
//                          micro_rotation (N, 3) rad/s; core/particle_fields.h); with moving
//                          obstacles also boundary_positions (B, 3), boundary_velocities (B, 3);
//                          with obstacles attrs wake_region_min, wake_region_max (3,) m: Cv, the
//                          same box for every variant; then the element groups the variant
//                          declares (core/field_table.h; synthesis/wake_outputs.h): wake variants
//                          separation_points (P,) uint32 in the frame group, the boundary rows
//                          with Re_i > Re0 in the frame's step; filament variants group
//                          filaments with nodes (M, 3) m, segment_enabled (M,) uint8, first
//                          (F,), count (F,), circulation (F,) m^2/s, core_radius (F,) m
//                          (filament f owns nodes [first, first + count), a closed polygon);
//                          vortex_particle group vortex_particles with positions (P, 3) m,
//                          vorticity (P, 3) 1/s, volume (P,) m^3. Every declared dataset has
//                          attrs unit and meaning.
//   /steps/<column>        (S,) one row per step: step, time, dt, sph_solver_ms,
//                          collision_detection_ms, turbulent_wake_synthesis_ms,
//                          surface_tension_ms, total_ms, output_ms, liquid_count, max_speed,
//                          max_density_ratio, dt_cfl, dt_force, then the variant's declared
//                          counters: wake variants separation_points, elements_emitted,
//                          liquid_in_region (in Cv), max_induced_speed (m/s), and
//                          filaments_alive, filament_nodes, total_circulation (m^2/s) or
//                          vortex_particles; with surface tension surface_particles;
//                          /steps/stage_ms (S, K)
// Every frame is followed by a flush of the file, so a run that dies keeps the frames and step
// rows written before it.
//
// A run resumed from a checkpoint appends to the file of the interrupted run (kAppend): frames
// and step rows after the checkpoint's step (written before the kill) are removed, numbering
// continues, status goes back to "running" and the attribute `resumes` gains one line per
// resume ("step S: command line").
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runner/step_record.h"

namespace wake {

class Simulation;
struct SimulationState;

// The XDMF sidecar's path of an output: the extension replaced by ".xmf" (or ".xmf" appended).
std::string xdmfPathFor(const std::string& h5_path);

enum class OutputMode { kCreate, kAppend };

class Hdf5Output {
 public:
  // kCreate could not write the new file's metadata (disk full): the file is left open and
  // unusable; the process should delete it and end without closing it (std::_Exit).
  class CreateFailed : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };

  // kCreate: creates (truncates) `path` and writes metadata, parameters and the static boundary.
  // kAppend: reopens an existing output of the same scene and variant and cuts it back to the
  // simulation's current step; throws std::runtime_error if it cannot be read or does not fit.
  Hdf5Output(const std::string& path, const Simulation& sim, const std::string& command_line,
             OutputMode mode = OutputMode::kCreate);
  ~Hdf5Output();
  Hdf5Output(const Hdf5Output&) = delete;
  Hdf5Output& operator=(const Hdf5Output&) = delete;

  void writeFrame(const Simulation& sim);     // then flushes
  void appendStep(const StepRecord& record);  // buffered until the next flush
  void flush();
  // Final status and message (e.g. the fault diagnostic), then flush.
  void setStatus(const std::string& status, const std::string& message);

  int frameCount() const;
  const std::string& path() const;

 private:
  struct Impl;
  void create(const Simulation& sim, const std::string& command_line);
  void reopen(const Simulation& sim, const std::string& command_line);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wake
