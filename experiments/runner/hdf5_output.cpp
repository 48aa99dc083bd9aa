#include "runner/hdf5_output.h"

#include <H5Cpp.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <type_traits>
#include <utility>
#include <variant>

#include "core/simulation_state.h"
#include "runner/simulation.h"
#include "runner/writer_lock.h"
#include "runner/xdmf_writer.h"
#include "wake/build_info.h"

namespace wake {
namespace {

void writeStringAttribute(H5::H5Object& where, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  H5::Attribute a = where.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value);
}

std::string readStringAttribute(const H5::H5Object& where, const std::string& name) {
  H5::Attribute a = where.openAttribute(name);
  std::string v;
  a.read(a.getStrType(), v);
  return v;
}

void writeStringListAttribute(H5::H5Object& where, const std::string& name,
                              const std::vector<std::string>& values) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  const hsize_t n = values.size();
  H5::Attribute a = where.createAttribute(name, type, H5::DataSpace(1, &n));
  std::vector<const char*> ptrs;
  for (const std::string& v : values) ptrs.push_back(v.c_str());
  a.write(type, ptrs.data());
}

template <class T>
void writeScalarAttribute(H5::H5Object& where, const std::string& name, const H5::PredType& type,
                          T value) {
  H5::Attribute a = where.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, &value);
}

void writeVec3Dataset(H5::Group& g, const std::string& name, const std::vector<Vec3>& v) {
  const hsize_t dims[2] = {v.size(), 3};
  H5::DataSet d = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims));
  if (!v.empty()) d.write(v.data(), H5::PredType::NATIVE_DOUBLE);
}

template <class T>
void writeVectorDataset(H5::Group& g, const std::string& name, const std::vector<T>& v,
                        const H5::PredType& type) {
  const hsize_t dims[1] = {v.size()};
  H5::DataSet d = g.createDataSet(name, type, H5::DataSpace(1, dims));
  if (!v.empty()) d.write(v.data(), type);
}

void writeArrayAttribute(H5::H5Object& where, const std::string& name,
                         const std::vector<double>& values) {
  const hsize_t dims[1] = {values.size()};
  H5::Attribute a =
      where.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, dims));
  a.write(H5::PredType::NATIVE_DOUBLE, values.data());
}

template <class T>
const H5::PredType& typeOf() {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Vec3>) {
    return H5::PredType::NATIVE_DOUBLE;
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    return H5::PredType::NATIVE_UINT8;
  } else if constexpr (std::is_same_v<T, std::uint32_t>) {
    return H5::PredType::NATIVE_UINT32;
  } else {
    static_assert(std::is_same_v<T, std::uint64_t>);
    return H5::PredType::NATIVE_UINT64;
  }
}

// One declared field as a dataset, (rows,) or (rows, 3) for Vec3, with its unit and meaning as
// attributes.
template <class T>
void writeField(H5::Group& g, const FieldInfo& info, const std::vector<T>& values) {
  const std::string name(info.name);
  if constexpr (std::is_same_v<T, Vec3>) {
    writeVec3Dataset(g, name, values);
  } else {
    writeVectorDataset(g, name, values, typeOf<T>());
  }
  H5::DataSet d = g.openDataSet(name);
  writeStringAttribute(d, "unit", std::string(info.unit));
  writeStringAttribute(d, "meaning", std::string(info.meaning));
}

// The liquid's per-frame fields that ParaView shows: every floating-point one but the positions
// (the grid's geometry).
std::vector<XdmfAttribute> xdmfAttributesOf(const LiquidParticles& liquid) {
  std::vector<XdmfAttribute> out;
  LiquidParticles::forEachColumn(liquid, [&](const FieldInfo& info, const auto& column) {
    using T = typename std::remove_cvref_t<decltype(column)>::value_type;
    constexpr bool floating = std::is_same_v<T, double> || std::is_same_v<T, Vec3>;
    if (floating && info.has(kPerFrame) && info.name != liquid_field::kPosition.name)
      out.push_back(
          {std::string(info.shownName()), std::string(info.name), std::is_same_v<T, Vec3>});
  });
  return out;
}

// A 1-D (or rows x cols) dataset that grows by rows.
class AppendableTable {
 public:
  static constexpr hsize_t kChunkRows = 1024;

  AppendableTable(H5::Group& g, const std::string& name, hsize_t cols) : cols_(cols) {
    const hsize_t dims[2] = {0, cols}, maxdims[2] = {H5S_UNLIMITED, cols};
    const hsize_t chunk[2] = {kChunkRows, std::max<hsize_t>(cols, 1)};
    H5::DSetCreatPropList props;
    props.setChunk(rank(), chunk);
    dataset_ = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE,
                               H5::DataSpace(rank(), dims, maxdims), props);
  }

  // An existing table, cut back to its first `keep_rows` rows.
  AppendableTable(H5::DataSet existing, hsize_t cols, hsize_t keep_rows)
      : cols_(cols), rows_(keep_rows), dataset_(std::move(existing)) {
    const hsize_t size[2] = {rows_, cols_};
    dataset_.extend(size);
  }

  // Bytes of the chunks that appending `new_rows` rows allocates (the table grows by whole
  // chunks of kChunkRows rows).
  unsigned long long bytesToAppend(hsize_t new_rows) const {
    const auto chunks = [](hsize_t rows) { return (rows + kChunkRows - 1) / kChunkRows; };
    return (chunks(rows_ + new_rows) - chunks(rows_)) * kChunkRows * std::max<hsize_t>(cols_, 1) *
           sizeof(double);
  }

  void append(const std::vector<double>& rows_data) {
    const hsize_t new_rows = rows_data.size() / std::max<hsize_t>(cols_, 1);
    if (new_rows == 0) return;
    const hsize_t size[2] = {rows_ + new_rows, cols_};
    dataset_.extend(size);
    H5::DataSpace file_space = dataset_.getSpace();
    const hsize_t start[2] = {rows_, 0}, count[2] = {new_rows, cols_};
    file_space.selectHyperslab(H5S_SELECT_SET, count, start);
    H5::DataSpace mem_space(rank(), count);
    dataset_.write(rows_data.data(), H5::PredType::NATIVE_DOUBLE, mem_space, file_space);
    rows_ += new_rows;
  }

 private:
  int rank() const { return cols_ == 1 ? 1 : 2; }
  hsize_t cols_;
  hsize_t rows_ = 0;
  H5::DataSet dataset_;
};

// One row of the step table as (column, value): the runner's columns (the Table 1 columns named
// after core/timing_column.h), then the variant's counters (`counters`: their names, in
// declaration order; values past r.counters are 0). A default record gives the column names.
std::vector<std::pair<std::string, double>> stepRow(const StepRecord& r,
                                                    const std::vector<std::string>& counters) {
  std::vector<std::pair<std::string, double>> row = {
      {"step", static_cast<double>(r.step)}, {"time", r.time}, {"dt", r.dt}};
  for (std::size_t k = 0; k < kTimingColumnCount; ++k)
    row.emplace_back(std::string(kTimingColumnNames[k]) + "_ms", r.column_ms[k]);
  row.insert(row.end(), {{"total_ms", r.total_ms},
                         {"output_ms", r.output_ms},
                         {"liquid_count", static_cast<double>(r.liquid_count)},
                         {"max_speed", r.max_speed},
                         {"max_density_ratio", r.max_density_ratio},
                         {"dt_cfl", r.dt_cfl},
                         {"dt_force", r.dt_force}});
  for (std::size_t k = 0; k < counters.size(); ++k)
    row.emplace_back(counters[k], k < r.counters.size() ? r.counters[k] : 0.0);
  return row;
}

// Two declarations that would write the same dataset (a stage's field named like an SPH field, a
// counter like a runner column) would fail mid-run: refuse them before the first frame.
void checkUniqueNames(const SimulationState& state, const std::vector<std::string>& step_columns) {
  auto unique = [](std::vector<std::string> names, const char* where) {
    std::sort(names.begin(), names.end());
    const auto twice = std::adjacent_find(names.begin(), names.end());
    if (twice != names.end())
      throw std::logic_error(std::string("two declarations write ") + where + " '" + *twice + "'");
  };
  std::vector<std::string> frame = {"boundary_positions", "boundary_velocities"};
  LiquidParticles::forEachColumn(state.liquid, [&](const FieldInfo& info, const auto&) {
    if (info.has(kPerFrame)) frame.emplace_back(info.name);
  });
  for (const ElementGroup& g : state.fields.groups()) {
    if (!g.name.empty()) {
      frame.push_back(g.name);
      continue;
    }
    for (const NamedColumn& c : g.columns(state))
      if (c.info.has(kPerFrame)) frame.emplace_back(c.info.name);
  }
  unique(frame, "the frame dataset");
  unique(step_columns, "the step column");
}

std::vector<std::string> counterNames(const SimulationState& state) {
  std::vector<std::string> names;
  for (const StepCounter& c : state.fields.counters()) names.emplace_back(c.info.name);
  return names;
}

// FNV-1a (64 bit) of the resolved scene's compact dump, as 16 hex digits: what a resume compares.
std::string sceneHash(const SceneConfig& scene) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : scene.resolved.dump()) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// A resume may append only to the file of the run it continues: the same resolved scene (every
// value, defaults included), not merely the same name. Files without a hash compare the text.
void requireSameScene(const H5::Group& root, const H5::H5File& f, const SceneConfig& scene) {
  const std::string want = sceneHash(scene);
  std::string have;
  if (root.attrExists("scene_hash")) {
    have = readStringAttribute(root, "scene_hash");
    if (have == want) return;
  }
  const std::string text = readStringAttribute(f.openGroup("/parameters"), "scene_json");
  const nlohmann::json stored = nlohmann::json::parse(text, nullptr, false);
  if (have.empty() && stored == scene.resolved) return;
  const nlohmann::json patch = nlohmann::json::diff(stored, scene.resolved);
  const std::string first = patch.empty() ? "" : patch.front().value("path", std::string());
  throw std::runtime_error(
      "holds another scene: its resolved scene (hash " +
      (have.empty() ? std::string("none") : have) + ") differs from the checkpoint's (hash " +
      want + ")" + (first.empty() ? "" : ", first at " + first) + ": give --out a new file");
}

}  // namespace

std::string xdmfPathFor(const std::string& h5_path) {
  const auto dot = h5_path.rfind('.');
  const auto slash = h5_path.rfind('/');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_ext ? h5_path.substr(0, dot) : h5_path) + ".xmf";
}

namespace {

// The file's access properties: HDF5's own file locking off, so that readers may open the
// output while it is written (runner/writer_lock.h says what refuses a second writer instead).
H5::FileAccPropList unlockedAccess() {
  H5::FileAccPropList fapl;
  if (H5Pset_file_locking(fapl.getId(), false, true) < 0)
    throw H5::PropListIException("unlockedAccess", "H5Pset_file_locking failed");
  return fapl;
}

}  // namespace

struct Hdf5Output::Impl {
  std::string path;
  WriterLock lock;  // before `file`: taken before HDF5 opens or truncates the path
  H5::H5File file;
  H5::Group frames, steps;
  std::vector<AppendableTable> columns;
  std::vector<std::string> counters;  // the variant's step counters, in declaration order
  std::unique_ptr<AppendableTable> stage_table;
  std::size_t stage_count = 0;
  std::vector<std::vector<double>> pending_columns;
  std::vector<double> pending_stages;
  XdmfWriter xdmf;
  int frame_count = 0;

  // What writing the next frame adds to the file at most (bytes): its data (the declared
  // per-frame fields and element group columns, the moving boundary), the step table's chunks
  // its flush allocates, and 10 % plus 64 KB for the objects' headers, attributes and the
  // status a failed run still writes.
  // `group_columns`: the frame's element group columns, as writeFrame built them.
  unsigned long long bytesOfNextFrame(
      const SimulationState& state, bool moving,
      const std::vector<std::vector<NamedColumn>>& group_columns) const {
    unsigned long long data = 0;
    LiquidParticles::forEachColumn(state.liquid, [&](const FieldInfo& info, const auto& column) {
      if (info.has(kPerFrame)) data += column.size() * sizeof(column[0]);
    });
    if (moving) data += 2 * state.boundary.size() * sizeof(Vec3);
    for (const std::vector<NamedColumn>& group : group_columns)
      for (const NamedColumn& c : group)
        if (c.info.has(kPerFrame))
          std::visit([&](const auto& v) { data += v.size() * sizeof(v[0]); }, c.values);
    for (std::size_t c = 0; c < columns.size(); ++c)
      data += columns[c].bytesToAppend(pending_columns[c].size());
    if (stage_table)
      data +=
          stage_table->bytesToAppend(pending_stages.size() / std::max<std::size_t>(stage_count, 1));
    return data + data / 10 + 65536ull;
  }

  // HDF5's end of the file (bytes): the larger of what it has written and what it has
  // allocated (its end of address space, which a flush then fills), not the blocks the writer
  // lock allocated past it.
  unsigned long long hdf5Size() const {
    hsize_t size = 0;
    haddr_t eoa = 0;
    if (H5Fget_filesize(file.getId(), &size) < 0 || H5Fget_eoa(file.getId(), &eoa) < 0)
      throw H5::FileIException("Hdf5Output", "H5Fget_filesize or H5Fget_eoa failed");
    return std::max<unsigned long long>(size, eoa);
  }

  Impl(const std::string& p, const SimulationState& state, bool moving_boundary, OutputMode mode)
      : path(p),
        lock(p),
        file(p, mode == OutputMode::kAppend ? H5F_ACC_RDWR : H5F_ACC_TRUNC,
             H5::FileCreatPropList::DEFAULT, unlockedAccess()),
        xdmf(xdmfPathFor(p), p, state.boundary.size(), moving_boundary,
             xdmfAttributesOf(state.liquid)) {}
};

Hdf5Output::Hdf5Output(const std::string& path, const Simulation& sim,
                       const std::string& command_line, OutputMode mode) {
  H5::Exception::dontPrint();
  try {
    impl_ = std::make_unique<Impl>(path, sim.state(), sim.hasMovingBoundary(), mode);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(std::string("cannot ") +
                             (mode == OutputMode::kAppend ? "reopen" : "create") +
                             " the HDF5 file: " + e.getDetailMsg());
  }
  if (mode == OutputMode::kAppend) {
    reopen(sim, command_line);
    return;
  }
  try {
    create(sim, command_line);
  } catch (const H5::Exception& e) {
    // The file cannot take its metadata (disk full): closing it would fail again, and HDF5 then
    // crashes at exit, so the handle is abandoned and the caller told to discard the file.
    (void)impl_.release();
    throw CreateFailed(std::string("cannot write the HDF5 file's metadata (") + e.getFuncName() +
                       ": " + e.getDetailMsg() + ")");
  }
}

void Hdf5Output::create(const Simulation& sim, const std::string& command_line) {
  const SimulationState& state = sim.state();
  H5::H5File& f = impl_->file;
  H5::Group root = f.openGroup("/");
  writeStringAttribute(root, "format", "filament-wake-harness/1");
  writeStringAttribute(root, "code_version", build_info::kCodeVersion);
  writeStringAttribute(root, "build_type", build_info::kBuildType);
  writeStringAttribute(root, "build_flags", build_info::kBuildFlags);
  writeStringAttribute(root, "compiler", build_info::kCompiler);
  writeStringAttribute(root, "variant", sim.variant());
  writeStringAttribute(root, "variant_label", sim.variantLabel());
  // The registry's table, so that the analysis can order and label every variant of a folder
  // (and name the ones missing from it) from any one run.
  std::vector<std::string> registry_names, registry_labels;
  for (const auto& [name, label] : sim.variantTable())
    registry_names.push_back(name), registry_labels.push_back(label);
  writeStringListAttribute(root, "registry_variants", registry_names);
  writeStringListAttribute(root, "registry_labels", registry_labels);
  writeStringAttribute(root, "scene_name", sim.scene().name);
  writeStringAttribute(root, "scene_file", sim.scene().file);
  writeStringAttribute(root, "scene_hash", sceneHash(sim.scene()));
  writeStringAttribute(root, "command_line", command_line);
  writeScalarAttribute(root, "threads", H5::PredType::NATIVE_INT, sim.threads());
  writeScalarAttribute(root, "seed", H5::PredType::NATIVE_UINT64, sim.scene().seed);
  writeScalarAttribute(root, "initial_liquid_count", H5::PredType::NATIVE_UINT64,
                       static_cast<std::uint64_t>(state.liquid.size()));
  writeScalarAttribute(root, "boundary_count", H5::PredType::NATIVE_UINT64,
                       static_cast<std::uint64_t>(state.boundary.size()));
  // What settling the start lattice did (time.relaxation_time; 0 steps when off).
  writeScalarAttribute(root, "relaxation_steps", H5::PredType::NATIVE_INT64,
                       static_cast<std::int64_t>(sim.relaxation().steps));
  writeScalarAttribute(root, "relaxation_released_energy", H5::PredType::NATIVE_DOUBLE,
                       sim.relaxation().released_energy);
  writeScalarAttribute(root, "relaxation_final_max_acceleration", H5::PredType::NATIVE_DOUBLE,
                       sim.relaxation().final_max_acceleration);
  writeStringAttribute(root, "status", "running");
  writeStringAttribute(root, "message", "");

  impl_->counters = counterNames(state);
  const auto columns = stepRow(StepRecord{}, impl_->counters);
  std::vector<std::string> step_columns;
  for (const auto& c : columns) step_columns.push_back(c.first);
  checkUniqueNames(state, step_columns);

  H5::Group params = f.createGroup("/parameters");
  writeStringAttribute(params, "scene_json", sim.scene().resolved.dump(2));

  H5::Group pipe = f.createGroup("/pipeline");
  std::vector<std::string> names, cols;
  for (const Stage& s : sim.pipeline().stages()) {
    names.push_back(s.name);
    cols.push_back(std::string(columnName(s.column)));
  }
  writeStringListAttribute(pipe, "stage_names", names);
  writeStringListAttribute(pipe, "stage_columns", cols);

  H5::Group boundary = f.createGroup("/boundary");
  writeVec3Dataset(boundary, "positions", state.boundary.position);
  writeVec3Dataset(boundary, "normals", state.boundary.normal);
  writeVectorDataset(boundary, "volume", state.boundary.volume, H5::PredType::NATIVE_DOUBLE);
  writeVectorDataset(boundary, "body", state.boundary.body, H5::PredType::NATIVE_UINT16);

  impl_->frames = f.createGroup("/frames");
  impl_->steps = f.createGroup("/steps");
  for (const auto& c : columns) impl_->columns.emplace_back(impl_->steps, c.first, 1);
  impl_->pending_columns.resize(columns.size());
  impl_->stage_count = names.size();
  impl_->stage_table = std::make_unique<AppendableTable>(impl_->steps, "stage_ms", names.size());
  writeStringListAttribute(impl_->steps, "stage_names", names);
  f.flush(H5F_SCOPE_GLOBAL);
}

void Hdf5Output::reopen(const Simulation& sim, const std::string& command_line) {
  const SimulationState& state = sim.state();
  H5::H5File& f = impl_->file;
  try {
    H5::Group root = f.openGroup("/");
    const std::string format = readStringAttribute(root, "format");
    const std::string variant = readStringAttribute(root, "variant");
    const std::string scene = readStringAttribute(root, "scene_name");
    std::uint64_t boundary = 0;
    root.openAttribute("boundary_count").read(H5::PredType::NATIVE_UINT64, &boundary);
    if (format != "filament-wake-harness/1" || variant != sim.variant() ||
        scene != sim.scene().name || boundary != state.boundary.size())
      throw std::runtime_error("holds another run (format " + format + ", scene " + scene +
                               ", variant " + variant + ", " + std::to_string(boundary) +
                               " boundary particles): give --out a new file");
    requireSameScene(root, f, sim.scene());

    // Everything is checked before anything is changed: a refused file stays as it was.
    impl_->steps = f.openGroup("/steps");
    H5::DataSet step_column = impl_->steps.openDataSet("step");
    hsize_t rows = 0;
    step_column.getSpace().getSimpleExtentDims(&rows);
    std::vector<double> steps(rows);
    if (rows > 0) step_column.read(steps.data(), H5::PredType::NATIVE_DOUBLE);
    const auto keep = static_cast<hsize_t>(
        std::find_if(steps.begin(), steps.end(),
                     [&](double s) { return s > static_cast<double>(state.step); }) -
        steps.begin());
    // The rows must reach the checkpoint's step: a gap would be a file of another run.
    const double last = keep > 0 ? steps[keep - 1] : 0.0;
    if (last != static_cast<double>(state.step))
      throw std::runtime_error(
          "its step table ends at step " + std::to_string(static_cast<long long>(last)) +
          ", the checkpoint is of step " + std::to_string(state.step) + ": give --out a new file");
    const std::size_t stage_count = sim.pipeline().stages().size();
    H5::DataSet stage_ms = impl_->steps.openDataSet("stage_ms");
    H5::DataSpace stage_space = stage_ms.getSpace();
    hsize_t stage_dims[2] = {0, 1};  // a 1-stage table is stored as 1-D
    stage_space.getSimpleExtentDims(stage_dims);
    if (stage_dims[1] != stage_count)
      throw std::runtime_error("has " + std::to_string(stage_dims[1]) + " pipeline stages, " +
                               sim.variant() + " has " + std::to_string(stage_count));

    impl_->counters = counterNames(state);
    const auto columns = stepRow(StepRecord{}, impl_->counters);
    for (const auto& c : columns)
      if (H5Lexists(impl_->steps.getId(), c.first.c_str(), H5P_DEFAULT) <= 0)
        throw std::runtime_error("has no step column " + c.first + ": give --out a new file");
    if (impl_->steps.getNumObjs() != columns.size() + 1)  // + stage_ms
      throw std::runtime_error("has step columns that " + sim.variant() +
                               " does not write: give --out a new file");

    // Frames are numbered in step order: keep the prefix up to the current step.
    impl_->frames = f.openGroup("/frames");
    const hsize_t stored = impl_->frames.getNumObjs();
    std::vector<std::string> drop;
    for (hsize_t k = 0; k < stored; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(k));
      H5::Group g = impl_->frames.openGroup(name);
      std::int64_t step = 0;
      double time = 0;
      g.openAttribute("step").read(H5::PredType::NATIVE_INT64, &step);
      g.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &time);
      if (step > state.step || !drop.empty()) {
        drop.emplace_back(name);
        continue;
      }
      hsize_t dims[2] = {0, 0};
      g.openDataSet("positions").getSpace().getSimpleExtentDims(dims);
      impl_->xdmf.addFrame(name, time, dims[0], /*rewrite=*/false);
      ++impl_->frame_count;
    }

    for (const std::string& name : drop) impl_->frames.unlink(name);
    impl_->xdmf.write();
    for (const auto& c : columns)
      impl_->columns.emplace_back(impl_->steps.openDataSet(c.first), 1, keep);
    impl_->pending_columns.resize(columns.size());
    impl_->stage_count = stage_count;
    impl_->stage_table = std::make_unique<AppendableTable>(stage_ms, stage_count, keep);

    std::string resumes;
    if (root.attrExists("resumes")) {
      resumes = readStringAttribute(root, "resumes");
      root.removeAttr("resumes");
    }
    resumes.append("step ").append(std::to_string(state.step)).append(": ").append(command_line);
    resumes.append("\n");
    writeStringAttribute(root, "resumes", resumes);
    root.removeAttr("status");
    root.removeAttr("message");
    writeStringAttribute(root, "status", "running");
    writeStringAttribute(root, "message", "");
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot append to it (" + e.getDetailMsg() +
                             "): give --out a new file");
  }
  flush();
}

Hdf5Output::~Hdf5Output() {
  if (!impl_) return;
  try {
    flush();
    impl_->file.close();
    impl_->lock.releaseReserve();  // the blocks allocated past the end for a frame to come
  } catch (...) {
    // A destructor must not throw; the file stays as of the last successful flush.
  }
}

void Hdf5Output::writeFrame(const Simulation& sim) {
  const SimulationState& state = sim.state();
  const LiquidParticles& fl = state.liquid;
  std::vector<std::uint32_t> order(fl.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return fl.id[a] < fl.id[b]; });
  // The variant's element groups' columns (copies), built once: sized for the room, then written.
  const std::vector<ElementGroup>& groups = state.fields.groups();
  std::vector<std::vector<NamedColumn>> group_columns;
  for (const ElementGroup& group : groups) group_columns.push_back(group.columns(state));
  // Room for this frame before anything of it is written: HDF5 cannot recover from a write that
  // fails midway (a flush cut short leaves a superblock whose end lies past the data, and the
  // whole file is refused), so a disk that cannot take the frame stops the run here, with the
  // file whole and room left for its status.
  const std::string full = impl_->lock.reserve(
      impl_->hdf5Size(), impl_->bytesOfNextFrame(state, sim.hasMovingBoundary(), group_columns));
  if (!full.empty())
    throw std::runtime_error("the output cannot take the next frame (" + full + "); the " +
                             std::to_string(impl_->frame_count) +
                             " frames written before it are intact");
  char name[32];
  std::snprintf(name, sizeof name, "%06d", impl_->frame_count);
  // Written as an anonymous group, linked into /frames once its data is flushed, and listed in
  // the sidecar after that: a write that fails midway (disk full) leaves no frame listed in
  // either that cannot be read.
  const hid_t id = H5Gcreate_anon(impl_->file.getId(), H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw H5::GroupIException("Hdf5Output::writeFrame", "H5Gcreate_anon failed");
  H5::Group g(id);
  if (H5Iget_ref(id) > 1) H5Idec_ref(id);  // the wrapper holds its own reference
  writeScalarAttribute(g, "time", H5::PredType::NATIVE_DOUBLE, state.time);
  writeScalarAttribute(g, "step", H5::PredType::NATIVE_INT64, state.step);
  // Every declared per-frame field of the liquid, rows sorted by particle id.
  LiquidParticles::forEachColumn(fl, [&](const FieldInfo& info, const auto& column) {
    if (!info.has(kPerFrame)) return;
    std::remove_cvref_t<decltype(column)> sorted(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = column[order[k]];
    writeField(g, info, sorted);
  });
  writeScalarAttribute(g, "liquid_inside_obstacles", H5::PredType::NATIVE_UINT64,
                       static_cast<std::uint64_t>(sim.liquidInsideObstacles()));
  if (sim.hasMovingBoundary()) {
    writeVec3Dataset(g, "boundary_positions", state.boundary.position);
    writeVec3Dataset(g, "boundary_velocities", state.boundary.velocity);
  }
  // The attributes the variant and the scene's sections declared (e.g. the wake region's corners).
  for (const FrameAttribute& a : state.fields.frameAttributes())
    if (const std::vector<double> values = a.value(state); !values.empty())
      writeArrayAttribute(g, std::string(a.info.name), values);
  // The variant's element groups, as it declared them.
  for (std::size_t k = 0; k < groups.size(); ++k) {
    H5::Group target = groups[k].name.empty() ? g : g.createGroup(groups[k].name);
    for (const NamedColumn& c : group_columns[k])
      if (c.info.has(kPerFrame))
        std::visit([&](const auto& values) { writeField(target, c.info, values); }, c.values);
  }
  flush();
  if (H5Olink(g.getId(), impl_->frames.getId(), name, H5P_DEFAULT, H5P_DEFAULT) < 0)
    throw H5::GroupIException("Hdf5Output::writeFrame", "H5Olink failed");
  impl_->file.flush(H5F_SCOPE_GLOBAL);
  impl_->xdmf.addFrame(name, state.time, fl.size());
  ++impl_->frame_count;
}

void Hdf5Output::appendStep(const StepRecord& r) {
  const auto row = stepRow(r, impl_->counters);
  for (std::size_t c = 0; c < row.size(); ++c) impl_->pending_columns[c].push_back(row[c].second);
  std::vector<double> stages = r.stage_ms;
  stages.resize(impl_->stage_count, 0.0);
  impl_->pending_stages.insert(impl_->pending_stages.end(), stages.begin(), stages.end());
}

void Hdf5Output::flush() {
  for (std::size_t c = 0; c < impl_->columns.size(); ++c) {
    impl_->columns[c].append(impl_->pending_columns[c]);
    impl_->pending_columns[c].clear();
  }
  impl_->stage_table->append(impl_->pending_stages);
  impl_->pending_stages.clear();
  impl_->file.flush(H5F_SCOPE_GLOBAL);
}

void Hdf5Output::setStatus(const std::string& status, const std::string& message) {
  H5::Group root = impl_->file.openGroup("/");
  root.removeAttr("status");
  root.removeAttr("message");
  writeStringAttribute(root, "status", status);
  writeStringAttribute(root, "message", message);
  flush();
}

int Hdf5Output::frameCount() const {
  return impl_->frame_count;
}
const std::string& Hdf5Output::path() const {
  return impl_->path;
}

}  // namespace wake
