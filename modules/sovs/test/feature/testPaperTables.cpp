// SPDX-License-Identifier: GPL-3.0-or-later
// Tables I and II of the paper: the features computed from the printed poses reproduce the printed values to the
// printed digits. Poses are (x, y, z, thx, thy, thz) in the base frame with R = Rz Ry Rx.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
struct PrintedTable {
  vpHomogeneousMatrix bMc, bMcd, bMo;
  double cdtc[3], q[3], cto[3], cdto[3]; // s = (cd t_c, q), c t_o, and s* translation cd t_o
};

// The tables truncate to 3 decimals (Table I prints q3 = -0.5778 as -0.577 and c t_o z = 1.7849 as 1.784), so a
// computed value reproduces a printed one when it has the same sign and exceeds it in magnitude by less than 0.001.
// The 1e-9 slack covers floating-point ties only; rounding instead of truncation would fail 9 of the 12 Table I values.
::testing::AssertionResult truncatesTo(double computed, double printed)
{
  const double excess = (printed < 0. ? -1. : 1.) * (computed - printed);
  if (excess >= -1e-9 && excess < 1e-3)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << computed << " does not truncate to the printed " << printed;
}

void checkTable(const char *name, const PrintedTable &T)
{
  const vpHomogeneousMatrix cdMc = T.bMcd.inverse() * T.bMc;
  const vpHomogeneousMatrix cMo = T.bMc.inverse() * T.bMo;
  const vpHomogeneousMatrix cdMo = T.bMcd.inverse() * T.bMo;

  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  vpFeatureTranslationSecondOrder t_o(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureTranslationSecondOrder t_o_star(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureTranslationSecondOrder t_star(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q_star(vpFeatureQuaternion::cdRc);
  t.buildFrom(cdMc);
  q.buildFrom(cdMc);
  t_o.buildFrom(cMo);
  t_o_star.buildFrom(cdMo);
  t_star.buildFrom(vpHomogeneousMatrix());
  q_star.buildFrom(vpHomogeneousMatrix());

  double worst = 0.;
  for (unsigned int i = 0; i < 3; ++i) {
    const double dev[4] = {t.get_s()[i] - T.cdtc[i], q.get_s()[i] - T.q[i], t_o.get_s()[i] - T.cto[i],
                           t_o_star.get_s()[i] - T.cdto[i]};
    for (double d : dev)
      worst = std::max(worst, std::fabs(d));
    EXPECT_TRUE(truncatesTo(t.get_s()[i], T.cdtc[i])) << name << " c*t_c[" << i << "]";
    EXPECT_TRUE(truncatesTo(q.get_s()[i], T.q[i])) << name << " q[" << i << "]";
    EXPECT_TRUE(truncatesTo(t_o.get_s()[i], T.cto[i])) << name << " c t_o[" << i << "]";
    EXPECT_TRUE(truncatesTo(t_o_star.get_s()[i], T.cdto[i])) << name << " c*t_o[" << i << "]";
    // s* = (0, 0) for the cdMc/cdRc pair at the desired pose.
    EXPECT_NEAR(t_star.get_s()[i], 0., 1e-15);
    EXPECT_NEAR(q_star.get_s()[i], 0., 1e-15);
  }
  EXPECT_GT(q.get_q0(), 0.);
  std::printf("%s: s = (%.4f %.4f %.4f | %.4f %.4f %.4f), c t_o = (%.4f %.4f %.4f), c* t_o = (%.4f %.4f %.4f); "
              "largest deviation from the printed values %.2e\n",
              name, t.get_s()[0], t.get_s()[1], t.get_s()[2], q.get_s()[0], q.get_s()[1], q.get_s()[2], t_o.get_s()[0],
              t_o.get_s()[1], t_o.get_s()[2], t_o_star.get_s()[0], t_o_star.get_s()[1], t_o_star.get_s()[2], worst);
}
} // namespace

TEST(PaperTables, TableISimulation)
{
  // The poses as vpPaperScene holds them; the features as the paper prints them.
  const PrintedTable T{vpPaperScene::tableI_bMc0(),
                       vpPaperScene::tableI_bMcd(),
                       vpPaperScene::tableI_bMo(),
                       {-0.321, 0.363, -0.396},
                       {-0.031, -0.031, -0.577},
                       {0.418, -0.293, 1.784},
                       {-0.486, 0.030, 1.422}};
  checkTable("Table I", T);
}

namespace
{
// Table II. The marker position is printed to the centimetre, (0.39, 0.10, -0.01) m; of the positions it rounds,
// z = -0.015 m reproduces all twelve printed values (c* t_o z = 0.340 - z_o exactly, printed 0.355).
PrintedTable tableII(double marker_z)
{
  vpHomogeneousMatrix bMo = vpPaperScene::tableII_bMo();
  bMo[2][3] = marker_z;
  return PrintedTable{vpPaperScene::tableII_bMc0(),
                      vpPaperScene::tableII_bMcd(),
                      bMo,
                      {-0.363, 0.054, 0.151},
                      {-0.090, 0.255, -0.440},
                      {0.090, 0.099, 0.321},
                      {-0.083, 0.018, 0.355}};
}
} // namespace

TEST(PaperTables, TableIIRealRobot)
{
  checkTable("Table II", tableII(-0.015));
}

TEST(PaperTables, TableIIWithPrintedMarkerPosition)
{
  EXPECT_DOUBLE_EQ(vpPaperScene::tableII_bMo()[2][3], -0.01);
  // With the marker exactly at the printed z = -0.01 m, s = (c* t_c, q) does not depend on the marker and still
  // truncates to the printed values; c t_o and c* t_o move by at most the 5 mm of the marker's rounding (each
  // component is a rotated 5 mm offset along z) plus the 1 mm of truncation.
  const PrintedTable T = tableII(-0.01);
  const vpHomogeneousMatrix cdMc = T.bMcd.inverse() * T.bMc;
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc), t_o(vpFeatureTranslationSecondOrder::cMo),
      t_o_star(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  t.buildFrom(cdMc);
  q.buildFrom(cdMc);
  t_o.buildFrom(T.bMc.inverse() * T.bMo);
  t_o_star.buildFrom(T.bMcd.inverse() * T.bMo);
  double worst = 0.;
  for (unsigned int i = 0; i < 3; ++i) {
    EXPECT_TRUE(truncatesTo(t.get_s()[i], T.cdtc[i]));
    EXPECT_TRUE(truncatesTo(q.get_s()[i], T.q[i]));
    EXPECT_NEAR(t_o.get_s()[i], T.cto[i], 0.006);
    EXPECT_NEAR(t_o_star.get_s()[i], T.cdto[i], 0.006);
    worst = std::max({worst, std::fabs(t_o.get_s()[i] - T.cto[i]), std::fabs(t_o_star.get_s()[i] - T.cdto[i])});
  }
  std::printf("Table II with the marker at z = -0.01 m: c t_o and c* t_o off by up to %.4f m\n", worst);
}

TEST(PaperTables, PoseConventionIsRzRyRx)
{
  // The angles compose as R = Rz Ry Rx: check against a hand-built product at a generic triple.
  const vpHomogeneousMatrix M = vpPaperScene::pose(0, 0, 0, 10, 20, 30);
  const double a = vpMath::rad(10), b = vpMath::rad(20), c = vpMath::rad(30);
  const vpRotationMatrix Rx(vpThetaUVector(a, 0, 0)), Ry(vpThetaUVector(0, b, 0)), Rz(vpThetaUVector(0, 0, c));
  const vpRotationMatrix R = Rz * Ry * Rx;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      EXPECT_NEAR(M[i][j], R[i][j], 1e-15);
  double p[6];
  vpPaperScene::toPose(vpPaperScene::pose(0.1, -0.2, 0.3, 10, 20, 30), p);
  const double expected[6] = {0.1, -0.2, 0.3, 10, 20, 30};
  for (unsigned int i = 0; i < 6; ++i)
    EXPECT_NEAR(p[i], expected[i], 1e-12);
}

// The analytic motion of the tracking circle (30)-(31) against five-point differences of the pose on SE(3): with
// f(s) = log(M(t)^-1 M(t+s)), v* = f'(0) and v*_dot = f''(0). With h = 1e-3 s the truncation is ~h^4 |f^(5)| < 1e-11
// and the rounding of f'' ~eps / h^2 = 2e-10; 1e-8 leaves a margin over both, a wrong term gives errors of order 0.1.
// At rest (t <= 0, t >= tf) the motion is zero.
TEST(PaperScene, TrackingMotionIsTheDerivativeOfThePose)
{
  const vpHomogeneousMatrix bMcd0 = vpPaperScene::tableI_bMcd();
  double worst_v = 0., worst_a = 0.;
  for (int k = 1; k < 100; ++k) {
    const double t = 0.05 * k, h = 1e-3;
    const vpHomogeneousMatrix M_inv = vpPaperScene::trackingPose(bMcd0, t).inverse();
    auto f = [&](double s) { return vpExponentialMap::inverse(M_inv * vpPaperScene::trackingPose(bMcd0, t + s), 1.); };
    const vpColVector v_fd = (f(-2. * h) - 8. * f(-h) + 8. * f(h) - f(2. * h)) / (12. * h);
    vpColVector a_fd = (-1. * f(-2. * h) + 16. * f(-h) + 16. * f(h) - f(2. * h)) / (12. * h * h);
    a_fd[0] -= v_fd[1] * v_fd[5] - v_fd[2] * v_fd[4];
    a_fd[1] -= v_fd[2] * v_fd[3] - v_fd[0] * v_fd[5];
    a_fd[2] -= v_fd[0] * v_fd[4] - v_fd[1] * v_fd[3];
    vpColVector v, a;
    vpPaperScene::trackingMotion(bMcd0, t, v, a);
    worst_v = std::max(worst_v, (v - v_fd).frobeniusNorm());
    worst_a = std::max(worst_a, (a - a_fd).frobeniusNorm());
    // The stencil reaches past the ends near t = 0 and t = tf, where the phase is only twice differentiable.
    if (t >= 0.01 && t <= 4.99) {
      ASSERT_LT((v - v_fd).frobeniusNorm(), 1e-8) << "t = " << t;
      // The second-difference stencil's truncation error reaches 1.2e-8 near t = tf; a wrong term is 1e-3 or more.
      ASSERT_LT((a - a_fd).frobeniusNorm(), 1e-7) << "t = " << t;
    }
  }
  std::printf("tracking motion against finite differences: %.1e (twist), %.1e (acceleration)\n", worst_v, worst_a);
  for (double t : {-1., 0., 5., 7.}) {
    vpColVector v, a;
    vpPaperScene::trackingMotion(bMcd0, t, v, a);
    EXPECT_EQ(v.frobeniusNorm(), 0.) << "t = " << t;
    EXPECT_EQ(a.frobeniusNorm(), 0.) << "t = " << t;
  }
}

// The pose noise of section III: its standard deviations per axis, in the frames it is defined in, and its refusals.
TEST(PaperScene, NoisyPoseHasThePaperStatistics)
{
  const vpHomogeneousMatrix bMc = vpPaperScene::tableI_bMc0();
  const double sigma_t = 0.005, sigma_r = vpMath::rad(0.5);
  std::mt19937 rng(7);
  const unsigned int n = 20000;
  double st[3] = {0., 0., 0.}, sr[3] = {0., 0., 0.};
  for (unsigned int k = 0; k < n; ++k) {
    const vpHomogeneousMatrix M = vpPaperScene::noisyPose(bMc, sigma_t, sigma_r, rng);
    ASSERT_TRUE(M.isAnHomogeneousMatrix(1e-12));
    const vpColVector d = vpExponentialMap::inverse(bMc.inverse() * M, 1.); // rotation part: in the camera frame
    for (unsigned int i = 0; i < 3; ++i) {
      st[i] += vpMath::sqr(M[i][3] - bMc[i][3]); // position: in the base frame
      sr[i] += vpMath::sqr(d[3 + i]);
    }
  }
  for (unsigned int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(st[i] / n), sigma_t, 0.03 * sigma_t) << "axis " << i;
    EXPECT_NEAR(std::sqrt(sr[i] / n), sigma_r, 0.03 * sigma_r) << "axis " << i;
  }
  std::mt19937 rng0(7);
  EXPECT_EQ((vpPaperScene::noisyPose(bMc, 0., 0., rng0).inverse() * bMc).getTranslationVector().frobeniusNorm(), 0.);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { vpPaperScene::noisyPose(bMc, -0.001, sigma_r, rng); },
                                                 vpException::badValue, {"noisyPose", "sigma_t = -0.001"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { vpPaperScene::noisyPose(bMc, sigma_t, std::nan(""), rng); },
                                                 vpException::badValue, {"noisyPose", "sigma_r = nan"}));
}
