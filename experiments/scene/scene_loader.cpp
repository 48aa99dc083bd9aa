#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "scene/json_reader.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"

namespace wake {
namespace {

void readFluid(JsonReader r, SphParameters& p) {
  p.rest_density = r.number("rest_density", p.rest_density, Range::positive());
  p.gravity = r.vec3("gravity", p.gravity);
  p.speed_of_sound = r.number("speed_of_sound", p.speed_of_sound, Range::positive());
  p.tait_exponent = r.number("tait_exponent", p.tait_exponent, Range::closed(1.0, 10.0));
  p.viscosity_alpha = r.number("viscosity_alpha", p.viscosity_alpha, Range::closed(0.0, 10.0));
  p.boundary_viscosity_alpha =
      r.number("boundary_viscosity_alpha", p.boundary_viscosity_alpha, Range::closed(0.0, 10.0));
  p.clamp_negative_pressure = r.boolean("clamp_negative_pressure", p.clamp_negative_pressure);
  p.dynamic_viscosity = r.number("dynamic_viscosity", p.dynamic_viscosity, Range::positive());
  p.viscosity_on_induced = r.boolean("viscosity_on_induced", p.viscosity_on_induced);
  p.viscosity_model =
      r.choice("viscosity_model", "artificial", {"artificial", "laminar"}) == "laminar"
          ? ViscosityModel::kLaminar
          : ViscosityModel::kArtificial;
  p.no_slip_walls = r.boolean("no_slip_walls", p.no_slip_walls);
  const std::string bp = r.choice("boundary_pressure", "ghost", {"ghost", "mirrored", "akinci"});
  p.boundary_pressure = bp == "mirrored" ? BoundaryPressure::kMirrored
                        : bp == "akinci" ? BoundaryPressure::kAkinci
                                         : BoundaryPressure::kGhost;
  p.pressure_reference =
      r.choice("pressure_reference", "absolute", {"absolute", "hydrostatic"}) == "hydrostatic"
          ? PressureReference::kHydrostatic
          : PressureReference::kAbsolute;
  // Resolved against the tank and the liquid blocks in resolveHydrostaticReference.
  p.still_surface_z = r.has("still_surface_z") ? r.number("still_surface_z", 0.0)
                                               : std::numeric_limits<double>::quiet_NaN();
  r.rejectUnknownKeys();
}

void readDiscretisation(JsonReader r, SceneConfig& s) {
  s.sph.support_radius = r.requiredNumber("support_radius", Range::positive());
  s.sph.spacing =
      r.number("spacing", 0.5 * s.sph.support_radius, {0.0, s.sph.support_radius, true, true});
  s.sph.kernel_shape =
      r.choice("kernel", "cubic_spline", {"cubic_spline", "wendland_c2"}) == "wendland_c2"
          ? KernelShape::kWendlandC2
          : KernelShape::kCubicSpline;
  s.sph.precision = r.choice("precision", "double", {"double", "float"}) == "float"
                        ? Precision::kFloat
                        : Precision::kDouble;
  s.resort_interval =
      static_cast<int>(r.integer("resort_interval", s.resort_interval, Range::closed(0, 1e6)));
  // Up to a quarter spacing: lattice sites half a spacing from a block's faces stay inside it.
  s.start_jitter = r.number("start_jitter", s.start_jitter, Range::closed(0.0, 0.25));
  r.rejectUnknownKeys();
}

void readTime(JsonReader r, SceneConfig& s) {
  TimeStepParameters& t = s.time_step;
  // A step or frame interval below the smallest step never brings the run to its end.
  const Range step{minimumTimeStep(s.sph), std::numeric_limits<double>::infinity(), false, true};
  t.adaptive = r.choice("mode", "adaptive", {"adaptive", "fixed"}) == "adaptive";
  t.fixed_dt = r.number("dt", t.fixed_dt, step);
  t.cfl = r.number("cfl", t.cfl, {0.0, 1.0, true, false});
  t.force_factor = r.number("force_factor", t.force_factor, {0.0, 1.0, true, false});
  t.max_dt = r.number("max_dt", t.max_dt, step);
  s.end_time = r.number("end_time", s.end_time, Range::positive());
  s.output_interval = r.number("output_interval", s.output_interval, step);
  if (!(s.end_time + s.output_interval > s.end_time)) {
    std::ostringstream msg;
    msg << "must advance the clock at time.end_time = " << s.end_time
        << " s (allowed: end_time + interval > end_time), got " << s.output_interval;
    r.fail("output_interval", msg.str());
  }
  s.relaxation_time = r.number("relaxation_time", s.relaxation_time, Range::closed(0.0, 100.0));
  s.relaxation_damping =
      r.number("relaxation_damping", s.relaxation_damping, {0.0, 1000.0, true, false});
  r.rejectUnknownKeys();
}

void readFaults(JsonReader r, FaultLimits& f) {
  f.max_density_ratio =
      r.number("max_density_ratio", f.max_density_ratio, {1.0, 100.0, true, false});
  f.max_speed = r.number("max_speed", f.max_speed, Range::nonNegative());
  r.rejectUnknownKeys();
}

// A section a variant declares (core/scene_section.h): every declared key read with its type and
// range or choices (a key with a derived default only when given; a renamed key under its old
// name too, with a notice), unknown keys refused, then the struct built with its derived defaults
// and kept in the scene's parameters; the resolved scene records what the struct holds. Read
// after the obstacles: derived defaults may depend on them (the wake's d0 on their spacing).
void readDeclaredSection(JsonReader r, const SceneSection& section, SceneConfig& s) {
  using Kind = SectionParameter::Kind;
  SectionValues values;
  for (const SectionParameter& p : section.parameters) {
    if (!p.old_name.empty()) r.acceptOldName(p.old_name, p.name, s.notices);
    if (r.gives(p.name)) values.given.insert(p.name);
    if (!p.derived_default.empty() && !values.has(p.name)) continue;
    switch (p.kind) {
      case Kind::kNumber:
        values.numbers[p.name] = r.number(p.name, p.default_number, p.range);
        break;
      case Kind::kInteger:
        values.numbers[p.name] = static_cast<double>(
            r.integer(p.name, static_cast<long long>(p.default_number), p.range));
        break;
      case Kind::kBoolean:
        values.booleans[p.name] = r.boolean(p.name, p.default_boolean);
        break;
      case Kind::kChoice:
        values.choices[p.name] = r.choice(p.name, p.default_choice, p.choices);
        break;
    }
  }
  r.rejectUnknownKeys();
  const double obstacle_spacing = s.obstacles.empty() ? s.sph.spacing : s.obstacles[0].spacing;
  SectionValues held;
  try {
    held = section.store(values, {s.sph, obstacle_spacing, s.flow_velocity}, s.parameters);
  } catch (const SectionError& e) {
    r.fail(e.key, e.what());
  }
  nlohmann::json& resolved = s.resolved[section.name];
  for (const SectionParameter& p : section.parameters) {
    if (p.kind == Kind::kInteger)
      resolved[p.name] = static_cast<long long>(held.numbers.at(p.name));
    else if (p.kind == Kind::kNumber)
      resolved[p.name] = held.numbers.at(p.name);
    else if (p.kind == Kind::kBoolean)
      resolved[p.name] = held.booleans.at(p.name);
    else
      resolved[p.name] = held.choices.at(p.name);
  }
}

void requireOrdered(const JsonReader& r, const std::string& key, const Vec3& lo, const Vec3& hi) {
  for (int a = 0; a < 3; ++a)
    if (!(hi[a] > lo[a]))
      r.fail(key, "max must exceed min on every axis (axis " + std::to_string(a) + ": " +
                      std::to_string(lo[a]) + " >= " + std::to_string(hi[a]) + ")");
}

// "[x0, x1] x [y0, y1] x [z0, z1]" for messages.
std::string boxText(const Vec3& lo, const Vec3& hi) {
  std::ostringstream out;
  for (int a = 0; a < 3; ++a) out << (a ? " x [" : "[") << lo[a] << ", " << hi[a] << "]";
  return out.str();
}

// tank.open_faces' names, indexed by Tank::Face.
const std::vector<std::string> kFaceNames = {"x-", "x+", "y-", "y+", "z-", "z+"};

void readTank(JsonReader r, SceneConfig& s) {
  s.tank.min = r.requiredVec3("min");
  s.tank.max = r.requiredVec3("max");
  requireOrdered(r, "max", s.tank.min, s.tank.max);
  s.tank.wall_layers =
      static_cast<int>(r.integer("wall_layers", s.tank.wall_layers, Range::closed(1, 5)));
  const std::vector<std::string> open = r.choiceList("open_faces", {"z+"}, kFaceNames);
  for (std::size_t f = 0; f < kFaceNames.size(); ++f)
    s.tank.open[f] = std::find(open.begin(), open.end(), kFaceNames[f]) != open.end();
  s.tank.akinci_volumes = r.choice("wall_volume", "lattice", {"lattice", "akinci"}) == "akinci";
  const double headroom = r.number("headroom", 0.0, Range::nonNegative());
  r.rejectUnknownKeys();
  // Liquid may sit inside the walls' thickness (a shallow penetration is not an escape) and up to
  // `headroom` above the tank top.
  const double wall = s.tank.wall_layers * s.sph.spacing;
  s.domain = {s.tank.min - Vec3{wall, wall, wall}, s.tank.max + Vec3{wall, wall, wall + headroom}};
}

void readLiquidBlocks(JsonReader& top, SceneConfig& s) {
  std::vector<JsonReader> blocks = top.childArray("liquid_blocks");
  if (blocks.empty()) top.fail("liquid_blocks", "is required: a non-empty array of {min, max}");
  for (JsonReader& r : blocks) {
    LiquidBlock b{r.requiredVec3("min"), r.requiredVec3("max"), r.vec3("velocity", {}),
                  r.boolean("hydrostatic", false)};
    requireOrdered(r, "max", b.min, b.max);
    for (int a = 0; a < 3; ++a)
      if (b.min[a] < s.tank.min[a] || b.max[a] > s.tank.max[a])
        r.fail("min", "the block " + boxText(b.min, b.max) +
                          " must lie inside the tank's inner box " +
                          boxText(s.tank.min, s.tank.max));
    r.rejectUnknownKeys();
    s.liquid_blocks.push_back(b);
  }
}

// `times` gets the times at which the path turns (its waypoints), where a piecewise-linear path
// reaches its extremes.
PrescribedPath readMotion(JsonReader r, std::vector<double>& times) {
  const std::string type = r.choice("type", "static", {"static", "constant_velocity", "path"});
  PrescribedPath path = PrescribedPath::rest();
  if (type == "constant_velocity")
    path = PrescribedPath::constantVelocity(r.requiredVec3("velocity"));
  if (type == "path") {
    std::vector<PrescribedPath::Waypoint> points;
    for (JsonReader& w : r.childArray("waypoints")) {
      points.push_back({w.requiredNumber("time", Range::nonNegative()), w.requiredVec3("offset")});
      times.push_back(points.back().time);
      w.rejectUnknownKeys();
    }
    try {
      path = PrescribedPath::piecewiseLinear(std::move(points));
    } catch (const std::invalid_argument& e) {
      r.fail("waypoints", e.what());
    }
  }
  r.rejectUnknownKeys();
  return path;
}

// Mesh files are found relative to the scene file; "bunny" names the Stanford bunny that the
// build extracts from Debian's libcgal-demo.
std::string resolveMesh(const JsonReader& r, const std::string& file) {
  if (file == "bunny") return WAKE_BUNNY_MESH;
  const std::filesystem::path p(file);
  if (p.is_absolute()) return file;
  return (std::filesystem::path(r.file()).parent_path() / p).string();
}

// A cylinder's footprint must stay inside the tank's walls (in x and y; it may stand out of the
// top) wherever its path takes it up to time.end_time: a body through a wall is no scene.
void requireCylinderInside(const JsonReader& r, const ObstacleConfig& o,
                           const std::vector<double>& times, const SceneConfig& s) {
  for (const double t : times) {
    if (t > s.end_time) continue;
    const Vec3 c = o.placement.translation + o.path.offset(t);
    for (int a = 0; a < 2; ++a) {
      if (c[a] - o.radius >= s.tank.min[a] && c[a] + o.radius <= s.tank.max[a]) continue;
      std::ostringstream msg;
      msg << "the cylinder (axis at " << (a ? "y" : "x") << " = " << c[a] << " m at t = " << t
          << " s, radius " << o.radius << " m) must stay inside the tank's inner box "
          << boxText(s.tank.min, s.tank.max) << " until time.end_time = " << s.end_time << " s";
      r.fail(squaredNorm(o.path.offset(t)) > 0.0 ? "motion" : "radius", msg.str());
    }
  }
}

void readObstacles(JsonReader& top, SceneConfig& s) {
  for (JsonReader& r : top.childArray("obstacles")) {
    ObstacleConfig o;
    o.name = r.string("name", "obstacle" + std::to_string(s.obstacles.size() + 1));
    o.shape = r.choice("shape", "cylinder", {"cylinder", "mesh"});
    if (o.shape == "cylinder") {
      o.radius = r.requiredNumber("radius", Range::positive());
      o.height = r.requiredNumber("height", Range::positive());
      o.segments = static_cast<int>(r.integer("segments", 128, Range::closed(8, 100000)));
    } else {
      o.mesh_file = resolveMesh(r, r.string("file", ""));
      // The error_code overload: the throwing one ends the program on a name too long for the
      // file system (found by the scene-parser fuzzer).
      std::error_code ec;
      if (o.mesh_file.empty() || !std::filesystem::is_regular_file(o.mesh_file, ec))
        r.fail("file", "mesh file '" + o.mesh_file + "' does not exist or is not a file" +
                           (ec ? " (" + ec.message() + ")" : ""));
      o.placement.y_up = r.boolean("y_up", false);
      o.placement.centre_base = r.boolean("centre_base", true);
      o.placement.scale = r.number("scale", 1.0, Range::positive());
      o.placement.rotation_z = r.number("rotation_z_degrees", 0.0, Range::closed(-360, 360)) *
                               3.14159265358979323846 / 180.0;
    }
    o.placement.translation = r.requiredVec3("position");
    o.spacing = r.number("spacing", s.sph.spacing, {0.0, s.sph.support_radius, true, true});
    std::vector<double> turns = {0.0, s.end_time};
    o.path = readMotion(r.child("motion"), turns);
    r.rejectUnknownKeys();
    for (int a = 0; a < 3; ++a)
      if (o.placement.translation[a] < s.tank.min[a] || o.placement.translation[a] > s.tank.max[a])
        r.fail("position", "the obstacle must be placed inside the tank's inner box " +
                               boxText(s.tank.min, s.tank.max));
    if (o.shape == "cylinder") requireCylinderInside(r, o, turns, s);
    s.obstacles.push_back(std::move(o));
  }
}

void readChannel(JsonReader r, SceneConfig& s) {
  ChannelConfig c;
  c.speed = r.requiredNumber("speed", Range::positive());
  c.buffer_length = r.number("buffer_length", 4 * s.sph.spacing, Range::positive());
  c.outflow_x = r.number("outflow_x", s.tank.max.x - s.sph.support_radius,
                         {s.tank.min.x + c.buffer_length, s.tank.max.x, true, false});
  c.depth = r.requiredNumber("depth", {0.0, s.tank.max.z - s.tank.min.z, true, false});
  r.rejectUnknownKeys();
  if (!s.tank.open[Tank::kXMin] || !s.tank.open[Tank::kXMax])
    r.fail("speed", "a channel needs tank.open_faces to contain \"x-\" and \"x+\"");
  s.channel = c;
  s.flow_velocity = {c.speed, 0.0, 0.0};
}

// Whether anything drives the liquid past a body: a channel, a moving obstacle or a liquid block
// that starts in motion. Without, the scene is still water and its surface stays where it starts.
bool drivesFlow(const SceneConfig& s) {
  if (s.channel) return true;
  for (const ObstacleConfig& o : s.obstacles)
    if (o.path.moves()) return true;
  for (const LiquidBlock& b : s.liquid_blocks)
    if (squaredNorm(b.velocity) > 0.0) return true;
  return false;
}

// fluid.pressure_reference "hydrostatic" needs gravity along -z, and a level inside the tank:
// fluid.still_surface_z. Its default depends on whether the surface moves:
// - a scene that drives flow past a body: one support radius below the top of the highest
//   liquid block (not below the floor), so that no particle whose support reaches the still
//   surface sees the reference. Where p_ref > 0 at a free surface that a wake lowers, the
//   negative p - p_ref of a particle with half its support empty pulls it into the liquid and
//   the trough behind the body deepens.
// - still water: the top of the highest liquid block, the still surface itself, so that the
//   pair sums see no background pressure anywhere and no kink of p_ref inside the liquid (the
//   quick cylinder at rest at alpha 0.01 with 1 s of settling: 0.13 m/s after 1 s, 0.86 m/s at
//   the lower level; docs/robustness.md "Still water at low viscosity").
void resolveHydrostaticReference(SceneConfig& s) {
  SphParameters& p = s.sph;
  nlohmann::json& fluid = s.resolved["fluid"];
  if (p.pressure_reference != PressureReference::kHydrostatic) {
    if (!std::isnan(p.still_surface_z))
      throw SceneError(s.file, "fluid.still_surface_z",
                       "is only used with fluid.pressure_reference \"hydrostatic\"");
    fluid.erase("still_surface_z");
    p.still_surface_z = 0.0;
    return;
  }
  if (p.gravity.x != 0.0 || p.gravity.y != 0.0 || !(p.gravity.z < 0.0))
    throw SceneError(s.file, "fluid.pressure_reference",
                     "\"hydrostatic\" needs fluid.gravity along -z, (0, 0, g) with g < 0");
  if (std::isnan(p.still_surface_z)) {  // readLiquidBlocks requires at least one block
    double top = -std::numeric_limits<double>::infinity();
    for (const LiquidBlock& b : s.liquid_blocks) top = std::max(top, b.max.z);
    p.still_surface_z = drivesFlow(s) ? std::max(top - p.support_radius, s.tank.min.z) : top;
  }
  if (!(p.still_surface_z >= s.tank.min.z && p.still_surface_z <= s.tank.max.z))
    throw SceneError(s.file, "fluid.still_surface_z",
                     "must lie in the tank's height range [" + std::to_string(s.tank.min.z) + ", " +
                         std::to_string(s.tank.max.z) + "] m");
  fluid["still_surface_z"] = p.still_surface_z;
}

// The liquid blocks' and the tank walls' particle counts follow from the spacing: estimated here
// (as fillLiquidBlock and sampleTankWalls will count), before anything is allocated.
void requireParticleBudget(const SceneConfig& s) {
  const double sp = s.sph.spacing;
  double liquid = 0.0;
  for (const LiquidBlock& b : s.liquid_blocks) {
    double n = 1.0;
    for (int a = 0; a < 3; ++a) n *= std::max(0.0, std::floor((b.max[a] - b.min[a]) / sp + 1e-9));
    liquid += n;
  }
  double inner = 1.0, outer = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double n = std::max(1.0, std::round((s.tank.max[a] - s.tank.min[a]) / sp));
    const int walls = (s.tank.open[2 * a] ? 0 : 1) + (s.tank.open[2 * a + 1] ? 0 : 1);
    inner *= n;
    outer *= n + walls * s.tank.wall_layers;
  }
  // inf - inf would be NaN: a tank beyond double range has infinitely many wall particles.
  const double walls = std::isfinite(outer) ? outer - inner : outer;
  requireParticleMemory(s.file, "discretisation.spacing", liquid + walls,
                        "the liquid blocks and the tank walls");
}

}  // namespace

double minimumTimeStep(const SphParameters& sph) {
  return 1e-6 * sph.support_radius / sph.speed_of_sound;
}

double physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

void requireParticleMemory(const std::string& file, const std::string& key, double particles,
                           const std::string& what) {
  const double memory = physicalMemoryBytes();
  // Ids are 32-bit; without a known memory size the id range is the only bound.
  const double id_limit = 4.0e9;
  const double limit = memory > 0.0 ? std::min(id_limit, memory / kBytesPerParticle) : id_limit;
  if (particles <= limit) return;
  char text[400];
  std::snprintf(text, sizeof text,
                "gives about %.3g particles (%s), needing about %.3g bytes at %.0f bytes per "
                "particle; this machine has %.3g bytes of memory (allowed: at most %.3g "
                "particles)",
                particles, what.c_str(), particles * kBytesPerParticle, kBytesPerParticle, memory,
                limit);
  throw SceneError(file, key, text);
}

// time.relaxation_time settles the liquid held in its container (sph/start_relaxation.h): through
// an open side face it would flow out (the quick cylinder's channel lost its ends and blew up
// 0.5 s into the run), so a settling needs every face but the top closed.
void requireClosedTankForSettling(const SceneConfig& s) {
  if (!(s.relaxation_time > 0.0)) return;
  for (int f = Tank::kXMin; f <= Tank::kZMin; ++f)
    if (s.tank.open[f])
      throw SceneError(
          s.file, "time.relaxation_time",
          std::string("settles the liquid held in its tank, but tank.open_faces has \"") +
              kFaceNames[f] +
              "\", through which it would flow out: use 0 (allowed with open side "
              "faces) or close the face");
}

SceneConfig parseScene(const nlohmann::json& document, const std::string& origin,
                       const std::vector<SceneSection>& sections) {
  // Before the copy below: copying recurses once per level of nesting.
  requireSceneDepth(document, origin);
  SceneConfig s;
  s.file = origin;
  s.document = document;
  JsonReader top(document, "", origin, s.resolved);
  s.name = top.string("name", "unnamed");
  s.description = top.string("description", "");
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 1, Range::closed(0, 9.0e15)));
  s.default_variant = top.string("variant", s.default_variant);
  readFluid(top.child("fluid"), s.sph);
  readDiscretisation(top.child("discretisation"), s);
  readTime(top.child("time"), s);
  readFaults(top.child("faults"), s.fault_limits);
  readTank(top.child("tank"), s);
  readLiquidBlocks(top, s);
  if (top.has("channel")) readChannel(top.child("channel"), s);
  if (!s.channel) s.flow_velocity = top.vec3("flow_velocity", s.flow_velocity);
  readObstacles(top, s);
  for (const SceneSection& section : sections)
    readDeclaredSection(top.child(section.name), section, s);
  s.sections = sections;
  top.rejectUnknownKeys();
  resolveHydrostaticReference(s);
  requireClosedTankForSettling(s);
  requireParticleBudget(s);
  return s;
}

namespace {

void applyOverride(nlohmann::json& doc, const std::string& assignment, const std::string& file) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(file, assignment, "an override needs the form dotted.key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  // JSON is checked as the scene file is (duplicate keys, nesting); anything else is a string.
  const nlohmann::json value = nlohmann::json::accept(text, /*ignore_comments=*/true)
                                   ? parseSceneDocument(text, file)
                                   : nlohmann::json(text);
  nlohmann::json* at = &doc;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (part.empty()) throw SceneError(file, key, "an override's key has an empty part");
    if (!at->is_object())
      throw SceneError(
          file, key,
          "cannot be overridden: '" + key.substr(0, start - 1) + "' is not an object in the scene");
    if (dot == std::string::npos) {
      (*at)[part] = value;
      return;
    }
    at = &(*at)[part];
    if (at->is_null()) *at = nlohmann::json::object();
    start = dot + 1;
  }
}

}  // namespace

SceneConfig loadSceneFile(const std::string& path, const std::vector<std::string>& overrides,
                          const std::vector<SceneSection>& sections) {
  std::ifstream in(path);
  if (!in) throw SceneError(path, "<file>", "cannot be opened for reading");
  nlohmann::json doc = parseSceneDocument(in, path);
  for (const std::string& o : overrides) applyOverride(doc, o, path);
  return parseScene(doc, path, sections);
}

}  // namespace wake
