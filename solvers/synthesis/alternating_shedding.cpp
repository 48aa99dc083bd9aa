#include "synthesis/alternating_shedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "synthesis/filament_sampling.h"
#include "synthesis/shed_circulation.h"
#include "synthesis/strouhal_relation.h"
#include "synthesis/wake_state.h"

namespace wake {

Vec3 crossFlowDirection(const Vec3& flow_velocity) {
  const Vec3 c = cross(Vec3{0.0, 0.0, 1.0}, flow_velocity);
  return c / norm(c);
}

double crossFlowWidth(const BoundaryParticles& boundary, std::uint16_t body,
                      const Vec3& flow_velocity) {
  const Vec3 c = crossFlowDirection(flow_velocity);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t b = 0; b < boundary.size(); ++b)
    if (boundary.body[b] == body) {
      lo = std::min(lo, dot(c, boundary.position[b]));
      hi = std::max(hi, dot(c, boundary.position[b]));
    }
  return hi > lo ? hi - lo : 0.0;
}

void resolveSheddingParameters(WakeParameters& w, const BoundaryParticles& boundary,
                               double rest_density, double dynamic_viscosity) {
  if (w.emission != WakeParameters::Emission::kShedding) return;
  w.body_width = crossFlowWidth(boundary, 1, w.flow_velocity);
  if (!(w.body_width > 0.0))
    throw std::invalid_argument("wake.emission \"shedding\" needs an obstacle to shed from");
  const double speed = norm(w.flow_velocity);
  w.nominal_reynolds = rest_density * speed * w.body_width / dynamic_viscosity;
  w.street = w.nominal_reynolds >= kSheddingOnsetReynolds;
  // Below the onset the clock still ticks (the vortex particle baseline shares it) at the
  // onset's St; no line is shed.
  if (!(w.strouhal > 0.0))
    w.strouhal = cylinderStrouhal(std::max(w.nominal_reynolds, kSheddingOnsetReynolds));
  w.emission_frequency = 2.0 * w.strouhal * speed / w.body_width;
  if (w.region_margin < 0.0) w.region_margin = 1.5 * w.body_width;
  if (w.region_taper < 0.0) w.region_taper = w.body_width;
}

double shedCoreRadius(const WakeParameters& w, double width) {
  return std::max(w.shed_core_ratio * width, 2.0 * w.core_radius);
}

int shedSide(long long event) {
  return event % 2 != 0 ? 1 : -1;
}

namespace {

struct BodySlots {
  std::vector<std::uint32_t> slots;
  double mean_c = 0.0;  // mean of c . x over the slots, m
};

// The body's shoulder at each of the heights z[k] on `side`: the particle with the extreme
// side * c . x within `band` of z[k], or the nearest height's when none is that close.
std::vector<Vec3> shoulders(const BoundaryParticles& b, const BodySlots& body, const Vec3& c,
                            int side, std::span<const double> z, double band) {
  const std::size_t n = z.size();
  std::vector<Vec3> out(n);
  std::vector<std::uint8_t> found(n, 0);
  std::vector<double> best(n, -std::numeric_limits<double>::infinity());
  for (const std::uint32_t s : body.slots) {
    const Vec3& x = b.position[s];
    for (std::size_t k = 0; k < n; ++k)
      if (std::abs(x.z - z[k]) <= band && side * dot(c, x) > best[k]) {
        best[k] = side * dot(c, x);
        out[k] = x;
        found[k] = 1;
      }
  }
  // Heights the body does not reach (above its top, under an overhang): the line goes on
  // vertically from the nearest height it does reach.
  for (std::size_t k = 0; k < n; ++k) {
    if (found[k]) continue;
    std::size_t nearest = n;
    for (std::size_t j = 0; j < n; ++j)
      if (found[j] && (nearest == n || std::abs(z[j] - z[k]) < std::abs(z[nearest] - z[k])))
        nearest = j;
    if (nearest == n) return {};
    out[k] = out[nearest];
  }
  for (std::size_t k = 0; k < n; ++k) out[k].z = z[k];
  return out;
}

}  // namespace

std::size_t emitShedFilaments(const SimulationState& state, const SeparationResult& separation,
                              int side, FilamentSet& out, NeighbourLists& scratch) {
  const WakeParameters& w = wakeState(state).parameters;
  if (!w.street) return 0;
  const BoundaryParticles& b = state.boundary;
  const Vec3 e = w.flow_velocity / norm(w.flow_velocity);
  const Vec3 c = crossFlowDirection(w.flow_velocity);
  std::map<std::uint16_t, BodySlots> bodies;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.body[k] != 0) bodies[b.body[k]].slots.push_back(static_cast<std::uint32_t>(k));
  for (auto& [id, body] : bodies) {
    for (const std::uint32_t s : body.slots) body.mean_c += dot(c, b.position[s]);
    body.mean_c /= static_cast<double>(body.slots.size());
  }
  std::size_t added = 0;
  for (auto& [id, body] : bodies) {
    // The wetted particle with the largest Re_i on this side (ties to the lower slot): where
    // the shear layer leaves the body. Any Re_i counts, not only those above Re0 (see street).
    std::uint32_t at = 0;
    double best = -1.0;
    for (const std::uint32_t s : body.slots)
      if (separation.liquid_count[s] > 0 && side * (dot(c, b.position[s]) - body.mean_c) > 0.0 &&
          separation.reynolds[s] > best) {
        best = separation.reynolds[s];
        at = s;
      }
    if (best < 0.0) continue;

    std::vector<Vec3> section;
    for (const std::uint32_t k : sectionParticles(b, at, e, w.section_half_width))
      section.push_back(b.position[k]);
    const double beta = sectionSurfaceHeight(section, state.liquid, state.liquid_grid, scratch);
    double floor = state.tank_interior.min.z;
    if (!std::isfinite(floor)) {
      floor = std::numeric_limits<double>::infinity();
      for (const std::uint32_t s : body.slots) floor = std::min(floor, b.position[s].z);
    }
    if (!std::isfinite(beta) || !(beta > floor)) continue;

    const auto segments = std::max<std::size_t>(
        2, static_cast<std::size_t>(std::ceil((beta - floor) / w.node_spacing)));
    std::vector<double> z(segments + 1);
    for (std::size_t k = 0; k <= segments; ++k)
      z[k] = floor + (beta - floor) * static_cast<double>(k) / static_cast<double>(segments);
    std::vector<Vec3> nodes = shoulders(b, body, c, side, z, 0.5 * w.node_spacing);
    if (nodes.empty()) continue;
    const double width = crossFlowWidth(b, id, w.flow_velocity);
    const double core = shedCoreRadius(w, width);
    for (Vec3& x : nodes) x += c * (side * core);
    // Vorticity along -side z: nodes run down the line on the +c side, up it on the -c side.
    if (side > 0) std::reverse(nodes.begin(), nodes.end());

    const ShedVortex vortex = physicalShedVortex(
        b.normal[at], separation.mean_relative_velocity[at], w.emission_frequency);
    if (!(vortex.circulation > 0.0) || !std::isfinite(vortex.circulation)) continue;
    std::vector<std::uint8_t> enabled(nodes.size(), 1);
    enabled.back() = 0;
    out.add(nodes, vortex.circulation, core, enabled);
    ++added;
  }
  return added;
}

}  // namespace wake
