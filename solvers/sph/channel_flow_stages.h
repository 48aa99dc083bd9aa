// The two stages of the open-channel boundary condition (core/channel_flow.h).
#pragma once

namespace wake {
struct SimulationState;

// Before the time step: particles in the inflow buffer and in the outflow buffer (the same length
// upstream of the outflow plane) get v = v0 and a = 0, so integration moves them at v0. Without
// the outflow buffer the liquid would fall off the open end and drain the channel.
void driveChannelBuffers(SimulationState& state);

// After integration: inject a layer at the inflow each time the newest one has moved a spacing,
// remove particles beyond the outflow plane.
void exchangeChannelLiquid(SimulationState& state);

}  // namespace wake
