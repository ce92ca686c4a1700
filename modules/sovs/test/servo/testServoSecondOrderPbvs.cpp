// SPDX-License-Identifier: GPL-3.0-or-later
// SO-PBVS (20) on a free-flying camera: the error follows the PD dynamics (19) for both interaction matrices of the
// paper, large rotations converge, and the rotation of exactly pi stays finite.
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double dt = 1e-3; // control period (s)

// The two PBVS feature sets of the paper, rebuilt from the camera pose at each period.
struct PbvsTask {
  explicit PbvsTask(bool use_cMo, const vpHomogeneousMatrix &bMcd_, const vpHomogeneousMatrix &bMo_)
      : cMo(use_cMo), bMcd(bMcd_), bMo(bMo_),
        t(use_cMo ? vpFeatureTranslationSecondOrder::cMo : vpFeatureTranslationSecondOrder::cdMc),
        t_star(t.getFeatureTranslationType()), q(vpFeatureQuaternion::cdRc)
  {
    // L_s^2: s* = (c* t_o, 0); L_s^1: s* = 0.
    t_star.buildFrom(cMo ? bMcd.inverse() * bMo : vpHomogeneousMatrix());
    task.addFeature(t, t_star);
    task.addFeature(q);
    task.setGains(paperKp, paperKd);
  }

  void update(const vpHomogeneousMatrix &bMc)
  {
    const vpHomogeneousMatrix cdMc = bMcd.inverse() * bMc;
    t.buildFrom(cMo ? bMc.inverse() * bMo : cdMc);
    q.buildFrom(cdMc);
  }

  bool cMo;
  vpHomogeneousMatrix bMcd, bMo;
  vpFeatureTranslationSecondOrder t, t_star;
  vpFeatureQuaternion q;
  vpServoSecondOrder task;
};

// Runs the task from rest on the free-flying camera and returns the largest deviation of any error component from
// the closed-form critically damped solution, relative to |e(0)|.
double pdDeviation(bool use_cMo, double duration)
{
  const TableIScene scene;
  PbvsTask pbvs(use_cMo, scene.bMcd, scene.bMo);
  FreeFlyingCamera camera(scene.bMc0);
  const double lambda = paperKd / 2.;
  vpColVector e0;
  double worst = 0.;
  const unsigned int steps = static_cast<unsigned int>(duration / dt + 0.5);
  for (unsigned int k = 0; k <= steps; ++k) {
    pbvs.update(camera.wMc);
    const vpColVector a = pbvs.task.computeControlLaw(toVisp(camera.v));
    const vpColVector e = pbvs.task.getError();
    if (k == 0)
      e0 = e;
    // v(0) = 0, so e_dot(0) = L v(0) = 0.
    for (unsigned int i = 0; i < e.size(); ++i)
      worst = std::max(worst, std::fabs(e[i] - criticallyDamped(e0[i], 0., lambda, k * dt)));
    camera.step(toEigen(a), dt);
  }
  EXPECT_EQ(pbvs.task.getRank(), 6u);
  return worst / e0.frobeniusNorm();
}
} // namespace

// The law imposes e_ddot + kd e_dot + kp e = 0 exactly in continuous time (L square and invertible, e_dot = L v exact
// for a fixed s*). What remains is the zero-order hold of the 1 ms period, a delay of about dt/2 on a response whose
// rate is at most 1.25 lambda |e(0)| / e: about 0.06 % of |e(0)|. 0.5 % is the bound the brief asks for; a wrong
// Coriolis or L_dot term gives deviations of several percent.
TEST(ServoSecondOrderPbvs, PdDynamicsWithLs1)
{
  const double dev = pdDeviation(false, 5.);
  std::printf("SO-PBVS L_s^1 (cdMc, cdRc): max |e - e_PD| over 5 s = %.4f %% of |e(0)|\n", 100. * dev);
  EXPECT_LT(dev, 5e-3);
}

TEST(ServoSecondOrderPbvs, PdDynamicsWithLs2)
{
  const double dev = pdDeviation(true, 5.);
  std::printf("SO-PBVS L_s^2 (cMo, cdRc): max |e - e_PD| over 5 s = %.4f %% of |e(0)|\n", 100. * dev);
  EXPECT_LT(dev, 5e-3);
}

namespace
{
// Initial pose: 170 deg (or the given angle) about a skew axis plus a translation, from a desired pose facing the
// marker of Table I.
vpHomogeneousMatrix largeRotationStart(const vpHomogeneousMatrix &bMcd, double angle)
{
  const vpHomogeneousMatrix cdMc =
      makePose(rotationAbout(Eigen::Vector3d(1., 2., -1.), angle), Eigen::Vector3d(0.2, -0.1, 0.3));
  return bMcd * cdMc;
}
} // namespace

TEST(ServoSecondOrderPbvs, ConvergesFrom170Degrees)
{
  const TableIScene scene;
  for (bool use_cMo : {false, true}) {
    PbvsTask pbvs(use_cMo, scene.bMcd, scene.bMo);
    FreeFlyingCamera camera(largeRotationStart(scene.bMcd, vpMath::rad(170.)));
    double e_norm = 0., min_q0 = 1.;
    bool finite = true;
    double converged_at = -1.;
    for (unsigned int k = 0; k <= 6000; ++k) {
      pbvs.update(camera.wMc);
      const vpColVector a = pbvs.task.computeControlLaw(toVisp(camera.v));
      finite = finite && allFinite(a);
      e_norm = pbvs.task.getError().frobeniusNorm();
      min_q0 = std::min(min_q0, pbvs.q.get_q0());
      if (converged_at < 0. && e_norm < 1e-3)
        converged_at = k * dt;
      camera.step(toEigen(a), dt);
    }
    EXPECT_TRUE(finite);
    EXPECT_LT(e_norm, 1e-3) << (use_cMo ? "L_s^2" : "L_s^1");
    // q0 = cos(85 deg) at the start; the PD shrinks |q| monotonically, so q0 never goes below it.
    EXPECT_NEAR(min_q0, std::cos(vpMath::rad(85.)), 1e-9);
    std::printf("170 deg start, %s: |e| < 1e-3 after %.3f s, |e(6 s)| = %.2e\n", use_cMo ? "L_s^2" : "L_s^1",
                converged_at, e_norm);
  }
}

// At exactly pi, q0 = 0 and B_1 = [q]x / 2 loses rank along q, which is also the error direction: the pseudo-inverse
// drops that singular value (rank 5) and the angular command is zero, so from rest the rotation stays at pi (an
// unstable equilibrium of the law), while the translation is still driven. Nothing is NaN.
TEST(ServoSecondOrderPbvs, RotationOfPiStaysFiniteAndDropsRank)
{
  const TableIScene scene;
  PbvsTask pbvs(false, scene.bMcd, scene.bMo);
  const vpHomogeneousMatrix bMc = largeRotationStart(scene.bMcd, M_PI);
  pbvs.update(bMc);
  EXPECT_NEAR(pbvs.q.get_q0(), 0., 1e-12);

  const vpColVector a = pbvs.task.computeControlLaw(vpColVector(6, 0.));
  EXPECT_TRUE(allFinite(a));
  EXPECT_EQ(pbvs.task.getRank(), 5u);
  for (unsigned int i = 3; i < 6; ++i)
    EXPECT_NEAR(a[i], 0., 1e-9) << "angular acceleration " << i;
  // Linear part: L_t = cdRc, so a_lin = -kp cdRc^T cdtc.
  const Eigen::Matrix3d cdRc = rotationOf(scene.bMcd.inverse() * bMc);
  const Eigen::Vector3d expected = -paperKp * cdRc.transpose() * Eigen::Vector3d(0.2, -0.1, 0.3);
  for (unsigned int i = 0; i < 3; ++i)
    EXPECT_NEAR(a[i], expected[i], 1e-9);

  // Moving, the command is finite too.
  vpColVector v(6);
  v[0] = 0.1;
  v[2] = -0.05;
  v[3] = 0.3;
  v[5] = -0.2;
  EXPECT_TRUE(allFinite(pbvs.task.computeControlLaw(v)));
  EXPECT_EQ(pbvs.task.getRank(), 5u);
  std::printf("rotation of pi at rest: rank %u, a = %s\n", pbvs.task.getRank(),
              [&] {
                char buf[160];
                std::snprintf(buf, sizeof buf, "(%.3f %.3f %.3f | %.1e %.1e %.1e)", a[0], a[1], a[2], a[3], a[4], a[5]);
                return std::string(buf);
              }()
                  .c_str());
}
