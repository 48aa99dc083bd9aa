#include "vortex/self_induction.h"

#include <algorithm>

namespace wake {

void SelfInductionIntegrator::velocityAt(const FilamentSet& filaments, const std::vector<Vec3>& at,
                                         std::vector<Vec3>& u) {
  stage_ = filaments;
  std::copy(at.begin(), at.end(), stage_.nodes().begin());
  u.resize(at.size());
  inducedVelocity(stage_, stage_.nodes(), u, options_);
}

void SelfInductionIntegrator::step(FilamentSet& filaments, double dt) {
  const auto nodes = filaments.nodes();
  const std::size_t n = nodes.size();
  x0_.assign(nodes.begin(), nodes.end());
  xs_.resize(n);
  auto stage = [&](const std::vector<Vec3>& k, double h) {
    for (std::size_t i = 0; i < n; ++i) xs_[i] = x0_[i] + h * k[i];
  };

  velocityAt(filaments, x0_, k1_);
  if (scheme_ == TimeIntegrator::kHeun) {
    stage(k1_, dt);
    velocityAt(filaments, xs_, k2_);
    for (std::size_t i = 0; i < n; ++i) nodes[i] = x0_[i] + (0.5 * dt) * (k1_[i] + k2_[i]);
    return;
  }
  stage(k1_, 0.5 * dt);
  velocityAt(filaments, xs_, k2_);
  stage(k2_, 0.5 * dt);
  velocityAt(filaments, xs_, k3_);
  stage(k3_, dt);
  velocityAt(filaments, xs_, k4_);
  for (std::size_t i = 0; i < n; ++i) {
    nodes[i] = x0_[i] + (dt / 6.0) * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  }
}

}  // namespace wake
