// CSF geometry on sampled balls (paper Eqs. 11-13): colour 1 inside, the surface set, unit normals
// pointing inwards, and the curvature kappa = -div n against the exact 2/R; the force of Eq. 14
// pulls surface particles inwards and leaves the others alone.
//
// Exact answer 2/R, tolerance 10 %, for a ball whose surface is smooth at the particle scale
// (concentric shells) with the tangential normalisation. A lattice-sampled ball has a staircase
// surface (steps of one spacing, smoothed over only two spacings by the kernel): its normals turn
// by up to 90 degrees at the steps, and the mean kappa measures the staircase, not the sphere; it
// does not converge with R (measured 2.1-2.5 x 2/R normalised, 1.6-1.8 tangential, for R = 8-16
// spacings). It is printed, and checked for sign only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sample_states.h"
#include "surface/csf_surface_tension.h"

namespace wake {
namespace {

constexpr double kSpacing = 0.05, kH = 0.1;

struct BallGeometry {
  std::unique_ptr<SimulationState> state;
  SurfaceTensionField field;
};

using Curvature = SurfaceTensionParameters::Curvature;

BallGeometry ball(double radius_spacings, Curvature mode = Curvature::kTangential,
                  bool shells = false) {
  const double radius = radius_spacings * kSpacing;
  BallGeometry b;
  b.state = shells ? test::shellBallState(radius)
                   : test::latticeState(static_cast<int>(radius_spacings) + 1,
                                        [radius](Vec3 x) { return norm(x) < radius; });
  SurfaceTensionParameters params;
  params.curvature = mode;
  computeSurfaceGeometry(*b.state, params, b.field);
  return b;
}

struct Stats {
  double mean = 0.0, sd = 0.0;
  std::size_t count = 0;
};

Stats curvatureStats(const BallGeometry& b) {
  Stats st;
  for (std::size_t i = 0; i < b.field.curvature.size(); ++i)
    if (b.field.on_surface[i]) {
      st.mean += b.field.curvature[i];
      st.sd += b.field.curvature[i] * b.field.curvature[i];
      ++st.count;
    }
  st.mean /= static_cast<double>(st.count);
  st.sd = std::sqrt(std::max(st.sd / static_cast<double>(st.count) - st.mean * st.mean, 0.0));
  return st;
}

TEST(CsfGeometry, ColourAndNormalsOfABall) {
  const BallGeometry b = ball(8.0);
  const LiquidParticles& f = b.state->liquid;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double r = norm(f.position[i]);
    if (r < 8.0 * kSpacing - kH - 1e-9) {
      // A full neighbourhood: c = 1 there, so its gradient vanishes to the sampling's symmetry.
      EXPECT_LT(norm(b.field.colour_gradient[i]), 0.05 / kH) << "interior particle " << i;
      EXPECT_FALSE(b.field.on_surface[i]) << "interior particle " << i;
    }
    if (b.field.on_surface[i]) {
      EXPECT_NEAR(norm(b.field.normal[i]), 1.0, 1e-12);
      EXPECT_LT(dot(b.field.normal[i], f.position[i]), 0.0) << "normal must point inwards";
    }
  }
  EXPECT_GT(b.field.surfaceCount(), 300u);
}

// Mean and standard deviation of kappa / (2/R) over the surface particles.
Stats report(const char* sampling, Curvature mode, double radius_spacings, bool shells) {
  const BallGeometry b = ball(radius_spacings, mode, shells);
  const Stats st = curvatureStats(b);
  const double exact = 2.0 / (radius_spacings * kSpacing);
  std::printf(
      "%s ball, %s, R = %2.0f spacings: %zu surface particles, kappa / (2/R) mean %.3f, "
      "sd %.3f\n",
      sampling, mode == Curvature::kTangential ? "tangential" : "normalised", radius_spacings,
      st.count, st.mean / exact, st.sd / exact);
  return {st.mean / exact, st.sd / exact, st.count};
}

TEST(CsfGeometry, CurvatureOfShellBallsWithinTenPercent) {
  for (double radius_spacings : {8.0, 12.0, 16.0}) {
    const Stats t = report("shell", Curvature::kTangential, radius_spacings, true);
    EXPECT_NEAR(t.mean, 1.0, 0.10) << "R = " << radius_spacings << " spacings";
    EXPECT_LT(t.sd, 0.15);
    const Stats n = report("shell", Curvature::kNormalised, radius_spacings, true);
    // Eq. 13's normalisation overestimates by its thin-band bias (see the parameters): measured
    // 1.605, 1.569, 1.551 of 2/R at R = 8, 12, 16 spacings, sd 0.08-0.11. The band pins that
    // bias, so a change of the normalisation or of the surface set shows here.
    EXPECT_GT(n.mean, 1.45);
    EXPECT_LT(n.mean, 1.70);
    EXPECT_LT(n.sd, 0.15);
  }
}

TEST(CsfGeometry, CurvatureOfLatticeBallsHasTheRightSign) {
  for (double radius_spacings : {8.0, 12.0, 16.0})
    for (Curvature mode : {Curvature::kNormalised, Curvature::kTangential})
      EXPECT_GT(report("lattice", mode, radius_spacings, false).mean, 0.0);
}

TEST(CsfForce, PullsSurfaceParticlesInwardsOnly) {
  BallGeometry b = ball(8.0);
  LiquidParticles& f = b.state->liquid;
  for (Vec3& a : f.acceleration) a = {};
  applySurfaceTension(*b.state, 0.0728, 2.0, b.field);
  Vec3 net{};
  std::size_t inward = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    net += f.acceleration[i] * f.mass[i];
    if (!b.field.on_surface[i]) {
      EXPECT_EQ(f.acceleration[i], Vec3{});
    }
    if (b.field.on_surface[i] && dot(f.acceleration[i], f.position[i]) < 0.0) ++inward;
  }
  EXPECT_GT(static_cast<double>(inward), 0.9 * static_cast<double>(b.field.surfaceCount()));
  EXPECT_LT(norm(net), 1e-12);  // the ball is symmetric: no net force
}

}  // namespace
}  // namespace wake
