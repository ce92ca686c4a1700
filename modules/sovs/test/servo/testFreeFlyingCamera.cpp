// SPDX-License-Identifier: GPL-3.0-or-later
// The free-flying camera of the test support, on which the servo tests rest, realises the classical acceleration it
// is given with negligible integration error.
#include <cstdio>

#include <gtest/gtest.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
double poseDistance(const vpHomogeneousMatrix &A, const vpHomogeneousMatrix &B)
{
  return (toEigen(vpMatrix(A)) - toEigen(vpMatrix(B))).cwiseAbs().maxCoeff();
}
} // namespace

TEST(FreeFlyingCamera, ConstantTwistIsTheExponential)
{
  // a = -[v x w; 0] keeps the body twist constant, and the pose is then exactly wMc0 exp(v T).
  Random rng(51);
  for (unsigned int k = 0; k < 10; ++k) {
    const vpHomogeneousMatrix wMc0 = rng.pose(1., M_PI);
    const Vector6 v = rng.twist(0.5, 1.);
    Vector6 a = Vector6::Zero();
    a.head<3>() = -v.head<3>().cross(v.tail<3>());
    FreeFlyingCamera camera(wMc0, v);
    for (unsigned int i = 0; i < 1000; ++i)
      camera.step(a, 1e-3);
    EXPECT_LT((camera.v - v).norm(), 1e-13);
    EXPECT_LT(poseDistance(camera.wMc, wMc0 * expTwist(v, 1.)), 1e-11);
  }
}

TEST(FreeFlyingCamera, VaryingTwistConvergesInTheSubsteps)
{
  // 5 s of 1 ms periods with a held, varying acceleration: 10 substeps (what the servo tests use) against 40. The
  // pose scheme is second order, so the difference is about 15/16 of the 10-substep error.
  const vpHomogeneousMatrix wMc0(0.1, -0.2, 0.5, 0.3, 0.2, -0.1);
  Vector6 v0;
  v0 << 0.2, -0.1, 0.3, 0.5, -0.4, 0.6;
  FreeFlyingCamera coarse(wMc0, v0), fine(wMc0, v0);
  for (unsigned int k = 0; k < 5000; ++k) {
    const double t = k * 1e-3;
    Vector6 a;
    a << 0.3 * std::cos(t), -0.2 * std::sin(2. * t), 0.1, 0.4 * std::sin(t), -0.3, 0.2 * std::cos(3. * t);
    coarse.step(a, 1e-3, 10);
    fine.step(a, 1e-3, 40);
  }
  const double pose_gap = poseDistance(coarse.wMc, fine.wMc), twist_gap = (coarse.v - fine.v).norm();
  std::printf("free-flyer, 10 vs 40 substeps over 5 s: pose %.1e, twist %.1e\n", pose_gap, twist_gap);
  EXPECT_LT(pose_gap, 1e-8);
  // RK4 on the twist: 5e4 substeps of 1e-4 s with O(h^5) local error, so only rounding (5e4 steps * eps) is left.
  EXPECT_LT(twist_gap, 1e-10);
}
