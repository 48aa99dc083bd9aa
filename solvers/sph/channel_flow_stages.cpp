#include "sph/channel_flow_stages.h"

#include "core/simulation_state.h"

namespace wake {

void driveChannelBuffers(SimulationState& state) {
  const ChannelFlow& c = *state.channel;
  LiquidParticles& f = state.liquid;
  const double inflow_end = c.inflow_x + c.buffer_length;
  const double outflow_start = c.outflow_x - c.buffer_length;
  const Vec3 v0{c.speed, 0.0, 0.0};
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (f.position[i].x < inflow_end || f.position[i].x > outflow_start) {
      f.velocity[i] = v0;
      f.acceleration[i] = {};
    }
  }
}

void exchangeChannelLiquid(SimulationState& state) {
  ChannelFlow& c = *state.channel;
  LiquidParticles& f = state.liquid;
  const double s = state.sph.spacing;
  const double mass = state.sph.rest_density * s * s * s;
  c.newest_layer_x += c.speed * state.dt;
  // A new layer goes one spacing upstream of the newest once that spacing has opened up.
  while (c.newest_layer_x - s >= c.inflow_x + 0.5 * s - 1e-12) {
    c.newest_layer_x -= s;
    const Vec3 v0{c.speed, 0.0, 0.0};
    for (std::size_t k = 0; k < c.layer_z.size(); ++k)
      for (double y : c.layer_y) {
        f.add({c.newest_layer_x, y, c.layer_z[k]}, v0, mass, c.layer_density[k], c.next_id++);
        ++c.injected;
      }
  }
  std::vector<std::uint8_t> out(f.size(), 0);
  std::size_t leaving = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.position[i].x > c.outflow_x) out[i] = 1, ++leaving;
  if (leaving > 0) {
    f.removeIf(out);
    c.removed += leaving;
  }
}

}  // namespace wake
