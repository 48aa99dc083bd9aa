// wake-run: runs one scene with one solver variant and writes HDF5 + XDMF output.
// Exit codes: 0 completed, 1 stopped by a detected fault, 2 bad input, 130 interrupted.
#include <H5Cpp.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/fault_check.h"
#include "core/memory_footprint.h"
#include "runner/checkpoint.h"
#include "runner/hdf5_output.h"
#include "runner/output_paths.h"
#include "runner/run_loop.h"
#include "runner/simulation.h"
#include "runner/writer_lock.h"
#include "scene/json_reader.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"
#include "variants/variant_registry.h"

namespace {

// The one piece of process-wide state: a signal handler can only reach a static object.
std::atomic<bool> g_stop_requested{false};

void onStopSignal(int) {
  g_stop_requested.store(true);
}

constexpr const char* kUsage = R"(usage: wake-run SCENE.json [options]
       wake-run --resume CHECKPOINT [options]
       wake-run --list-variants
       wake-run --scene-reference

Runs one scene with one solver variant and writes the results to HDF5 (+ an XDMF sidecar
for ParaView next to it).

options:
  --variant NAME         solver variant (default: the scene's "variant", else wcsph);
                         see --list-variants
  --steps N              stop after N steps (N >= 1)
  --time T               stop at simulated time T seconds (default: the scene's time.end_time)
  --out PATH             output file (default: SCENE-NAME_VARIANT.h5 in the current folder)
  --threads N            OpenMP threads (default: OpenMP's default, usually all cores)
  --output-interval T    simulated seconds between frames (default: time.output_interval)
  --set KEY=VALUE        replace one value of the scene before it is read (repeatable), e.g.
                         --set wake.emission=sections --set fluid.viscosity_alpha=0.02; the
                         output records the scene as changed
  --checkpoint-every N   write a checkpoint every N steps (and when stopped by a signal)
  --checkpoint PATH      the checkpoint file (default: the output path + ".ckpt"), replaced
                         atomically each time
  --resume CHECKPOINT    continue a checkpointed run bit-identically: the scene, variant and
                         frame interval come from the checkpoint; --steps and --time are totals
                         since the run's start; an existing --out file of that run is appended
                         to (frames and step rows after the checkpoint are removed), a new one
                         starts with the checkpoint's state as its first frame
  --quiet                no progress line and no summary
  --memory-report        at the end, print what the state's arrays hold per liquid particle
                         (each field, the neighbour lists, the grids) beside the peak resident
                         memory per liquid particle
  --list-variants        print the registered variant names, one per line, and exit
  --scene-reference      print the scene sections the variants declare (Markdown: every key's
                         type, range, default, unit, meaning and source) and exit
  --help                 this text

exit codes: 0 completed, 1 stopped by a detected fault (the output keeps every frame written
before it and the diagnostic), 2 bad input (the message names the file, the key and the
allowed range), 130 interrupted by SIGINT/SIGTERM (output flushed and closed).
)";

struct Options {
  std::string scene;
  std::optional<std::string> variant;
  std::optional<long long> steps;
  std::optional<double> time;
  std::optional<double> output_interval;
  std::string out;
  std::string resume;
  std::string checkpoint;
  std::vector<std::string> overrides;
  long long checkpoint_every = 0;
  int threads = 0;
  bool quiet = false;
  bool list_variants = false;
  bool scene_reference = false;
  bool memory_report = false;
};

[[noreturn]] void usageError(const std::string& message) {
  std::cerr << "wake-run: " << message << "\n(see wake-run --help)\n";
  std::exit(2);
}

double parseNumber(const std::string& opt, const std::string& text, bool integer) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = integer ? static_cast<double>(std::stoll(text, &used)) : std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0))
    usageError("option " + opt + " needs a positive " + (integer ? "integer" : "number") +
               ", got '" + text + "'");
  return v;
}

// Read as a wider integer and range-checked: a cast would wrap 2147483648 to a negative count.
int parseThreads(const std::string& opt, const std::string& text) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < 1 || v > wake::kMaxThreads)
    usageError("option " + opt + " needs an integer in [1, " + std::to_string(wake::kMaxThreads) +
               "], got '" + text + "'");
  return static_cast<int>(v);
}

// A path option's value: an empty one would fall back to a default silently.
std::string parsePath(const std::string& opt, const std::string& text) {
  if (text.empty()) usageError("option " + opt + " needs a file path, got ''");
  return text;
}

Options parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--list-variants") {
      o.list_variants = true;
    } else if (a == "--scene-reference") {
      o.scene_reference = true;
    } else if (a == "--variant") {
      o.variant = value();
    } else if (a == "--steps") {
      o.steps = static_cast<long long>(parseNumber(a, value(), true));
    } else if (a == "--time") {
      o.time = parseNumber(a, value(), false);
    } else if (a == "--out") {
      o.out = parsePath(a, value());
    } else if (a == "--threads") {
      o.threads = parseThreads(a, value());
    } else if (a == "--output-interval") {
      o.output_interval = parseNumber(a, value(), false);
    } else if (a == "--checkpoint-every") {
      o.checkpoint_every = static_cast<long long>(parseNumber(a, value(), true));
    } else if (a == "--set") {
      o.overrides.push_back(value());
    } else if (a == "--checkpoint") {
      o.checkpoint = parsePath(a, value());
    } else if (a == "--resume") {
      o.resume = parsePath(a, value());
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "--memory-report") {
      o.memory_report = true;
    } else if (!a.empty() && a[0] == '-') {
      usageError("unknown option '" + a + "'");
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      usageError("only one scene file is allowed (got '" + o.scene + "' and '" + a + "')");
    }
  }
  if (!o.resume.empty() && !o.overrides.empty())
    usageError("--resume continues the checkpointed scene as it was: --set cannot change it");
  if (!o.resume.empty() && !o.scene.empty())
    usageError("--resume takes the scene from the checkpoint: drop '" + o.scene + "'");
  if (!o.list_variants && !o.scene_reference && o.scene.empty() && o.resume.empty())
    usageError("no scene file given");
  return o;
}

std::string commandLine(int argc, char** argv) {
  std::string s;
  // Appends, not operator+ chains: g++ 12 warns falsely (-Wrestrict) on those once inlined.
  for (int i = 0; i < argc; ++i) s.append(i ? " " : "").append(argv[i]);
  return s;
}

// The files of the run, checked before the scene is built: paths naming one file are bad input
// (exit 2), a file that cannot be created is reported with its reason (exit 1).
void checkOutputPaths(const Options& opt, const std::string& out_path,
                      const std::string& checkpoint_path, bool append) {
  const bool checkpointing = opt.checkpoint_every > 0;
  std::vector<wake::PathRole> roles = {{"--out", out_path, true},
                                       {"its XDMF sidecar", wake::xdmfPathFor(out_path), true}};
  if (checkpointing) {
    roles.push_back({"--checkpoint", checkpoint_path, true});
    roles.push_back({"the checkpoint's temporary file", checkpoint_path + ".tmp", true});
  }
  if (!opt.scene.empty()) roles.push_back({"the scene file", opt.scene, false});
  if (!opt.resume.empty()) roles.push_back({"--resume", opt.resume, false});
  // Resuming from the checkpoint the run goes on writing is the usual case, not a collision.
  if (checkpointing && !opt.resume.empty() && roles[2].path == opt.resume) roles.pop_back();
  std::string clash = wake::pathCollision(roles);
  if (!clash.empty())
    usageError(clash +
               " (allowed: separate files for --out, its .xmf sidecar, --checkpoint and the "
               "scene)");
  auto require = [](const std::string& path, const std::string& what) {
    const std::string reason = wake::unwritableReason(path);
    if (reason.empty()) return;
    std::cerr << "wake-run: " << path << ": cannot " << what << ": " << reason << "\n";
    std::exit(1);
  };
  if (!append) require(out_path, "create the HDF5 file");
  require(wake::xdmfPathFor(out_path), "write the XDMF sidecar");
  if (checkpointing) require(checkpoint_path, "write the checkpoint");
}

// "" if frames every `interval` s advance the clock up to `end` s, else what is allowed.
std::string intervalProblem(double interval, double floor, double end) {
  if (std::isfinite(interval) && interval >= floor && end + interval > end) return "";
  char text[200];
  std::snprintf(text, sizeof text,
                "must be in [%g, inf) s (the smallest time step, 1e-6 h / c) and advance the "
                "clock at t = %g s, got %g",
                floor, end, interval);
  return text;
}

// The scene (from its file or the checkpoint) and the variant, read and checked, not built.
struct Plan {
  wake::SceneConfig scene;
  std::string variant;
  int threads = 0;
  std::optional<wake::Checkpoint> resumed;
};

Plan readPlan(const Options& opt, const wake::VariantRegistry& registry) {
  Plan p;
  if (!opt.resume.empty()) {
    p.resumed = wake::readCheckpoint(opt.resume);
    if (opt.variant && *opt.variant != p.resumed->variant)
      usageError("the checkpoint is of variant '" + p.resumed->variant + "', not '" + *opt.variant +
                 "'");
    nlohmann::json doc;
    try {
      doc = wake::parseSceneDocument(p.resumed->scene_document, p.resumed->scene_origin);
    } catch (const wake::SceneError& e) {
      throw wake::CheckpointError(opt.resume + ": damaged scene document: " + e.what());
    }
    p.scene = wake::parseScene(doc, p.resumed->scene_origin, registry.sections());
    p.variant = p.resumed->variant;
    p.threads = opt.threads > 0 ? opt.threads : p.resumed->threads;
    registry.find(p.variant);
    return p;
  }
  p.scene = wake::loadSceneFile(opt.scene, opt.overrides, registry.sections());
  p.variant = opt.variant.value_or(p.scene.default_variant);
  try {
    registry.find(p.variant);
  } catch (const std::invalid_argument& e) {
    // Say where the name came from, so the user knows what to fix.
    if (opt.variant) usageError(std::string("option --variant: ") + e.what());
    throw wake::SceneError(p.scene.file, "variant", e.what());
  }
  p.threads = opt.threads;
  return p;
}

// The scene, variant and checkpoint of the command line; 0, or the exit code of bad input (its
// message printed).
int planRun(const Options& opt, const wake::VariantRegistry& registry, std::optional<Plan>& plan) {
  try {
    plan = readPlan(opt, registry);
  } catch (const wake::SceneError& e) {
    std::cerr << "wake-run: " << e.what() << "\n";
    return 2;
  } catch (const wake::CheckpointError& e) {
    std::cerr << "wake-run: " << e.what() << "\n";  // names the checkpoint file
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "wake-run: " << (opt.resume.empty() ? opt.scene : opt.resume) << ": " << e.what()
              << "\n";
    return 2;
  }
  // Printed even with --quiet: the scene file works today and will not after the old name goes.
  for (const std::string& notice : plan->scene.notices)
    std::cerr << "wake-run: note: " << notice << "\n";
  return 0;
}

// Steps, end time, frame interval and checkpointing of the run; 0, or 2 when a checkpoint's own
// frame interval cannot work (a bad option exits through usageError).
int runLimits(const Options& opt, const Plan& plan, const std::string& out_path,
              wake::RunLimits& limits) {
  const wake::SceneConfig& planned = plan.scene;
  const std::optional<wake::Checkpoint>& resumed = plan.resumed;
  limits.steps = opt.steps.value_or(0);
  limits.end_time = opt.time.value_or(planned.end_time);
  limits.output_interval = opt.output_interval.value_or(planned.output_interval);
  limits.progress = !opt.quiet;
  limits.checkpoint_every = opt.checkpoint_every;
  limits.checkpoint_path = opt.checkpoint.empty() ? out_path + ".ckpt" : opt.checkpoint;
  if (resumed) {
    // The interrupted run's frame times continue unless the interval is changed.
    limits.output_interval = opt.output_interval.value_or(resumed->output_interval);
    limits.next_output = opt.output_interval ? 0.0 : resumed->next_output;
    if (limits.steps > 0 && limits.steps <= resumed->step)
      usageError("--steps " + std::to_string(limits.steps) +
                 " is not beyond the checkpoint's step " + std::to_string(resumed->step) +
                 " (--steps counts from the run's start)");
  }
  // Every source of the frame interval is checked against the step: too small an interval
  // would add it to the next frame time without end.
  const double end = std::max(limits.end_time, resumed ? resumed->time : 0.0);
  const std::string interval_problem =
      intervalProblem(limits.output_interval, wake::minimumTimeStep(planned.sph), end);
  if (interval_problem.empty()) return 0;
  if (opt.output_interval) usageError("option --output-interval " + interval_problem);
  std::cerr << "wake-run: " << opt.resume << ": unusable checkpoint: its output interval "
            << interval_problem << "\n";
  return 2;
}

// The initial state (settled, or restored from the checkpoint) and the variant's pipeline; 0, or
// the exit code of what stopped it (its message printed; nothing is written).
int startSimulation(const Options& opt, Plan& plan, const wake::VariantRegistry& registry,
                    std::optional<wake::Simulation>& sim) {
  const std::optional<wake::Checkpoint>& resumed = plan.resumed;
  try {
    // A checkpoint holds the settled (and later) state: no second settling.
    sim.emplace(std::move(plan.scene), plan.variant, registry, plan.threads,
                /*settle_start=*/!resumed, &g_stop_requested);
    if (resumed) {
      try {
        wake::restoreCheckpoint(*resumed, sim->state());
      } catch (const wake::CheckpointError& e) {
        throw wake::CheckpointError(opt.resume + ": " + e.what());
      }
    }
  } catch (const wake::SceneError& e) {
    std::cerr << "wake-run: " << e.what() << "\n";
    return 2;
  } catch (const wake::CheckpointError& e) {
    std::cerr << "wake-run: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "wake-run: " << (resumed ? opt.resume : opt.scene) << ": " << e.what() << "\n";
    return 2;
  } catch (const wake::StartInterrupted& e) {
    std::cerr << "wake-run: interrupted: " << e.what() << "; nothing was written\n";
    return 130;
  } catch (const wake::SimulationFault& e) {
    std::cerr << "wake-run: fault: " << e.what() << "; nothing was written\n";
    return 1;
  }
  return 0;
}

// Creates (or, resuming, reopens) the output file; 0, or the exit code (its message printed).
int openOutput(const std::string& out_path, const wake::Simulation& sim,
               const std::string& command_line, bool append,
               std::optional<wake::Hdf5Output>& output) {
  try {
    output.emplace(out_path, sim, command_line,
                   append ? wake::OutputMode::kAppend : wake::OutputMode::kCreate);
  } catch (const wake::Hdf5Output::CreateFailed& e) {
    // Nothing of the run is in it; HDF5 cannot close it (see CreateFailed).
    std::error_code ec;
    std::filesystem::remove(out_path, ec);
    std::filesystem::remove(wake::xdmfPathFor(out_path), ec);
    std::cerr << "wake-run: " << out_path << ": " << e.what() << "; nothing was kept\n";
    std::cerr.flush();
    std::_Exit(1);
  } catch (const wake::WriterLock::Busy& e) {
    std::cerr << "wake-run: " << e.what() << "\n";  // two runs, one output: nothing written
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wake-run: " << out_path << ": " << e.what() << "\n";
    return append ? 2 : 1;  // an existing file that does not fit the checkpoint is bad input
  }
  return 0;
}

// Steps the run into the output and prints how it ended; the exit code of the usage text.
int stepAndReport(const Options& opt, wake::Simulation& sim, wake::Hdf5Output& out,
                  const wake::RunLimits& limits, const std::string& out_path) {
  try {
    if (!opt.quiet)
      std::fprintf(
          stderr,
          "wake-run: scene %s, variant %s, %zu liquid + %zu boundary particles, %d threads -> %s\n",
          sim.scene().name.c_str(), sim.variant().c_str(), sim.state().liquid.size(),
          sim.state().boundary.size(), sim.threads(), out_path.c_str());
    const wake::RunResult r = wake::runSimulation(sim, out, limits, &g_stop_requested);
    if (!opt.quiet || r.status != wake::RunStatus::kCompleted)
      std::fprintf(stderr, "wake-run: %s after %lld steps, t = %.6g s, %d frames%s%s\n",
                   wake::statusName(r.status).c_str(), static_cast<long long>(r.steps),
                   sim.state().time, r.frames, r.message.empty() ? "" : ": ", r.message.c_str());
    switch (r.status) {
      case wake::RunStatus::kCompleted:
        return 0;
      case wake::RunStatus::kFault:
        return 1;
      case wake::RunStatus::kInterrupted:
        return 130;
    }
  } catch (const std::exception& e) {
    // runSimulation has set the file's status to "failed" with this reason.
    std::cerr << "wake-run: " << out_path << ": " << e.what() << "\n";
    return 1;
  } catch (const H5::Exception& e) {
    // Not a std::exception: a failed write (disk full, quota). Frames flushed before it stay
    // readable; the file's status cannot be trusted to update, so say so here.
    std::cerr << "wake-run: " << out_path << ": writing the output failed in " << e.getFuncName()
              << ": " << e.getDetailMsg() << " (frames written before this are intact)\n";
    // Leave without closing the file: closing would write the superblock's new end-of-file past
    // what the failed writes stored, and HDF5 then refuses the whole file as truncated. As of
    // its last flush (after the last frame) the file is consistent, so stop here.
    std::cerr.flush();
    std::_Exit(1);
  }
  return 0;
}

// Bytes per liquid particle of each part of the state (core/memory_footprint.h) and the peak
// resident memory of the process (getrusage), on stderr.
void printMemoryReport(const wake::SimulationState& state) {
  const std::vector<wake::MemoryPart> parts = wake::memoryFootprint(state);
  const double n = std::max<double>(1.0, static_cast<double>(state.liquid.size()));
  std::fprintf(stderr, "wake-run: memory per liquid particle (%zu liquid, %zu boundary):\n",
               state.liquid.size(), state.boundary.size());
  for (const wake::MemoryPart& p : parts)
    std::fprintf(stderr, "wake-run:   %-22s %8.1f B\n", p.name.c_str(), p.bytes / n);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::fprintf(stderr, "wake-run:   %-22s %8.1f B\nwake-run:   %-22s %8.1f B\n", "state total",
               wake::totalBytes(parts) / n, "peak resident",
               static_cast<double>(usage.ru_maxrss) * 1024.0 / n);
}

int runWakeRun(int argc, char** argv) {
  // Installed first: a signal while the scene is being built then stops the run at its first
  // step with the usual clean ending, instead of killing the process.
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  const Options opt = parseOptions(argc, argv);
  const wake::VariantRegistry registry = wake::makeDefaultRegistry();
  if (opt.list_variants) {
    for (const std::string& n : registry.names()) std::cout << n << "\n";
    return 0;
  }
  if (opt.scene_reference) {
    std::cout << wake::sectionReference(registry.sections());
    return 0;
  }
  std::optional<Plan> plan;
  if (const int code = planRun(opt, registry, plan)) return code;
  const std::string out_path =
      opt.out.empty() ? plan->scene.name + "_" + plan->variant + ".h5" : opt.out;
  wake::RunLimits limits;
  if (const int code = runLimits(opt, *plan, out_path, limits)) return code;
  const bool append = plan->resumed && std::filesystem::exists(out_path);
  checkOutputPaths(opt, out_path, limits.checkpoint_path, append);
  std::optional<wake::Simulation> sim;
  if (const int code = startSimulation(opt, *plan, registry, sim)) return code;
  std::optional<wake::Hdf5Output> output;
  if (const int code = openOutput(out_path, *sim, commandLine(argc, argv), append, output))
    return code;
  const int code = stepAndReport(opt, *sim, *output, limits, out_path);
  if (opt.memory_report) printMemoryReport(sim->state());
  return code;
}

}  // namespace

// Nothing leaves main unreported: an exception no part of the run expected (memory exhausted
// while building a scene, a length beyond a container's range) ends the run with its name and
// exit code 1 instead of std::terminate's abort.
int main(int argc, char** argv) {
  try {
    return runWakeRun(argc, argv);
  } catch (const std::bad_alloc& e) {
    std::cerr << "wake-run: out of memory (" << e.what()
              << "): the run needs more memory than this machine gives it\n";
  } catch (const std::exception& e) {
    std::cerr << "wake-run: unexpected error: " << e.what() << "\n";
  } catch (const H5::Exception& e) {
    std::cerr << "wake-run: unexpected HDF5 error in " << e.getFuncName() << ": "
              << e.getDetailMsg() << "\n";
  } catch (...) {
    std::cerr << "wake-run: unexpected error of an unknown type\n";
  }
  return 1;
}
