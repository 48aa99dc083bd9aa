// The normalised divergence of paper Eq. 13 (Adami 2010 Eq. 20) is exact on linear fields: div x
// = 3 to round-off at every particle, interior or free surface, whatever subset of neighbours is
// summed; div (A x + b) = tr A where the neighbourhood is full (cubic symmetry of the lattice).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sample_states.h"
#include "surface/normalised_divergence.h"

namespace wake {
namespace {

constexpr int kHalf = 5;  // a 10 x 10 x 10 block

std::vector<double> divergenceOf(const SimulationState& s, const std::vector<Vec3>& field,
                                 const std::vector<std::uint8_t>& include = {}) {
  std::vector<double> out(s.liquid.size());
  std::vector<double> volume(s.liquid.size());
  for (std::size_t j = 0; j < volume.size(); ++j)
    volume[j] = s.liquid.mass[j] / s.liquid.density[j];
  normalisedDivergence(s, field, include, volume, out);
  return out;
}

bool interior(const Vec3& x, double h) {
  const double inner = kHalf * 0.05 - h;  // farther than h from every face
  return std::abs(x.x) < inner && std::abs(x.y) < inner && std::abs(x.z) < inner;
}

TEST(NormalisedDivergence, PositionFieldGivesThreeEverywhere) {
  auto s = test::latticeState(kHalf, [](Vec3) { return true; });
  std::vector<Vec3> field(s->liquid.position);
  for (Vec3& f : field) f += Vec3{0.3, -1.0, 2.0};  // a constant changes nothing
  const std::vector<double> div = divergenceOf(*s, field);
  int surface = 0;
  for (std::size_t i = 0; i < div.size(); ++i) {
    EXPECT_NEAR(div[i], 3.0, 1e-10) << "particle " << i;
    surface += interior(s->liquid.position[i], 0.1) ? 0 : 1;
  }
  EXPECT_GT(surface, 500);  // most of a 10^3 block lies within h of a face
}

TEST(NormalisedDivergence, SubsetOfNeighboursStillGivesThree) {
  auto s = test::latticeState(kHalf, [](Vec3) { return true; });
  std::vector<std::uint8_t> include(s->liquid.size());
  for (std::size_t i = 0; i < include.size(); ++i)
    include[i] = s->liquid.position[i].z > 0.1 ? 1 : 0;  // the top slab only
  const std::vector<double> div = divergenceOf(*s, s->liquid.position, include);
  for (std::size_t i = 0; i < div.size(); ++i)
    if (s->liquid.position[i].z > 0.1) {
      EXPECT_NEAR(div[i], 3.0, 1e-10) << "particle " << i;
    }
}

TEST(NormalisedDivergence, LinearFieldGivesItsTraceInTheInterior) {
  auto s = test::latticeState(kHalf, [](Vec3) { return true; });
  std::vector<Vec3> field;
  for (const Vec3& x : s->liquid.position)
    field.push_back({2.0 * x.x + 0.5 * x.y, -1.0 * x.y + 3.0 * x.z, 4.0 * x.z - x.x + 1.0});
  const std::vector<double> div = divergenceOf(*s, field);
  int checked = 0;
  for (std::size_t i = 0; i < div.size(); ++i)
    if (interior(s->liquid.position[i], 0.1)) {
      EXPECT_NEAR(div[i], 5.0, 1e-10) << "particle " << i;
      ++checked;
    }
  EXPECT_GT(checked, 100);
}

TEST(NormalisedDivergence, ConvergingFieldIsNegative) {
  auto s = test::latticeState(kHalf, [](Vec3) { return true; });
  std::vector<Vec3> field;
  for (const Vec3& x : s->liquid.position) field.push_back(-x);
  for (double d : divergenceOf(*s, field)) EXPECT_NEAR(d, -3.0, 1e-10);
}

}  // namespace
}  // namespace wake
