#include "vortex/separation_detection.h"

#include <algorithm>
#include <span>
#include <stdexcept>

#include "core/simulation_state.h"

namespace wake {
namespace {

// The liquid within h of each obstacle particle, read off the liquid's boundary neighbour lists
// (the "boundary neighbourhoods" stage found the same pairs from the other side) instead of
// querying the liquid grid again: a transposition restricted to the liquid inside the obstacles'
// bounding box grown by h costs about a tenth of the query (measured on the paper bunny). Each
// obstacle particle's neighbours come out in ascending liquid index. Returns false, leaving
// `out` alone, when those lists are not usable: not one per liquid particle, or found with
// another radius than the liquid grid's. The caller vouches that they are current.
bool transposeBoundaryLists(const SimulationState& state, std::span<const std::uint32_t> obstacle,
                            NeighbourLists& out) {
  const LiquidParticles& f = state.liquid;
  const BoundaryParticles& b = state.boundary;
  const NeighbourLists& lists = state.boundary_neighbours;
  if (lists.queryCount() != f.size() || lists.queryCount() == 0 ||
      state.boundary_grid.radius() != state.liquid_grid.radius())
    return false;
  if (obstacle.empty()) {
    out.assignSinglePart({0});
    return true;
  }
  std::vector<std::int64_t> slot(b.size(), -1);
  Vec3 lo = b.position[obstacle[0]], hi = lo;
  for (std::size_t q = 0; q < obstacle.size(); ++q) {
    const Vec3& x = b.position[obstacle[q]];
    slot[obstacle[q]] = static_cast<std::int64_t>(q);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], x[a]);
      hi[a] = std::max(hi[a], x[a]);
    }
  }
  const double r = state.liquid_grid.radius();
  const auto near = [&](const Vec3& x) {
    for (int a = 0; a < 3; ++a)
      if (x[a] < lo[a] - r || x[a] > hi[a] + r) return false;
    return true;
  };
  std::vector<std::uint32_t> candidates;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (near(f.position[i])) candidates.push_back(static_cast<std::uint32_t>(i));
  std::vector<std::uint32_t> offsets(obstacle.size() + 1, 0);
  for (const std::uint32_t i : candidates)
    for (const std::uint32_t k : lists.of(i))
      if (slot[k] >= 0) ++offsets[static_cast<std::size_t>(slot[k]) + 1];
  for (std::size_t q = 0; q < obstacle.size(); ++q) offsets[q + 1] += offsets[q];
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  std::vector<std::uint32_t>& indices = out.assignSinglePart(std::move(offsets));
  for (const std::uint32_t i : candidates)
    for (const std::uint32_t k : lists.of(i))
      if (slot[k] >= 0) indices[fill[static_cast<std::size_t>(slot[k])]++] = i;
  return true;
}

}  // namespace

void detectSeparation(const SimulationState& state, double critical_reynolds, SeparationResult& out,
                      bool boundary_lists_current) {
  const BoundaryParticles& b = state.boundary;
  const LiquidParticles& f = state.liquid;
  if (state.liquid_grid.pointCount() != f.size())
    throw std::logic_error("detectSeparation: the liquid grid is not built over this liquid");
  const std::size_t nb = b.size();
  out.reynolds.assign(nb, 0.0);
  out.mean_density.assign(nb, 0.0);
  out.mean_relative_velocity.assign(nb, {});
  out.liquid_count.assign(nb, 0);
  out.points.clear();

  std::vector<std::uint32_t> obstacle;
  for (std::size_t k = 0; k < nb; ++k)
    if (b.body[k] != 0) obstacle.push_back(static_cast<std::uint32_t>(k));
  if (!boundary_lists_current || !transposeBoundaryLists(state, obstacle, out.neighbours)) {
    std::vector<Vec3> queries;
    for (const std::uint32_t k : obstacle) queries.push_back(b.position[k]);
    state.liquid_grid.query(queries, out.neighbours);
  }

  const double mu = state.sph.dynamic_viscosity;
  const auto m = static_cast<std::ptrdiff_t>(obstacle.size());
  // Each obstacle particle's sums are its own (in parallel); the points are listed afterwards in
  // slot order, so the result does not depend on the thread count.
#pragma omp parallel for schedule(static) if (m > 2048)
  for (std::ptrdiff_t q = 0; q < m; ++q) {
    const std::uint32_t k = obstacle[static_cast<std::size_t>(q)];
    double rho = 0.0;
    Vec3 v{};
    const auto near = out.neighbours.of(static_cast<std::size_t>(q));
    for (std::uint32_t j : near) {
      rho += f.density[j];
      v += f.velocity[j];
    }
    if (near.empty()) continue;
    const double count = static_cast<double>(near.size());
    out.liquid_count[k] = static_cast<std::uint32_t>(near.size());
    out.mean_density[k] = rho / count;
    out.mean_relative_velocity[k] = v / count - b.velocity[k];
    // Eq. 4: Re_i = rho_bar |v_bar| L_i / mu.
    out.reynolds[k] =
        out.mean_density[k] * norm(out.mean_relative_velocity[k]) * b.characteristic_length[k] / mu;
  }
  for (const std::uint32_t k : obstacle)
    if (out.reynolds[k] > critical_reynolds) out.points.push_back(k);
}

}  // namespace wake
