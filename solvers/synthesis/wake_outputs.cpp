#include "synthesis/wake_outputs.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "core/induced_velocity.h"

namespace wake {
namespace {

using Diagnostic = double (*)(const WakeDiagnostics&);

StepCounter counter(FieldInfo info, Diagnostic read) {
  return {info, [read](const SimulationState& s) { return read(wakeState(s).diagnostics); }};
}

template <class T>
double count(T value) {
  return static_cast<double>(value);
}

inline constexpr FieldInfo kNextEmission{"next_emission_time", "s",
                                         "time of the next emission event k / f", kInCheckpoint};

void restoreFilaments(SimulationState& s, const std::vector<StoredColumn>& columns) {
  const auto& nodes = storedColumn<Vec3>(columns, "nodes");
  const auto& enabled = storedColumn<std::uint8_t>(columns, "segment_enabled");
  const auto& first = storedColumn<std::uint64_t>(columns, "first");
  const auto& count = storedColumn<std::uint64_t>(columns, "count");
  const auto& circulation = storedColumn<double>(columns, "circulation");
  const auto& core_radius = storedColumn<double>(columns, "core_radius");
  const auto& clock = storedColumn<double>(columns, kNextEmission.name);
  if (enabled.size() != nodes.size())
    throw std::invalid_argument("filament nodes and segment flags differ in length");
  if (count.size() != first.size() || circulation.size() != first.size() ||
      core_radius.size() != first.size())
    throw std::invalid_argument("per-filament columns of different lengths");
  if (clock.size() != 1) throw std::invalid_argument("the emission clock is not one value");
  FilamentSet set;
  for (std::size_t f = 0; f < first.size(); ++f) {
    if (count[f] < 2 || first[f] > nodes.size() || count[f] > nodes.size() - first[f])
      throw std::invalid_argument("a filament's nodes lie outside the node array");
    set.add(std::span<const Vec3>(nodes).subspan(first[f], count[f]), circulation[f],
            core_radius[f], std::span<const std::uint8_t>(enabled).subspan(first[f], count[f]));
  }
  WakeState& ws = wakeState(s);
  ws.filaments = std::move(set);
  ws.next_emission_time = clock[0];
}

void restoreVortexParticles(SimulationState& s, const std::vector<StoredColumn>& columns) {
  VortexParticles vp;
  vp.position = storedColumn<Vec3>(columns, "positions");
  vp.omega = storedColumn<Vec3>(columns, "vorticity");
  vp.volume = storedColumn<double>(columns, "volume");
  vp.birth_time = storedColumn<double>(columns, "birth_time");
  const auto& clock = storedColumn<double>(columns, kNextEmission.name);
  if (vp.omega.size() != vp.size() || vp.volume.size() != vp.size() ||
      vp.birth_time.size() != vp.size())
    throw std::invalid_argument("vortex particle columns of different lengths");
  if (clock.size() != 1) throw std::invalid_argument("the emission clock is not one value");
  WakeState& ws = wakeState(s);
  ws.vortex_particles = std::move(vp);
  ws.next_emission_time = clock[0];
}

}  // namespace

std::vector<StepCounter> wakeCounters(WakeElements elements) {
  std::vector<StepCounter> out = {
      counter({"separation_points", "1", "obstacle particles with Re_i > Re0 this step"},
              [](const WakeDiagnostics& d) { return count(d.separation_points); }),
      counter({"elements_emitted", "1", "filaments or vortex particles born this step"},
              [](const WakeDiagnostics& d) { return count(d.elements_emitted); }),
      counter({"liquid_in_region", "1", "liquid particles in Cv this step"},
              [](const WakeDiagnostics& d) { return count(d.liquid_in_region); }),
      counter({"max_induced_speed", "m/s", "max |u'| applied to the liquid this step"},
              [](const WakeDiagnostics& d) { return d.max_induced_speed; }),
  };
  if (elements == WakeElements::kFilaments) {
    out.push_back(counter({"filaments_alive", "1", "filaments after this step's removals"},
                          [](const WakeDiagnostics& d) { return count(d.filaments_alive); }));
    out.push_back(counter({"filament_nodes", "1", "nodes of the alive filaments"},
                          [](const WakeDiagnostics& d) { return count(d.filament_nodes); }));
    out.push_back(counter({"total_circulation", "m^2/s", "sum of Gamma over alive filaments"},
                          [](const WakeDiagnostics& d) { return d.total_circulation; }));
  } else {
    out.push_back(counter({"vortex_particles", "1", "alive vortex particles"},
                          [](const WakeDiagnostics& d) { return count(d.vortex_particles); }));
  }
  return out;
}

std::vector<NamedColumn> filamentColumns(const WakeState& ws) {
  const FilamentSet& set = ws.filaments;
  std::vector<std::uint64_t> first, count;
  std::vector<double> circulation, core_radius;
  for (const Filament& f : set.filaments()) {
    first.push_back(f.first_node);
    count.push_back(f.node_count);
    circulation.push_back(f.circulation);
    core_radius.push_back(f.core_radius);
  }
  return {
      {{"nodes", "m", "filament nodes; filament f owns [first, first + count), a closed polygon"},
       std::vector<Vec3>(set.nodes().begin(), set.nodes().end())},
      {{"segment_enabled", "1", "1: segment k -> k+1 induces velocity"},
       std::vector<std::uint8_t>(set.segmentEnabled().begin(), set.segmentEnabled().end())},
      {{"first", "1", "index of the filament's first node"}, std::move(first)},
      {{"count", "1", "the filament's node (= segment) count"}, std::move(count)},
      {{"circulation", "m^2/s", "Gamma"}, std::move(circulation)},
      {{"core_radius", "m", "delta of the Rosenhead-Moore kernel"}, std::move(core_radius)},
      {kNextEmission, std::vector<double>{ws.next_emission_time}},
  };
}

std::vector<NamedColumn> vortexParticleColumns(const WakeState& ws) {
  const VortexParticles& vp = ws.vortex_particles;
  return {
      {{"positions", "m", "vortex particle position"}, vp.position},
      {{"vorticity", "1/s", "omega_p"}, vp.omega},
      {{"volume", "m^3", "V_p"}, vp.volume},
      {{"birth_time", "s", "time of emission", kInCheckpoint}, vp.birth_time},
      {kNextEmission, std::vector<double>{ws.next_emission_time}},
  };
}

void declareWakeOutputs(SimulationState& state, WakeElements elements) {
  state.liquid.declare(kInducedVelocity);
  for (StepCounter& c : wakeCounters(elements)) state.fields.add(std::move(c));
  // The separation points of the frame's step, as a dataset of the frame group itself.
  state.fields.add(
      ElementGroup{"",
                   [](const SimulationState& s) {
                     return std::vector<NamedColumn>{
                         {{"separation_points", "1",
                           "boundary rows with Re_i > Re0 in the frame's step", kPerFrame},
                          wakeState(s).separation_points}};
                   },
                   {}});
  if (elements == WakeElements::kFilaments) {
    state.fields.add(ElementGroup{
        "filaments", [](const SimulationState& s) { return filamentColumns(wakeState(s)); },
        restoreFilaments});
  } else {
    state.fields.add(
        ElementGroup{"vortex_particles",
                     [](const SimulationState& s) { return vortexParticleColumns(wakeState(s)); },
                     restoreVortexParticles});
  }
}

}  // namespace wake
