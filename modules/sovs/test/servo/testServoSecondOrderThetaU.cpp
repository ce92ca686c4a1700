// SPDX-License-Identifier: GPL-3.0-or-later
// SO-PBVS (20) on a free-flying camera with the rotation vector theta u beside the quaternion: at rest the first
// angular acceleration is kp theta for theta u and 2 kp tan(theta / 2) for the quaternion (closed forms), and from
// 179 deg the theta u law converges with angular accelerations that never exceed the first one by more than the
// 1 ms hold.
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureThetaUSecondOrder.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double dt = 1e-3; // control period (s)
const Eigen::Vector3d axis = Eigen::Vector3d(1., 2., -1.).normalized();

// L_s^1 with the orientation feature Rotation (cdRc), rebuilt from the camera pose at each period.
template <typename Rotation, typename Type> struct Task {
  Task(const vpHomogeneousMatrix &bMcd_, Type type)
      : bMcd(bMcd_), t(vpFeatureTranslationSecondOrder::cdMc), t_star(vpFeatureTranslationSecondOrder::cdMc), r(type)
  {
    t_star.buildFrom(vpHomogeneousMatrix());
    task.addFeature(t, t_star);
    task.addFeature(r);
    task.setGains(paperKp, paperKd);
  }
  void update(const vpHomogeneousMatrix &bMc)
  {
    const vpHomogeneousMatrix cdMc = bMcd.inverse() * bMc;
    t.buildFrom(cdMc);
    r.buildFrom(cdMc);
  }
  vpHomogeneousMatrix bMcd;
  vpFeatureTranslationSecondOrder t, t_star;
  Rotation r;
  vpServoSecondOrder task;
};
typedef Task<vpFeatureThetaUSecondOrder,
             vpFeatureThetaUSecondOrder::vpFeatureThetaUSecondOrderRotationRepresentationType>
    ThetaUTask;
typedef Task<vpFeatureQuaternion, vpFeatureQuaternion::vpFeatureQuaternionRotationRepresentationType> QuaternionTask;

// Table I's desired pose, the camera turned by angle about a skew axis and moved by 0.3 m.
vpHomogeneousMatrix start(const vpHomogeneousMatrix &bMcd, double angle)
{
  return bMcd * makePose(rotationAbout(axis, angle), Eigen::Vector3d(0.2, -0.1, 0.2));
}

Eigen::Vector3d angularPart(const vpColVector &a)
{
  return Eigen::Vector3d(a[3], a[4], a[5]);
}
} // namespace

// At rest, e = theta u (or sin(theta/2) u), L_w u = u (or q0/2 u) and L_dot = 0: the angular acceleration is
// -kp theta u and -2 kp tan(theta / 2) u. The two are computed by different paths (SVD pseudo-inverse of L against a
// closed form); 1e-9 relative is a few hundred times the rounding of the SVD at q0 = cos(89.5 deg).
TEST(ServoSecondOrderThetaU, FirstCommandAtRestIsTheClosedForm)
{
  const TableIScene scene;
  for (double deg : {30., 90., 150., 170., 179., 179.9}) {
    const double theta = vpMath::rad(deg);
    const vpHomogeneousMatrix bMc = start(scene.bMcd, theta);
    ThetaUTask tu(scene.bMcd, vpFeatureThetaUSecondOrder::cdRc);
    QuaternionTask q(scene.bMcd, vpFeatureQuaternion::cdRc);
    tu.update(bMc);
    q.update(bMc);
    const Eigen::Vector3d a_tu = angularPart(tu.task.computeControlLaw(vpColVector(6, 0.)));
    const Eigen::Vector3d a_q = angularPart(q.task.computeControlLaw(vpColVector(6, 0.)));
    const Eigen::Vector3d expected_tu = -paperKp * theta * axis;
    const Eigen::Vector3d expected_q = -2. * paperKp * std::tan(0.5 * theta) * axis;
    EXPECT_LT((a_tu - expected_tu).norm(), 1e-9 * expected_tu.norm()) << deg << " deg";
    EXPECT_LT((a_q - expected_q).norm(), 1e-9 * expected_q.norm()) << deg << " deg";
    EXPECT_EQ(tu.task.getRank(), 6u);
    std::printf("%6.1f deg at rest: |a_w| theta-u %.4f (kp theta %.4f), quaternion %.4f (2 kp tan(theta/2) %.4f) "
                "rad/s^2\n",
                deg, a_tu.norm(), expected_tu.norm(), a_q.norm(), expected_q.norm());
  }
}

// From 179 deg the theta u error follows the critically damped PD along the fixed axis u (L_w u = u, and L_dot v = 0
// for v along u), so the angular acceleration, -kp e - kd e_dot, is largest at t = 0: kp theta0. The 1 ms hold and the
// Lv estimate of e_dot move it by far less than the 1 % allowed.
TEST(ServoSecondOrderThetaU, ConvergesFrom179DegreesWithinTheFirstAcceleration)
{
  const TableIScene scene;
  const double theta0 = vpMath::rad(179.);
  ThetaUTask tu(scene.bMcd, vpFeatureThetaUSecondOrder::cdRc);
  FreeFlyingCamera camera(start(scene.bMcd, theta0));
  double peak = 0., e_norm = 0., converged_at = -1.;
  for (unsigned int k = 0; k <= 6000; ++k) {
    tu.update(camera.wMc);
    const vpColVector a = tu.task.computeControlLaw(toVisp(camera.v));
    ASSERT_TRUE(allFinite(a));
    peak = std::max(peak, angularPart(a).norm());
    e_norm = tu.task.getError().frobeniusNorm();
    if (converged_at < 0. && e_norm < 1e-3)
      converged_at = k * dt;
    camera.step(toEigen(a), dt);
  }
  EXPECT_LT(e_norm, 1e-4);
  EXPECT_GT(converged_at, 0.);
  EXPECT_LE(peak, 1.01 * paperKp * theta0);
  EXPECT_GE(peak, paperKp * theta0 * (1. - 1e-9));
  std::printf("179 deg start, theta-u: |e| < 1e-3 after %.3f s, |e(6 s)| = %.2e, peak |a_w| = %.4f = %.6f kp theta0\n",
              converged_at, e_norm, peak, peak / (paperKp * theta0));
}
