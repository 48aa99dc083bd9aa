// One filament per (obstacle, alpha-slab) and emission event (docs/method.md#filament-emission):
// the largest Re_i wins its slab, ties go to the lower boundary slot, output in ascending
// (obstacle, slab).
#include "synthesis/filament_emission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>

namespace wake {
namespace {

struct Case {
  BoundaryParticles boundary;
  SeparationResult separation;
  void add(const Vec3& x, std::uint16_t body, double re, bool separating = true) {
    boundary.add(x, {0.0, 0.0, 1.0}, body);
    separation.reynolds.push_back(re);
    if (separating) separation.points.push_back(static_cast<std::uint32_t>(boundary.size() - 1));
  }
};

// Slabs of width 0.2 m along e = +x: slab k holds floor(x / 0.2) = k.
TEST(PickOnePerSlab, LargestReynoldsNumberPerObstacleAndSlab) {
  Case c;
  c.add({0.05, 0.0, 0.0}, 1, 100.0);        // 0: body 1, slab 0
  c.add({0.15, 1.0, 0.0}, 1, 300.0);        // 1: body 1, slab 0, largest -> chosen
  c.add({0.19, 0.0, 2.0}, 1, 200.0);        // 2: body 1, slab 0
  c.add({0.25, 0.0, 0.0}, 1, 50.0);         // 3: body 1, slab 1, tie with 4 -> lower slot
  c.add({0.35, 0.0, 0.0}, 1, 50.0);         // 4: body 1, slab 1
  c.add({0.10, 0.0, 0.0}, 2, 10.0);         // 5: body 2, slab 0
  c.add({-0.05, 0.0, 0.0}, 1, 1.0);         // 6: body 1, slab -1, alone -> chosen
  c.add({0.45, 0.0, 0.0}, 1, 1e6, false);   // 7: not a separation point, ignored
  c.add({0.12, 0.0, 0.0}, 2, 20.0);         // 8: body 2, slab 0, beats 5
  c.add({0.30, 0.0, 0.0}, 1, 50.0 + 1e-9);  // 9: body 1, slab 1, beats the tie by a hair
  const auto chosen = pickOnePerSlab(c.separation, c.boundary, {1.0, 0.0, 0.0}, 0.2);
  EXPECT_EQ(chosen, (std::vector<std::uint32_t>{6, 1, 9, 8}));

  c.separation.reynolds[9] = 50.0;  // now a three-way tie in slab 1: slot 3
  EXPECT_EQ(pickOnePerSlab(c.separation, c.boundary, {1.0, 0.0, 0.0}, 0.2),
            (std::vector<std::uint32_t>{6, 1, 3, 8}));
  // Slabs 10 m wide: slab -1 holds x < 0 (slot 6), slab 0 the rest, one point per body there.
  EXPECT_EQ(pickOnePerSlab(c.separation, c.boundary, {1.0, 0.0, 0.0}, 10.0),
            (std::vector<std::uint32_t>{6, 1, 8}));
  // Along -x the slabs flip: x = 0.25 .. 0.35 in slab -2 (the tie: slot 3), 0.05 .. 0.19 in -1,
  // x = -0.05 in slab 0.
  EXPECT_EQ(pickOnePerSlab(c.separation, c.boundary, {-1.0, 0.0, 0.0}, 0.2),
            (std::vector<std::uint32_t>{3, 1, 6, 8}));
}

// Brute force on 400 random points (3 bodies, Re from 5 values so that ties are common), along
// a skew direction.
TEST(PickOnePerSlab, MatchesBruteForceOnRandomPoints) {
  std::mt19937 rng(20240607);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  std::uniform_int_distribution<int> body(1, 3), level(1, 5);
  std::bernoulli_distribution separating(0.7);
  Case c;
  for (int k = 0; k < 400; ++k)
    c.add({coord(rng), coord(rng), coord(rng)}, static_cast<std::uint16_t>(body(rng)),
          100.0 * level(rng), separating(rng));
  const Vec3 e = Vec3{1.0, 2.0, -0.5} / norm(Vec3{1.0, 2.0, -0.5});
  const double width = 0.25;
  std::map<std::pair<std::uint16_t, std::int64_t>, std::uint32_t> best;
  for (std::uint32_t s = 0; s < c.boundary.size(); ++s) {
    if (std::find(c.separation.points.begin(), c.separation.points.end(), s) ==
        c.separation.points.end())
      continue;
    const auto key = std::make_pair(
        c.boundary.body[s],
        static_cast<std::int64_t>(std::floor(dot(e, c.boundary.position[s]) / width)));
    auto it = best.find(key);
    if (it == best.end() || c.separation.reynolds[s] > c.separation.reynolds[it->second] ||
        (c.separation.reynolds[s] == c.separation.reynolds[it->second] && s < it->second))
      best[key] = s;
  }
  std::vector<std::uint32_t> expected;
  for (const auto& [key, s] : best) expected.push_back(s);
  const auto chosen = pickOnePerSlab(c.separation, c.boundary, e, width);
  EXPECT_EQ(chosen, expected);
  // At most one per (body, slab).
  std::set<std::pair<std::uint16_t, std::int64_t>> seen;
  for (const std::uint32_t s : chosen)
    EXPECT_TRUE(seen.insert({c.boundary.body[s], static_cast<std::int64_t>(std::floor(
                                                     dot(e, c.boundary.position[s]) / width))})
                    .second);
  EXPECT_GT(chosen.size(), 30u);  // the case is not trivial
}

}  // namespace
}  // namespace wake
