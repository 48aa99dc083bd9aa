// Open-channel boundary condition (the harness's own choice, docs/method_choices.md: the paper does
// not say how liquid passes the obstacle). Liquid enters through the plane x = inflow_x at the
// prescribed velocity v0 (along +x): particles in the buffer [inflow_x, inflow_x + buffer_length)
// are driven at exactly v0, and a new lattice layer is injected whenever the newest layer has
// moved one spacing downstream. Particles in the outflow buffer (buffer_length upstream of
// outflow_x) are driven at v0 too and removed beyond outflow_x. The liquid count then stays
// steady and the upstream velocity holds v0.
#pragma once

#include <cstdint>
#include <vector>

namespace wake {

struct ChannelFlow {
  double speed = 1.0;                       // v0 along +x, m/s
  double inflow_x = 0.0;                    // m
  double buffer_length = 1.0;               // m
  double outflow_x = 10.0;                  // m
  std::vector<double> layer_y, layer_z;     // lattice coordinates of one injected layer, m
  std::vector<double> layer_density;        // kg/m^3 per layer_z entry (hydrostatic)
  double newest_layer_x = 0.0;              // m, x of the most recently injected layer
  std::uint32_t next_id = 0;                // id of the next injected particle
  std::uint64_t injected = 0, removed = 0;  // counts, for diagnostics
};

}  // namespace wake
