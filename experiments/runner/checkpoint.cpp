#include "runner/checkpoint.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>
#include <variant>

#include "runner/simulation.h"

namespace wake {
namespace {

constexpr char kMagic[8] = {'W', 'A', 'K', 'E', 'C', 'K', 'P', 'T'};
// 2: wake synthesis state, 3: micro-rotation, 4: declared fields stored by name
constexpr std::uint32_t kVersion = 4;
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr std::size_t kHeaderSize = sizeof kMagic + 2 * sizeof(std::uint32_t) + 2 * 8;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

// A stored column's type tag is its Column alternative's index, so the format fixes their order.
static_assert(std::is_same_v<std::variant_alternative_t<0, Column>, std::vector<double>>);
static_assert(std::is_same_v<std::variant_alternative_t<1, Column>, std::vector<Vec3>>);
static_assert(std::is_same_v<std::variant_alternative_t<2, Column>, std::vector<std::uint8_t>>);
static_assert(std::is_same_v<std::variant_alternative_t<3, Column>, std::vector<std::uint32_t>>);
static_assert(std::is_same_v<std::variant_alternative_t<4, Column>, std::vector<std::uint64_t>>);
static_assert(std::variant_size_v<Column> == 5);

// Appends trivially copyable values and arrays of them to a byte string.
class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void putArray(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  // Name, value type (the Column alternative) and values.
  void putColumn(const StoredColumn& c) {
    putString(c.name);
    put<std::uint8_t>(static_cast<std::uint8_t>(c.values.index()));
    std::visit([&](const auto& v) { putArray(v); }, c.values);
  }
  void putColumns(const std::vector<StoredColumn>& columns) {
    put<std::uint64_t>(columns.size());
    for (const StoredColumn& c : columns) putColumn(c);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what ByteWriter wrote; every read is bounds-checked, so a damaged file is an error.
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}

  template <class T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  template <class T>
  std::vector<T> getArray() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - offset_) / sizeof(T)) fail("an array runs past the end");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() - offset_) fail("a string runs past the end");
    return std::string(take(n), n);
  }
  StoredColumn getColumn() {
    StoredColumn c;
    c.name = getString();
    switch (get<std::uint8_t>()) {
      case 0:
        c.values = getArray<double>();
        break;
      case 1:
        c.values = getArray<Vec3>();
        break;
      case 2:
        c.values = getArray<std::uint8_t>();
        break;
      case 3:
        c.values = getArray<std::uint32_t>();
        break;
      case 4:
        c.values = getArray<std::uint64_t>();
        break;
      default:
        fail("column '" + c.name + "' has an unknown value type");
    }
    return c;
  }
  std::vector<StoredColumn> getColumns() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() - offset_) fail("a column count runs past the end");
    std::vector<StoredColumn> columns;
    for (std::uint64_t k = 0; k < n; ++k) columns.push_back(getColumn());
    return columns;
  }
  bool atEnd() const { return offset_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(path_ + ": damaged checkpoint: " + what);
  }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - offset_) fail("truncated payload");
    const char* p = bytes_.data() + offset_;
    offset_ += n;
    return p;
  }
  const std::string& bytes_;
  std::string path_;
  std::size_t offset_ = 0;
};

std::string payloadOf(const Checkpoint& c) {
  ByteWriter w;
  w.putString(c.scene_document);
  w.putString(c.scene_origin);
  w.putString(c.variant);
  w.put<std::int32_t>(c.threads);
  w.put(c.output_interval);
  w.put(c.next_output);
  w.put(c.step);
  w.put(c.time);
  w.put(c.dt);
  w.put(c.stats);
  w.putColumns(c.liquid);
  w.putArray(c.boundary_position);
  w.putArray(c.boundary_velocity);
  w.putArray(c.boundary_volume);
  w.putArray(c.boundary_psi);
  w.put<std::uint8_t>(c.channel ? 1 : 0);
  if (c.channel) {
    const ChannelFlow& ch = *c.channel;
    w.put(ch.speed);
    w.put(ch.inflow_x);
    w.put(ch.buffer_length);
    w.put(ch.outflow_x);
    w.putArray(ch.layer_y);
    w.putArray(ch.layer_z);
    w.putArray(ch.layer_density);
    w.put(ch.newest_layer_x);
    w.put(ch.next_id);
    w.put(ch.injected);
    w.put(ch.removed);
  }
  w.put<std::uint64_t>(c.groups.size());
  for (const StoredGroup& g : c.groups) {
    w.putString(g.name);
    w.putColumns(g.columns);
  }
  return w.bytes();
}

Checkpoint checkpointOf(const std::string& payload, const std::string& path) {
  ByteReader r(payload, path);
  Checkpoint c;
  c.scene_document = r.getString();
  c.scene_origin = r.getString();
  c.variant = r.getString();
  c.threads = r.get<std::int32_t>();
  c.output_interval = r.get<double>();
  c.next_output = r.get<double>();
  c.step = r.get<std::int64_t>();
  c.time = r.get<double>();
  c.dt = r.get<double>();
  c.stats = r.get<StepStatistics>();
  c.liquid = r.getColumns();
  for (const StoredColumn& col : c.liquid)
    if (rowsOf(col.values) != rowsOf(c.liquid.front().values))
      r.fail("liquid arrays of different lengths");
  c.boundary_position = r.getArray<Vec3>();
  c.boundary_velocity = r.getArray<Vec3>();
  c.boundary_volume = r.getArray<double>();
  c.boundary_psi = r.getArray<double>();
  const std::size_t b = c.boundary_position.size();
  if (c.boundary_velocity.size() != b || c.boundary_volume.size() != b ||
      c.boundary_psi.size() != b)
    r.fail("boundary arrays of different lengths");
  if (r.get<std::uint8_t>()) {
    ChannelFlow ch;
    ch.speed = r.get<double>();
    ch.inflow_x = r.get<double>();
    ch.buffer_length = r.get<double>();
    ch.outflow_x = r.get<double>();
    ch.layer_y = r.getArray<double>();
    ch.layer_z = r.getArray<double>();
    ch.layer_density = r.getArray<double>();
    ch.newest_layer_x = r.get<double>();
    ch.next_id = r.get<std::uint32_t>();
    ch.injected = r.get<std::uint64_t>();
    ch.removed = r.get<std::uint64_t>();
    c.channel = std::move(ch);
  }
  const auto groups = r.get<std::uint64_t>();
  if (groups > payload.size()) r.fail("a group count runs past the end");
  for (std::uint64_t k = 0; k < groups; ++k) {
    StoredGroup g;
    g.name = r.getString();
    g.columns = r.getColumns();
    c.groups.push_back(std::move(g));
  }
  if (!r.atEnd()) r.fail("bytes after the last field");
  return c;
}

// A checkpoint with a good hash can still hold values no run has (written by another tool, or
// edited and re-hashed): the run loop would start from them, so each is checked.
void requireUsableValues(const Checkpoint& c, const std::string& path) {
  auto refuse = [&](const std::string& what, double value, const std::string& allowed) {
    char v[64];
    std::snprintf(v, sizeof v, "%.17g", value);
    throw CheckpointError(path + ": unusable checkpoint: " + what + " = " + v +
                          " (allowed: " + allowed + ")");
  };
  if (!(c.threads >= 1 && c.threads <= kMaxThreads))
    refuse("threads", c.threads, "an integer in [1, " + std::to_string(kMaxThreads) + "]");
  if (c.step < 0) refuse("step", static_cast<double>(c.step), "an integer in [0, inf)");
  if (!(std::isfinite(c.time) && c.time >= 0.0)) refuse("time", c.time, "[0, inf) s");
  if (!(std::isfinite(c.dt) && c.dt >= 0.0)) refuse("dt", c.dt, "[0, inf) s");
  if (!(std::isfinite(c.output_interval) && c.output_interval > 0.0))
    refuse("output interval", c.output_interval, "(0, inf) s");
  if (!(std::isfinite(c.next_output) && c.next_output >= 0.0))
    refuse("next frame time", c.next_output, "[0, inf) s");
}

}  // namespace

Checkpoint makeCheckpoint(const Simulation& sim, double output_interval, double next_output) {
  const SimulationState& s = sim.state();
  Checkpoint c;
  c.scene_document = sim.scene().document.dump();
  c.scene_origin = sim.scene().file;
  // A relative scene path is made absolute, so a resume from another folder finds its meshes.
  std::error_code ec;
  if (!c.scene_origin.empty() && std::filesystem::exists(c.scene_origin, ec))
    c.scene_origin = std::filesystem::absolute(c.scene_origin, ec).string();
  c.variant = sim.variant();
  c.threads = sim.threads();
  c.output_interval = output_interval;
  c.next_output = next_output;
  c.step = s.step;
  c.time = s.time;
  c.dt = s.dt;
  c.stats = s.stats;
  LiquidParticles::forEachColumn(s.liquid, [&](const FieldInfo& info, const auto& column) {
    if (info.has(kInCheckpoint)) c.liquid.push_back({std::string(info.name), column});
  });
  c.boundary_position = s.boundary.position;
  c.boundary_velocity = s.boundary.velocity;
  c.boundary_volume = s.boundary.volume;
  c.boundary_psi = s.boundary.psi;
  c.channel = s.channel;
  for (const ElementGroup& group : s.fields.groups()) {
    if (!group.restore) continue;
    StoredGroup g{group.name, {}};
    for (NamedColumn& col : group.columns(s))
      if (col.info.has(kInCheckpoint))
        g.columns.push_back({std::string(col.info.name), std::move(col.values)});
    c.groups.push_back(std::move(g));
  }
  return c;
}

namespace {

void writeAndRename(const std::string& path, const std::string& tmp, const Checkpoint& c) {
  const std::string payload = payloadOf(c);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot be opened for writing");
    ByteWriter header;
    for (const char ch : kMagic) header.put(ch);
    header.put(kVersion);
    header.put(kByteOrderMark);
    header.put<std::uint64_t>(payload.size());
    header.put<std::uint64_t>(fnv1a(payload));
    out.write(header.bytes().data(), static_cast<std::streamsize>(header.bytes().size()));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    out.flush();
    if (!out) throw std::runtime_error(tmp + ": write failed (disk full?)");
  }
  // rename() replaces the old checkpoint atomically on POSIX file systems.
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot rename " + tmp + " over it (" + std::strerror(errno) +
                             ")");
}

}  // namespace

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
  const std::string tmp = path + ".tmp";
  try {
    writeAndRename(path, tmp, c);
  } catch (...) {
    // A failed write leaves the previous checkpoint, and no half-written file beside it.
    std::error_code ec;
    if (std::filesystem::is_regular_file(tmp, ec)) std::filesystem::remove(tmp, ec);
    throw;
  }
}

Checkpoint readCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot be opened for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(path + ": not a wake-run checkpoint");
  ByteReader header(bytes, path);
  for (std::size_t k = 0; k < sizeof kMagic; ++k) header.get<char>();
  const auto version = header.get<std::uint32_t>();
  const auto mark = header.get<std::uint32_t>();
  const auto size = header.get<std::uint64_t>();
  const auto hash = header.get<std::uint64_t>();
  if (version != kVersion)
    throw CheckpointError(path + ": checkpoint format " + std::to_string(version) +
                          ", this wake-run reads format " + std::to_string(kVersion));
  if (mark != kByteOrderMark)
    throw CheckpointError(path + ": written on a machine of another byte order");
  if (size != bytes.size() - kHeaderSize)
    throw CheckpointError(path + ": damaged checkpoint: payload of " +
                          std::to_string(bytes.size() - kHeaderSize) + " bytes, header says " +
                          std::to_string(size));
  const std::string payload = bytes.substr(kHeaderSize);
  if (fnv1a(payload) != hash) throw CheckpointError(path + ": damaged checkpoint: hash mismatch");
  Checkpoint c = checkpointOf(payload, path);
  requireUsableValues(c, path);
  return c;
}

void restoreCheckpoint(const Checkpoint& c, SimulationState& state) {
  if (c.boundary_position.size() != state.boundary.size())
    throw CheckpointError("the checkpoint has " + std::to_string(c.boundary_position.size()) +
                          " boundary particles, its scene builds " +
                          std::to_string(state.boundary.size()));
  if (c.channel.has_value() != state.channel.has_value())
    throw CheckpointError("the checkpoint and its scene disagree on the open channel");
  // Restored into a copy: a field or group that does not fit leaves `state` as it was.
  SimulationState next = state;
  next.step = c.step;
  next.time = c.time;
  next.dt = c.dt;
  next.stats = c.stats;
  const std::size_t n = c.liquid.empty() ? 0 : rowsOf(c.liquid.front().values);
  std::size_t declared = 0;
  LiquidParticles::forEachColumn(next.liquid, [&](const FieldInfo& info, auto& column) {
    using T = typename std::remove_cvref_t<decltype(column)>::value_type;
    if (!info.has(kInCheckpoint)) {
      column.assign(n, T{});  // a field the checkpoint need not hold starts from zero
      return;
    }
    ++declared;
    try {
      column = c.liquidColumn<T>(info.name);
    } catch (const std::invalid_argument& e) {
      throw CheckpointError("the checkpoint does not fit variant " + c.variant +
                            ": liquid field '" + std::string(info.name) + "': " + e.what());
    }
  });
  if (declared != c.liquid.size())
    throw CheckpointError("the checkpoint holds " + std::to_string(c.liquid.size()) +
                          " liquid fields, variant " + c.variant + " declares " +
                          std::to_string(declared));
  next.boundary.position = c.boundary_position;
  next.boundary.velocity = c.boundary_velocity;
  next.boundary.volume = c.boundary_volume;
  next.boundary.psi = c.boundary_psi;
  next.channel = c.channel;
  std::size_t groups = 0;
  for (const ElementGroup& group : state.fields.groups()) {
    if (!group.restore) continue;
    ++groups;
    const StoredGroup* stored = c.group(group.name);
    if (!stored) throw CheckpointError("the checkpoint has no element group '" + group.name + "'");
    try {
      group.restore(next, stored->columns);
    } catch (const std::invalid_argument& e) {
      throw CheckpointError("damaged checkpoint: element group '" + group.name + "': " + e.what());
    }
  }
  if (groups != c.groups.size())
    throw CheckpointError("the checkpoint holds " + std::to_string(c.groups.size()) +
                          " element groups, variant " + c.variant + " declares " +
                          std::to_string(groups));
  state = std::move(next);
  // The boundary grid was built for the initial positions: rebuild it before the first step.
  state.boundary_moved = true;
}

}  // namespace wake
