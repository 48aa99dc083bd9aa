// Detection of numerical blow-ups within the step that caused them: non-finite fields, density
// or speed beyond configured limits, liquid outside the domain. The first offending particle
// (lowest slot) is reported with its fields, so the message is the same for any thread count.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace wake {
struct SimulationState;

struct FaultLimits {
  double max_density_ratio = 2.0;  // rho / rho0 above this is a blow-up (WCSPH aims at ~1.01)
  double max_speed = 0.0;          // m/s; 0 means "the speed of sound", where WCSPH breaks down
};

class SimulationFault : public std::runtime_error {
 public:
  SimulationFault(const std::string& what, std::int64_t step, std::uint32_t particle_id)
      : std::runtime_error(what), step_(step), particle_id_(particle_id) {}
  std::int64_t step() const { return step_; }
  std::uint32_t particleId() const { return particle_id_; }

 private:
  std::int64_t step_;
  std::uint32_t particle_id_;
};

// Throws SimulationFault naming the step, the particle (id and slot) and its fields.
void checkForFaults(const SimulationState& state, const FaultLimits& limits);

}  // namespace wake
