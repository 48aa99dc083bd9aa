#include "synthesis/vortex_particle_stages.h"

#include <algorithm>

#include <cmath>
#include <limits>
#include <map>

#include "synthesis/filament_emission.h"
#include "synthesis/grid_interpolated_field.h"
#include "synthesis/induced_velocity_superposition.h"
#include "synthesis/liquid_velocity_sampling.h"
#include "synthesis/shed_circulation.h"
#include "synthesis/solid_constraint.h"
#include "synthesis/wake_state.h"
#include "synthesis/wake_step.h"
#include "vortex/velocity_gradient.h"
#include "vortex/vortex_particle_dynamics.h"
#include "vortex/vortex_particle_method.h"

namespace wake {

struct VortexParticleWork {
  std::shared_ptr<SeparationResult> separation = std::make_shared<SeparationResult>();
  NeighbourLists scratch;
  SuperpositionWork superposition;
  std::vector<Vec3> saved_induced;  // last step's u', for steps that reuse it
  std::vector<Vec3> velocity;
  std::vector<std::uint8_t> wet, remove, touched;
  std::vector<Mat3> gradient;
  std::vector<Vec3> own_velocity;  // kFull: what the particles induce on each other
  std::vector<Mat3> own_gradient;
  SummationWorkspace biot_savart;  // the tree's memory, reused every step
  SolidConstraint solids;          // keeps particles out of walls and obstacles
};

std::size_t enforceElementBudget(VortexParticles& particles, double per_liquid,
                                 std::size_t liquid_in_region) {
  if (!(per_liquid > 0.0)) return 0;
  const auto keep = static_cast<std::size_t>(per_liquid * static_cast<double>(liquid_in_region));
  if (particles.size() <= keep) return 0;
  const std::size_t drop = particles.size() - keep;
  std::vector<std::uint8_t> remove(particles.size(), 0);
  std::fill_n(remove.begin(), drop, std::uint8_t{1});
  particles.removeIf(remove);
  return drop;
}

std::size_t shedVortexParticles(SimulationState& s, const SeparationResult& separation,
                                NeighbourLists& scratch) {
  WakeState& ws = wakeState(s);
  const WakeParameters& w = ws.parameters;
  if (separation.points.empty()) return 0;
  const Vec3 e = w.flow_velocity / norm(w.flow_velocity);
  const double slab = w.slabWidth();
  // Slabs each obstacle's separation points span (the filament variants emit one per slab).
  std::map<std::uint16_t, std::size_t> slabs;
  for (const std::uint32_t p : pickOnePerSlab(separation, s.boundary, e, slab))
    ++slabs[s.boundary.body[p]];

  std::vector<Vec3> points;
  for (const std::uint32_t p : separation.points) points.push_back(s.boundary.position[p]);
  s.liquid_grid.query(points, scratch);
  // Liquid particle -> its vortex particle of this event: a particle nearest to several
  // separation points is shed once and carries the strength of all of them.
  std::map<std::uint32_t, std::size_t> shed;
  std::size_t added = 0;
  for (std::size_t q = 0; q < separation.points.size(); ++q) {
    const std::uint32_t b = separation.points[q];
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t j = 0;
    for (const std::uint32_t k : scratch.of(q))
      if (squaredNorm(s.liquid.position[k] - points[q]) < best) {
        best = squaredNorm(s.liquid.position[k] - points[q]);
        j = k;
      }
    if (scratch.of(q).empty()) continue;
    const double volume = s.liquid.mass[j] / s.liquid.density[j];
    Vec3 omega{};
    if (w.circulation == WakeParameters::Circulation::kPhysical) {
      const ShedVortex v = physicalShedVortex(
          s.boundary.normal[b], separation.mean_relative_velocity[b], w.emission_frequency);
      // The length of shear layer the point stands for: its share (2 d0)^2 of the obstacle's
      // surface divided by the slab width (area / thickness = length along the section), and
      // the 1/n_slabs share that the filaments of one event split Gamma by.
      const double d = 2.0 * w.section_half_width;
      const double length = d * d / (slab * static_cast<double>(slabs[s.boundary.body[b]]));
      omega = v.vorticity * (v.circulation * length / volume);
    } else {
      const double d = std::sqrt(best);
      const double wv = s.kernel.value(d);
      if (!(wv > 0.0)) continue;
      omega = paperShedVortex(separation.reynolds[b], s.boundary.normal[b],
                              s.liquid.velocity[j] - s.boundary.velocity[b], d, wv,
                              s.boundary.volume[b], w.core_radius, 1.0)
                  .vorticity *
              w.paper_scale;
    }
    if (!(norm(omega) > 0.0) || !isFinite(omega)) continue;
    const auto [it, fresh] = shed.emplace(j, ws.vortex_particles.size());
    if (fresh) {
      ws.vortex_particles.add(s.liquid.position[j], omega, volume, s.time);
      ++added;
    } else {
      ws.vortex_particles.omega[it->second] += omega;
    }
  }
  return added;
}

namespace {

void countParticles(SimulationState& s) {
  WakeState& ws = wakeState(s);
  ws.diagnostics.vortex_particles = ws.vortex_particles.size();
}

void synthesise(SimulationState& s, VortexParticleWork& work) {
  WakeState& ws = wakeState(s);
  WakeDiagnostics& d = ws.diagnostics;
  if (beginWakeStep(s, *work.separation, work.saved_induced))
    d.elements_emitted = shedVortexParticles(s, *work.separation, work.scratch);
  if (reuseInducedVelocity(s, work.saved_induced)) {
    countParticles(s);
    return;
  }
  InducedVelocityField field;
  if (ws.vortex_particles.size() > 0)
    field = [&ws, &work](std::span<const Vec3> points, std::span<Vec3> out) {
      blobInducedVelocity(ws.vortex_particles, points, ws.parameters.core_radius, out, 0,
                          ws.parameters.opening_angle, &work.biot_savart);
    };
  if (field && ws.parameters.evaluation_spacing > 0.0)
    field = gridInterpolated(std::move(field), ws.parameters.evaluation_spacing);
  const SuperpositionResult r = addInducedVelocity(s.liquid, ws.region, field, work.superposition,
                                                   ws.parameters.region_taper);
  d.liquid_in_region = r.liquid_in_region;
  d.max_induced_speed = r.max_induced_speed;
  countParticles(s);
}

void advect(SimulationState& s, VortexParticleWork& work) {
  WakeState& ws = wakeState(s);
  VortexParticles& vp = ws.vortex_particles;
  if (vp.size() == 0) {
    countParticles(s);
    return;
  }
  const std::size_t n = vp.size();
  work.velocity.resize(n);
  work.wet.resize(n);
  work.gradient.resize(n);
  sampleLiquidVelocity(vp.position, s.liquid, s.liquid_grid, s.kernel, s.dt, work.velocity,
                       work.wet, work.scratch, s.liquid.field(kInducedVelocity));
  sphVelocityGradient(vp.position, s.liquid, s.liquid_grid, s.kernel, work.gradient,
                      s.liquid.field(kInducedVelocity));
  // The steepest strain the liquid resolves: velocities differ by at most about 2 x 2 |v0| across
  // one kernel support h (the channel's liquid reaches about 2 |v0| beside the body).
  const double max_rate = 4.0 * norm(ws.parameters.flow_velocity) / s.kernel.supportRadius();
  const bool full =
      ws.parameters.vortex_particle_method == WakeParameters::VortexParticleMethod::kFull;
  if (full) {
    // Mutual induction and stretching by the total field (vortex_particle_method.h): the SPH
    // part was sampled without u', the particles' own field is added back here, in closed form.
    work.own_velocity.resize(n);
    work.own_gradient.resize(n);
    blobVelocityAndGradient(vp, vp.position, ws.parameters.core_radius, work.own_velocity,
                            work.own_gradient);
    for (std::size_t p = 0; p < n; ++p) {
      work.velocity[p] += work.own_velocity[p];
      work.gradient[p] += work.own_gradient[p];
    }
  }
  stretchVorticity(vp, work.gradient, s.dt, max_rate);
  dissipateVorticity(vp, ws.parameters.vortex_half_life, s.dt);
  if (full) diffuseVorticity(vp, ws.parameters.vortex_viscosity, ws.parameters.core_radius, s.dt);
  limitInducedSpeed(vp, ws.parameters.core_radius, norm(ws.parameters.flow_velocity));
  work.remove.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p) vp.position[p] += work.velocity[p] * s.dt;
  // Out of the solids, as for filament nodes (the velocity less u' carries particles into
  // walls). Inside a wall the few liquid neighbours left make the corrected velocity gradient
  // ill-conditioned and the stretching exp(G dt) runaway: on the paper bunny, particles 0.1 m
  // inside the body reached |omega| 160 1/s (median 0.04) and the run blew up at t = 4.6 s.
  // A particle the constraint had to put back is absorbed by that wall. Kept on the wall, it
  // sits in the no-slip shear, which tilts its vorticity towards the wall normal and stretches
  // it at the rate bound every step: on the paper cylinder (shedding mode) three particles that
  // reached the cylinder's back at t = 5.6 s grew from |omega| 10-25 to 470-1,320 1/s by 6.2 s
  // and the run blew up at 6.44 s (5 Hz sections mode: at 9.58 s, the same way). The boundary
  // layer's vorticity is what the separation criterion sheds anew.
  work.touched.assign(n, 0);
  work.solids.apply(vp.position, s, work.touched);
  for (std::size_t p = 0; p < n; ++p)
    work.remove[p] =
        (!work.wet[p] || work.touched[p] || !ws.region.contains(vp.position[p])) ? 1 : 0;
  vp.removeIf(work.remove);
  enforceElementBudget(vp, ws.parameters.element_budget, ws.diagnostics.liquid_in_region);
  countParticles(s);
}

}  // namespace

WakeStages makeVortexParticleStages() {
  auto work = std::make_shared<VortexParticleWork>();
  WakeStages out;
  out.separation = work->separation;
  out.elements = WakeElements::kVortexParticles;
  out.synthesis = {"vortex particle synthesis", TimingColumn::kTurbulentWakeSynthesis,
                   [work](SimulationState& s) { synthesise(s, *work); }};
  out.advection = {"vortex particle advection", TimingColumn::kTurbulentWakeSynthesis,
                   [work](SimulationState& s) { advect(s, *work); }};
  return out;
}

}  // namespace wake
