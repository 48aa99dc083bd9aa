// The wake elements' budget (WakeParameters::element_budget): filaments removed whole, in either
// order (oldest = emission order, longest = most nodes first), until the rest hold at most
// budget x liquid-in-Cv nodes; vortex particles removed oldest first. Exact counts by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "synthesis/filament_wake_stages.h"
#include "synthesis/vortex_particle_stages.h"
#include "vortex/filament_set.h"
#include "vortex/vortex_particles.h"

namespace wake {
namespace {

// A closed ring of `n` nodes, radius 1 m, at height z.
std::vector<Vec3> ring(int n, double z) {
  std::vector<Vec3> nodes;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    nodes.push_back({std::cos(a), std::sin(a), z});
  }
  return nodes;
}

// 5 filaments born in this order with 30, 10, 50, 20, 40 nodes = 150; Gamma tags them 1..5.
FilamentSet fiveFilaments() {
  FilamentSet fs;
  const int counts[] = {30, 10, 50, 20, 40};
  for (int f = 0; f < 5; ++f) fs.add(ring(counts[f], f), f + 1.0, 0.05);
  return fs;
}

std::vector<double> tags(const FilamentSet& fs) {
  std::vector<double> out;
  for (const Filament& f : fs.filaments()) out.push_back(f.circulation);
  return out;
}

TEST(ElementBudget, RemovesTheOldestFilamentsUntilTheRestFit) {
  using R = WakeParameters::BudgetRemoval;
  FilamentSet fs = fiveFilaments();
  ASSERT_EQ(fs.nodeCount(), 150u);
  EXPECT_EQ(enforceElementBudget(fs, 0.0, 10, R::kOldest), 0u);   // 0: no bound
  EXPECT_EQ(enforceElementBudget(fs, 1.0, 150, R::kOldest), 0u);  // exactly at the budget: kept
  // Budget 0.5 x 200 = 100: dropping the oldest (30) leaves 120, the next (10) 110, then 50: 60.
  EXPECT_EQ(enforceElementBudget(fs, 0.5, 200, R::kOldest), 3u);
  EXPECT_EQ(fs.nodeCount(), 60u);
  EXPECT_EQ(tags(fs), (std::vector<double>{4.0, 5.0}));
  EXPECT_EQ(fs.filament(0).first_node, 0u);
  // A budget below the newest filament's size removes all.
  EXPECT_EQ(enforceElementBudget(fs, 1.0, 10, R::kOldest), 2u);
  EXPECT_EQ(fs.filamentCount(), 0u);
}

TEST(ElementBudget, RemovesTheLongestFilamentsFirstKeepingTheRestInOrder) {
  using R = WakeParameters::BudgetRemoval;
  FilamentSet fs = fiveFilaments();
  // Budget 100: the longest (50) leaves 100, which fits.
  EXPECT_EQ(enforceElementBudget(fs, 1.0, 100, R::kLongest), 1u);
  EXPECT_EQ(tags(fs), (std::vector<double>{1.0, 2.0, 4.0, 5.0}));
  // Budget 45: 40 goes (60 left), then 30 (30 left).
  EXPECT_EQ(enforceElementBudget(fs, 1.0, 45, R::kLongest), 2u);
  EXPECT_EQ(tags(fs), (std::vector<double>{2.0, 4.0}));
  EXPECT_EQ(fs.nodeCount(), 30u);
  // Ties go oldest first: two of 20 nodes, budget 25 removes the older one (born first).
  FilamentSet tie;
  tie.add(ring(20, 0), 1.0, 0.05);
  tie.add(ring(20, 1), 2.0, 0.05);
  EXPECT_EQ(enforceElementBudget(tie, 1.0, 25, R::kLongest), 1u);
  EXPECT_EQ(tags(tie), (std::vector<double>{2.0}));
}

TEST(ElementBudget, RemovesTheOldestVortexParticles) {
  VortexParticles vp;
  for (int p = 0; p < 10; ++p) vp.add({0.1 * p, 0.0, 0.0}, {0.0, 0.0, 1.0}, 1e-3, 0.1 * p);
  EXPECT_EQ(enforceElementBudget(vp, 0.0, 1), 0u);   // no bound
  EXPECT_EQ(enforceElementBudget(vp, 0.5, 20), 0u);  // 10 allowed, 10 alive
  // 0.75 x 8 = 6 allowed: the 4 oldest (born at 0, 0.1, 0.2, 0.3 s) go.
  EXPECT_EQ(enforceElementBudget(vp, 0.75, 8), 4u);
  ASSERT_EQ(vp.size(), 6u);
  EXPECT_DOUBLE_EQ(vp.birth_time.front(), 0.4);
  EXPECT_DOUBLE_EQ(vp.position.front().x, 0.4);
  EXPECT_DOUBLE_EQ(vp.birth_time.back(), 0.9);
}

}  // namespace
}  // namespace wake
