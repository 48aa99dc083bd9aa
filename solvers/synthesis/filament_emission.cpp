#include "synthesis/filament_emission.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "synthesis/filament_sampling.h"
#include "synthesis/shed_circulation.h"
#include "synthesis/wake_state.h"

namespace wake {

std::vector<std::uint32_t> pickOnePerSlab(const SeparationResult& separation,
                                          const BoundaryParticles& boundary, const Vec3& e,
                                          double slab_width) {
  std::map<std::pair<std::uint16_t, std::int64_t>, std::uint32_t> best;
  for (const std::uint32_t s : separation.points) {
    const auto slab =
        static_cast<std::int64_t>(std::floor(dot(e, boundary.position[s]) / slab_width));
    const auto key = std::make_pair(boundary.body[s], slab);
    const auto it = best.find(key);
    // points are ascending, so a strict > keeps the lower slot among equal Re.
    if (it == best.end())
      best.emplace(key, s);
    else if (separation.reynolds[s] > separation.reynolds[it->second])
      it->second = s;
  }
  std::vector<std::uint32_t> out;
  out.reserve(best.size());
  for (const auto& [key, s] : best) out.push_back(s);
  return out;
}

namespace {

ShedVortex shedVortexAt(const SimulationState& state, const SeparationResult& separation,
                        std::uint32_t s, NeighbourLists& scratch) {
  const WakeParameters& w = wakeState(state).parameters;
  const Vec3 n = state.boundary.normal[s];
  if (w.circulation == WakeParameters::Circulation::kPhysical)
    return physicalShedVortex(n, separation.mean_relative_velocity[s], w.emission_frequency);
  // Eq. 6 needs j, the liquid particle nearest to s.
  const Vec3 xs = state.boundary.position[s];
  state.liquid_grid.query(std::span<const Vec3>(&xs, 1), scratch);
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t j = 0;
  const std::span<const std::uint32_t> near = scratch.of(0);
  for (const std::uint32_t k : near)
    if (squaredNorm(state.liquid.position[k] - xs) < best) {
      best = squaredNorm(state.liquid.position[k] - xs);
      j = k;
    }
  if (near.empty()) return {};
  const double d = std::sqrt(best);
  const double wv = state.kernel.value(d);
  if (!(wv > 0.0)) return {};
  ShedVortex vortex = paperShedVortex(separation.reynolds[s], n,
                                      state.liquid.velocity[j] - state.boundary.velocity[s], d, wv,
                                      state.boundary.volume[s], w.core_radius, w.paper_scale);
  // Eq. 7 gives 930 to 8.6e12 (m^4/s) on the quick cylinder, cores spinning at up to 3e12 m/s:
  // the weakly compressible liquid (c = 40 m/s) cannot carry it, so the core speed is limited
  // (a deviation from the paper; paper_core_speed 0 keeps Eq. 7 as printed).
  if (w.paper_core_speed > 0.0)
    vortex.circulation =
        std::min(vortex.circulation,
                 coreSpeedCirculation(w.core_radius, w.paper_core_speed * norm(w.flow_velocity)));
  return vortex;
}

}  // namespace

bool sampleFilament(const SimulationState& state, const SeparationResult& separation,
                    std::uint32_t s, FilamentSet& out, NeighbourLists& scratch,
                    double circulation_share) {
  const WakeParameters& w = wakeState(state).parameters;
  const Vec3 e = w.flow_velocity / norm(w.flow_velocity);
  const BoundaryParticles& b = state.boundary;
  const std::vector<std::uint32_t> section = sectionParticles(b, s, e, w.section_half_width);
  std::vector<Vec3> points;
  points.reserve(section.size());
  for (const std::uint32_t k : section) points.push_back(b.position[k]);
  const double beta = sectionSurfaceHeight(points, state.liquid, state.liquid_grid, scratch);
  // Nodes sit node_offset off the wall along the horizontal part of the outward normal: the
  // shed shear layer lies in the liquid, and on the wall a node only creeps with the near-wall
  // liquid. Horizontal, because an offset along a bottom or top cap's normal would put the
  // node into the floor or above the surface; where the normal is nearly vertical (its
  // horizontal part below 0.3) the node stays on the wall.
  const double g = norm(state.sph.gravity);
  const Vec3 up = g > 0.0 ? state.sph.gravity / -g : Vec3{0.0, 0.0, 1.0};
  std::vector<Vec3> below;
  for (std::size_t k = 0; k < section.size(); ++k) {
    if (!(points[k].z < beta)) continue;
    const Vec3 n = b.normal[section[k]];
    const Vec3 across = n - up * dot(n, up);
    const double length = norm(across);
    below.push_back(length > 0.3 ? points[k] + across * (w.node_offset / length) : points[k]);
  }
  if (below.size() < 3) return false;

  const Vec3 xs = b.position[s];
  const std::vector<std::size_t> order = orderPolygon(below, e, w.ordering, nearestNode(below, xs));
  std::vector<Vec3> ordered;
  ordered.reserve(order.size());
  for (const std::size_t k : order) ordered.push_back(below[k]);
  std::vector<Vec3> nodes = decimatePolygon(ordered, nearestNode(ordered, xs), w.node_spacing);
  if (nodes.size() < 3) return false;

  ShedVortex vortex = shedVortexAt(state, separation, s, scratch);
  if (w.circulation == WakeParameters::Circulation::kPhysical)
    vortex.circulation *= circulation_share;
  if (!(vortex.circulation > 0.0) || !std::isfinite(vortex.circulation)) return false;
  // Positive Gamma circulates in the sense of the node order; make that sense omega_s's at s.
  orientPolygon(nodes, nearestNode(nodes, xs), vortex.vorticity);
  out.addGatedByLength(nodes, vortex.circulation, w.core_radius, w.max_segment_length);
  return true;
}

std::size_t emitFilaments(const SimulationState& state, const SeparationResult& separation,
                          FilamentSet& out, NeighbourLists& scratch) {
  const WakeParameters& w = wakeState(state).parameters;
  const Vec3 e = w.flow_velocity / norm(w.flow_velocity);
  const std::vector<std::uint32_t> chosen =
      pickOnePerSlab(separation, state.boundary, e, w.slabWidth());
  // One shear layer sheds U_e^2 / (2 f) per period however many slabs it crosses: the slabs of
  // one obstacle share it (else a cylinder spanning 8 slabs would shed 8 times its vorticity).
  std::map<std::uint16_t, std::size_t> per_body;
  for (const std::uint32_t s : chosen) ++per_body[state.boundary.body[s]];
  std::size_t added = 0;
  for (const std::uint32_t s : chosen) {
    const double share = 1.0 / static_cast<double>(per_body[state.boundary.body[s]]);
    added += sampleFilament(state, separation, s, out, scratch, share) ? 1 : 0;
  }
  return added;
}

}  // namespace wake
