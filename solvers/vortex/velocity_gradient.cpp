#include "vortex/velocity_gradient.h"

#include <cstddef>
#include <stdexcept>

#include "core/neighbour_lists.h"

namespace wake {
namespace {

// About 40 neighbours per point: below this many points the whole call takes less time than
// starting the OpenMP team.
constexpr std::size_t kMinPointsForThreads = 2048;

Mat3 gradientAt(const Vec3& x, std::span<const std::uint32_t> neighbours,
                const LiquidParticles& liquid, const SmoothingKernel& kernel,
                std::span<const Vec3> subtract) {
  auto velocity = [&](std::uint32_t j) {
    return subtract.empty() ? liquid.velocity[j] : liquid.velocity[j] - subtract[j];
  };
  const double h = kernel.supportRadius();
  // Pass 1: Shepard means of velocity and position over the particles strictly inside the support
  // (a grid radius larger than h may list particles where W = 0; they do not count).
  double weight = 0.0;
  Vec3 u_bar, x_bar;
  int count = 0;
  for (const std::uint32_t j : neighbours) {
    const double r = norm(x - liquid.position[j]);
    if (r >= h) continue;
    const double vw = liquid.mass[j] / liquid.density[j] * kernel.value(r);
    weight += vw;
    u_bar += vw * velocity(j);
    x_bar += vw * liquid.position[j];
    ++count;
  }
  if (count < kMinGradientNeighbours || !(weight > 0.0)) return Mat3::Zero();
  u_bar = u_bar / weight;
  x_bar = x_bar / weight;

  // Pass 2: A and L, both centred on the Shepard means (see the header for why).
  Mat3 a = Mat3::Zero(), l = Mat3::Zero();
  for (const std::uint32_t j : neighbours) {
    const Vec3 xij = x - liquid.position[j];
    const double r = norm(xij);
    if (r >= h) continue;
    const Vec3 vgrad = (liquid.mass[j] / liquid.density[j]) * kernel.gradient(xij, r);
    addOuter(a, velocity(j) - u_bar, vgrad);
    addOuter(l, liquid.position[j] - x_bar, vgrad);
  }
  const std::optional<Mat3> l_inv = renormalisationInverse(l);
  return l_inv ? Mat3(a * *l_inv) : Mat3(Mat3::Zero());
}

}  // namespace

void sphVelocityGradient(std::span<const Vec3> points, const LiquidParticles& liquid,
                         const NeighbourSearch& liquid_grid, const SmoothingKernel& kernel,
                         std::span<Mat3> out, std::span<const Vec3> subtract) {
  if (!subtract.empty() && subtract.size() != liquid.size()) {
    throw std::invalid_argument("sphVelocityGradient: subtract must have one entry per particle");
  }
  if (out.size() != points.size()) {
    throw std::invalid_argument("sphVelocityGradient: points and out differ in size");
  }
  if (liquid_grid.pointCount() != liquid.size()) {
    throw std::invalid_argument("sphVelocityGradient: grid was not built over liquid.position");
  }
  if (liquid_grid.radius() < kernel.supportRadius()) {
    throw std::invalid_argument("sphVelocityGradient: grid radius is smaller than the kernel's h");
  }
  NeighbourLists lists;
  liquid_grid.query(points, lists);
  const auto n = static_cast<std::ptrdiff_t>(points.size());
#pragma omp parallel for schedule(static) if (points.size() >= kMinPointsForThreads)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    out[i] = gradientAt(points[i], lists.of(i), liquid, kernel, subtract);
  }
}

}  // namespace wake
