#include "mesh/mesh_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "mesh/cylinder_mesh.h"
#include "test_helpers.h"

namespace wake {
namespace {

// The paper's resolution: support radius h = 0.5 m, spacing h / 2.
constexpr double kSpacing = 0.25;
const Vec3 kFlowX{1, 0, 0};

// Sizes that reproduce the paper's boundary counts at kSpacing (4,210 and 12,642 particles).
constexpr double kPaperCylinderRadius = 2.0, kPaperCylinderHeight = 21.03;
constexpr double kPaperBunnyScale = 19.21;

MeshPlacement bunnyPlacement(double scale) {
  MeshPlacement p;
  p.y_up = true;
  p.centre_base = true;
  p.scale = scale;
  return p;
}

// Bunny tests skip, with the reason, when the bunny was not extracted at configure time.
class BunnySampler : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_regular_file(WAKE_BUNNY_MESH)) {
      GTEST_SKIP() << "Stanford bunny not found at " << WAKE_BUNNY_MESH
                   << " (install Debian's libcgal-demo, which ships "
                      "/usr/share/doc/libcgal-dev/data.tar.gz, then re-run cmake)";
    }
  }
};

// Every normal is unit length and points out of the solid: p + eps n is outside, p - eps n
// inside. eps = 1 % of the spacing is far below any feature of the test shapes.
void expectOutwardNormals(const TriangleMesh& mesh, const SampledSurface& s) {
  const MeshInsideTest inside(mesh);
  const double eps = 0.01 * s.spacing;
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    EXPECT_NEAR(norm(s.normals[i]), 1.0, 1e-12);
    if (inside.contains(s.positions[i] + eps * s.normals[i]) ||
        !inside.contains(s.positions[i] - eps * s.normals[i])) {
      ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0u) << "of " << s.positions.size() << " particles";
}

// The paper's particle count within 1 %, and nearest-neighbour distances within 0.8-1.2 spacings
// with the median within 5 % of one spacing.
void expectEvenSpacingAtCount(const char* name, const SampledSurface& s, double paper_count) {
  const auto stats = test::spacingStats(s.positions, kSpacing);
  test::reportSpacing(name, s.positions.size(), stats);
  EXPECT_NEAR(static_cast<double>(s.positions.size()), paper_count, 0.01 * paper_count);
  EXPECT_GE(stats.min, 0.8);
  EXPECT_LE(stats.max, 1.2);
  EXPECT_NEAR(stats.median, 1.0, 0.05);
}

TEST(MeshSampler, CylinderSpacingIsEvenAtPaperCount) {
  const TriangleMesh mesh = makeCylinderMesh(kPaperCylinderRadius, kPaperCylinderHeight, 256);
  expectEvenSpacingAtCount("cylinder", sampleMesh(mesh, kSpacing, kFlowX, 42), 4210);
}

TEST_F(BunnySampler, SpacingIsEvenAtPaperCount) {
  expectEvenSpacingAtCount(
      "bunny",
      sampleMeshFile(WAKE_BUNNY_MESH, bunnyPlacement(kPaperBunnyScale), kSpacing, kFlowX, 42),
      12642);
}

TEST(MeshSampler, CylinderNormalsPointOutward) {
  const TriangleMesh mesh = makeCylinderMesh(1.0, 3.0, 128);
  expectOutwardNormals(mesh, sampleMesh(mesh, kSpacing, kFlowX, 3));
}

TEST_F(BunnySampler, NormalsPointOutward) {
  TriangleMesh mesh = readTriangleMesh(WAKE_BUNNY_MESH);
  applyPlacement(bunnyPlacement(8.0), mesh);
  expectOutwardNormals(mesh, sampleMesh(mesh, kSpacing, kFlowX, 5));
}

TEST_F(BunnySampler, PlacementPutsBaseAtOrigin) {
  const SampledSurface s =
      sampleMeshFile(WAKE_BUNNY_MESH, bunnyPlacement(4.0), kSpacing, kFlowX, 1);
  EXPECT_NEAR(s.bbox_min.z, 0.0, 1e-12);
  EXPECT_NEAR(s.bbox_min.x + s.bbox_max.x, 0.0, 1e-12);
  EXPECT_NEAR(s.bbox_min.y + s.bbox_max.y, 0.0, 1e-12);
  // The Stanford bunny is taller than it is deep once +y is up (file extents 0.99 vs 0.77).
  EXPECT_GT(s.bbox_max.z - s.bbox_min.z, s.bbox_max.y - s.bbox_min.y);
}

TEST(MeshSampler, CountScalesWithAreaOverSpacingSquared) {
  const TriangleMesh mesh = makeCylinderMesh(1.0, 3.0, 128);
  const double area = surfaceArea(mesh);
  const auto coarse = sampleMesh(mesh, 0.2, kFlowX, 9).positions.size();
  const auto fine = sampleMesh(mesh, 0.1, kFlowX, 9).positions.size();
  EXPECT_NEAR(static_cast<double>(fine) / static_cast<double>(coarse), 4.0, 0.02 * 4.0);
  const double c = SamplingOptions{}.area_per_particle;
  EXPECT_NEAR(static_cast<double>(coarse), area / (c * 0.2 * 0.2), 1.0);
  EXPECT_NEAR(static_cast<double>(fine), area / (c * 0.1 * 0.1), 1.0);
}

TEST(MeshSampler, SameSeedSameParticlesOtherSeedOthers) {
  const TriangleMesh mesh = makeCylinderMesh(1.0, 2.0, 64);
  const SampledSurface a = sampleMesh(mesh, kSpacing, kFlowX, 17);
  const SampledSurface b = sampleMesh(mesh, kSpacing, kFlowX, 17);
  const SampledSurface c = sampleMesh(mesh, kSpacing, kFlowX, 18);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]);
  ASSERT_EQ(a.positions.size(), c.positions.size());
  EXPECT_FALSE(a.positions[0] == c.positions[0]);
}

TEST(MeshSampler, ParticlesLieOnTheSurface) {
  const double radius = 1.0, height = 3.0;
  const SampledSurface s = sampleMesh(makeCylinderMesh(radius, height, 512), kSpacing, kFlowX, 4);
  // Inscribed 512-gon: the side is within R (1 - cos(pi / 512)) ~ 2e-5 m of the circle.
  for (const Vec3& p : s.positions) {
    const double r = std::hypot(p.x, p.y);
    const bool on_side = std::abs(r - radius) < 3e-5;
    const bool on_cap =
        r <= radius + 1e-12 && (std::abs(p.z) < 1e-12 || std::abs(p.z - height) < 1e-12);
    EXPECT_TRUE(on_side || on_cap) << p.x << ' ' << p.y << ' ' << p.z;
  }
}

TEST(MeshSampler, CharacteristicLengthIsCylinderDiameter) {
  const double radius = 1.5;
  const TriangleMesh mesh = makeCylinderMesh(radius, 4.0, 256);
  for (const Vec3& flow : {Vec3{1, 0, 0}, Vec3{1, 1, 0.2}}) {
    const SampledSurface s = sampleMesh(mesh, kSpacing, flow, 8);
    ASSERT_EQ(s.characteristic_length.size(), s.positions.size());
    for (const double length : s.characteristic_length) {
      EXPECT_LE(length, 2 * radius + 1e-9);
      EXPECT_GE(length, 2 * radius - kSpacing);
    }
  }
}

TEST(MeshSampler, RejectsBadArguments) {
  const TriangleMesh mesh = makeCylinderMesh(1.0, 1.0, 32);
  EXPECT_THROW(sampleMesh(mesh, 0.0, kFlowX, 1), std::invalid_argument);
  EXPECT_THROW(sampleMesh(mesh, kSpacing, Vec3{0, 0, 1}, 1), std::invalid_argument);
}

TEST(MeshInsideTest, ClassifiesPointsOfACylinder) {
  const MeshInsideTest inside(makeCylinderMesh(1.0, 2.0, 128));
  EXPECT_TRUE(inside.contains({0, 0, 1}));
  EXPECT_TRUE(inside.contains({0.95, 0, 1.9}));
  EXPECT_FALSE(inside.contains({1.05, 0, 1}));
  EXPECT_FALSE(inside.contains({0, 0, 2.05}));
  EXPECT_FALSE(inside.contains({0, 0, -0.05}));
  EXPECT_EQ(inside.countInside({{0, 0, 1}, {0.5, 0.5, 0.5}, {2, 0, 1}, {0, 0, 3}}), 2u);
}

}  // namespace
}  // namespace wake
