#include "synthesis/filament_wake_stages.h"

#include <algorithm>
#include <cmath>

#include "core/simulation_state.h"
#include "synthesis/alternating_shedding.h"
#include "synthesis/filament_emission.h"
#include "synthesis/grid_interpolated_field.h"
#include "synthesis/induced_velocity_superposition.h"
#include "synthesis/liquid_velocity_sampling.h"
#include "synthesis/solid_constraint.h"
#include "synthesis/wake_region.h"
#include "synthesis/wake_state.h"
#include "synthesis/wake_step.h"
#include "vortex/biot_savart.h"
#include "vortex/filament_images.h"

namespace wake {

struct FilamentWakeWork {
  std::shared_ptr<SeparationResult> separation = std::make_shared<SeparationResult>();
  NeighbourLists scratch;
  SuperpositionWork superposition;
  std::vector<Vec3> saved_induced;  // last step's u', for steps that reuse it
  std::vector<Vec3> node_velocity, self_velocity;
  std::vector<std::uint8_t> wet, remove;
  SummationWorkspace biot_savart;  // the tree's memory, reused every step
  SolidConstraint solids;          // keeps nodes out of walls and obstacles
  FilamentSet imaged;              // the filaments and their mirror images (surface_images)
};

std::size_t removeFilamentsOutside(FilamentSet& filaments, const Domain& region) {
  std::vector<std::uint8_t> remove(filaments.filamentCount(), 0);
  std::size_t removed = 0;
  for (std::size_t f = 0; f < filaments.filamentCount(); ++f) {
    Vec3 c{};
    const auto nodes = filaments.nodes(f);
    for (const Vec3& p : nodes) c += p;
    c = c / static_cast<double>(nodes.size());
    remove[f] = region.contains(c) ? 0 : 1;
    removed += remove[f];
  }
  if (removed) filaments.removeIf(remove);
  return removed;
}

std::size_t enforceElementBudget(FilamentSet& filaments, double nodes_per_liquid,
                                 std::size_t liquid_in_region,
                                 WakeParameters::BudgetRemoval order) {
  if (!(nodes_per_liquid > 0.0)) return 0;
  const double budget = nodes_per_liquid * static_cast<double>(liquid_in_region);
  if (static_cast<double>(filaments.nodeCount()) <= budget) return 0;
  // Filaments are appended in emission order and removals keep the order, so index order is age
  // order, oldest first. kLongest: by node count, ties oldest first (stable sort).
  std::vector<std::size_t> order_of(filaments.filamentCount());
  for (std::size_t f = 0; f < order_of.size(); ++f) order_of[f] = f;
  if (order == WakeParameters::BudgetRemoval::kLongest)
    std::stable_sort(order_of.begin(), order_of.end(), [&](std::size_t a, std::size_t b) {
      return filaments.filament(a).node_count > filaments.filament(b).node_count;
    });
  std::vector<std::uint8_t> remove(filaments.filamentCount(), 0);
  std::size_t total = filaments.nodeCount(), drop = 0;
  while (drop < order_of.size() && static_cast<double>(total) > budget) {
    total -= filaments.filament(order_of[drop]).node_count;
    remove[order_of[drop++]] = 1;
  }
  filaments.removeIf(remove);
  return drop;
}

namespace {

BiotSavartOptions biotSavartOptions(const WakeParameters& w, SummationWorkspace& workspace) {
  return {w.exact_segment ? BiotSavartMethod::kExactSegment : BiotSavartMethod::kMidpoint, 0,
          w.opening_angle, &workspace};
}

void countFilaments(SimulationState& s) {
  WakeState& ws = wakeState(s);
  WakeDiagnostics& d = ws.diagnostics;
  d.filaments_alive = ws.filaments.filamentCount();
  d.filament_nodes = ws.filaments.nodeCount();
  d.total_circulation = 0.0;
  for (const Filament& f : ws.filaments.filaments()) d.total_circulation += f.circulation;
}

// The filaments whose Biot-Savart sum is u' and the filaments' own motion: the wake state's, or
// with surface_images the copy holding their mirror images in the floor and the surface. A tank
// open at the bottom has no floor to mirror in.
const FilamentSet& inducingFilaments(const SimulationState& s, FilamentWakeWork& work) {
  const WakeState& ws = wakeState(s);
  if (!ws.parameters.surface_images || !std::isfinite(s.tank_interior.min.z)) return ws.filaments;
  addMirrorImages(ws.filaments, s.tank_interior.min.z, work.imaged);
  return work.imaged;
}

std::size_t emit(SimulationState& s, FilamentWakeWork& work) {
  WakeState& ws = wakeState(s);
  if (ws.parameters.emission == WakeParameters::Emission::kSections)
    return emitFilaments(s, *work.separation, ws.filaments, work.scratch);
  // beginWakeStep has moved the next event on: this one is number k = t_next f - 1.
  const long long event =
      std::llround(ws.next_emission_time * ws.parameters.emission_frequency) - 1;
  return emitShedFilaments(s, *work.separation, shedSide(event), ws.filaments, work.scratch);
}

void synthesise(SimulationState& s, FilamentWakeWork& work) {
  WakeState& ws = wakeState(s);
  const WakeParameters& w = ws.parameters;
  WakeDiagnostics& d = ws.diagnostics;
  if (beginWakeStep(s, *work.separation, work.saved_induced)) d.elements_emitted = emit(s, work);
  if (reuseInducedVelocity(s, work.saved_induced)) {
    countFilaments(s);
    return;
  }
  InducedVelocityField field;
  if (ws.filaments.filamentCount() > 0)
    field = [&inducing = inducingFilaments(s, work),
             options = biotSavartOptions(w, work.biot_savart)](std::span<const Vec3> points,
                                                               std::span<Vec3> out) {
      inducedVelocity(inducing, points, out, options);
    };
  if (field && ws.parameters.evaluation_spacing > 0.0)
    field = gridInterpolated(std::move(field), ws.parameters.evaluation_spacing);
  const SuperpositionResult r =
      addInducedVelocity(s.liquid, ws.region, field, work.superposition, w.region_taper);
  d.liquid_in_region = r.liquid_in_region;
  d.max_induced_speed = r.max_induced_speed;
  countFilaments(s);
}

void advect(SimulationState& s, FilamentWakeWork& work) {
  WakeState& ws = wakeState(s);
  FilamentSet& fs = ws.filaments;
  if (fs.filamentCount() == 0) {
    countFilaments(s);
    return;
  }
  const std::span<Vec3> nodes = fs.nodes();
  work.node_velocity.resize(nodes.size());
  work.wet.resize(nodes.size());
  sampleLiquidVelocity(nodes, s.liquid, s.liquid_grid, s.kernel, s.dt, work.node_velocity, work.wet,
                       work.scratch, s.liquid.field(kInducedVelocity));
  // The shedding mode's lines move with the full velocity: a street convects by the mutual
  // induction of its rows, not with the liquid alone.
  const bool induced =
      ws.parameters.self_induction || ws.parameters.emission == WakeParameters::Emission::kShedding;
  if (induced) {
    work.self_velocity.resize(nodes.size());
    inducedVelocity(inducingFilaments(s, work), nodes, work.self_velocity,
                    biotSavartOptions(ws.parameters, work.biot_savart));
  }
  // A node out of the liquid (above the local surface, below beta) has no SPH velocity; it
  // moves with the mean of its filament's wet nodes so the polygon stays together. A filament
  // with no wet node has left the liquid and is removed.
  // The shedding mode's lines move as columns (WakeParameters::shed_columns).
  const bool columns =
      ws.parameters.emission == WakeParameters::Emission::kShedding && ws.parameters.shed_columns;
  work.remove.assign(fs.filamentCount(), 0);
  for (std::size_t f = 0; f < fs.filamentCount(); ++f) {
    const Filament& fil = fs.filament(f);
    Vec3 mean{};
    std::size_t wet = 0;
    for (std::size_t k = fil.first_node; k < fil.first_node + fil.node_count; ++k)
      if (work.wet[k]) {
        mean += work.node_velocity[k];
        ++wet;
      }
    if (wet == 0) {
      work.remove[f] = 1;
      continue;
    }
    mean = mean / static_cast<double>(wet);
    for (std::size_t k = fil.first_node; k < fil.first_node + fil.node_count; ++k) {
      Vec3 v = work.wet[k] && !columns ? work.node_velocity[k] : mean;
      if (induced) v += work.self_velocity[k];
      nodes[k] += v * s.dt;
    }
  }
  fs.removeIf(work.remove);
  removeFilamentsOutside(fs, ws.region);
  if (ws.parameters.node_spacing > 0.0) fs.refine(ws.parameters.node_spacing);
  // After refining: a node put on the chord between two nodes on a curved face lies inside it.
  work.solids.apply(fs.nodes(), s);
  enforceElementBudget(fs, ws.parameters.element_budget, ws.diagnostics.liquid_in_region,
                       ws.parameters.budget_removal);
  countFilaments(s);
}

}  // namespace

WakeStages makeFilamentWakeStages() {
  auto work = std::make_shared<FilamentWakeWork>();
  WakeStages out;
  out.separation = work->separation;
  out.elements = WakeElements::kFilaments;
  out.synthesis = {"wake synthesis", TimingColumn::kTurbulentWakeSynthesis,
                   [work](SimulationState& s) { synthesise(s, *work); }};
  out.advection = {"filament advection", TimingColumn::kTurbulentWakeSynthesis,
                   [work](SimulationState& s) { advect(s, *work); }};
  return out;
}

}  // namespace wake
