// SPDX-License-Identifier: GPL-3.0-or-later
// ViSP's own first-order vpServo accepts the sovs features unchanged: same interaction matrix and error, and
// first-order PBVS converges on vpSimulatorCamera. Both tasks take the error from the features' error().
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>
#include <visp3/vs/vpServo.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const TableIScene scene;

// First-order PBVS, v = -lambda L^+ e, from the Table I start; returns the final |e| and checks at every iteration
// that vpServo used exactly our interaction matrix and error.
double runFirstOrderPbvs(bool use_cMo, vpServo::vpServoIteractionMatrixType type, bool explicit_desired)
{
  vpFeatureTranslationSecondOrder t(use_cMo ? vpFeatureTranslationSecondOrder::cMo
                                            : vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureTranslationSecondOrder t_star(t.getFeatureTranslationType());
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc), q_star(vpFeatureQuaternion::cdRc);
  t_star.buildFrom(use_cMo ? scene.bMcd.inverse() * scene.bMo : vpHomogeneousMatrix());
  q_star.buildFrom(vpHomogeneousMatrix());

  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(type);
  task.setLambda(1.);
  // With L_s^2 the translation's s* is not zero and must be given; otherwise vpServo's own zero desired features
  // (the duplicate it re-initialises) can stand for s* = 0.
  if (use_cMo || explicit_desired)
    task.addFeature(t, t_star);
  else
    task.addFeature(t);
  if (explicit_desired)
    task.addFeature(q, q_star);
  else
    task.addFeature(q);

  vpSimulatorCamera robot;
  robot.setSamplingTime(0.01);
  robot.setMaxTranslationVelocity(10.);
  robot.setMaxRotationVelocity(10.);
  robot.setPosition(scene.bMc0);

  double e_norm = 0.;
  for (unsigned int k = 0; k < 1000; ++k) {
    const vpHomogeneousMatrix bMc = robot.getPosition();
    const vpHomogeneousMatrix cdMc = scene.bMcd.inverse() * bMc;
    t.buildFrom(use_cMo ? bMc.inverse() * scene.bMo : cdMc);
    q.buildFrom(cdMc);
    const vpColVector v = task.computeControlLaw();

    if (type == vpServo::CURRENT) {
      vpMatrix L_ours = t.interaction();
      L_ours.stack(q.interaction());
      EXPECT_LT((task.getInteractionMatrix() - L_ours).frobeniusNorm(), 1e-15) << "iteration " << k;
    }
    vpColVector e_ours = t.get_s() - t_star.get_s();
    e_ours.stack(q.get_s());
    EXPECT_LT((task.getError() - e_ours).frobeniusNorm(), 1e-15) << "iteration " << k;

    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
    e_norm = task.getError().frobeniusNorm();
  }
  return e_norm;
}
} // namespace

// lambda = 1 over 10 s: e(10) = exp(-10) |e(0)| ~ 5e-5 |e(0)| (|e(0)| ~ 0.7) for an exact L; the pose is applied by
// exp(v dt) with v held, which keeps the exponential decay (discrete factor 1 - lambda dt per step, 4e-5 after 1000).
TEST(VispServoCompatibility, FirstOrderPbvsWithLs1Converges)
{
  const double e = runFirstOrderPbvs(false, vpServo::CURRENT, false);
  std::printf("ViSP vpServo, L_s^1, CURRENT: |e(10 s)| = %.2e\n", e);
  EXPECT_LT(e, 1e-4);
}

TEST(VispServoCompatibility, FirstOrderPbvsWithLs2Converges)
{
  const double e = runFirstOrderPbvs(true, vpServo::CURRENT, false);
  std::printf("ViSP vpServo, L_s^2, CURRENT: |e(10 s)| = %.2e\n", e);
  EXPECT_LT(e, 1e-4);
}

TEST(VispServoCompatibility, DesiredAndMeanWithExplicitDesiredFeatures)
{
  // G2/G3 need L at s*: with s* = (0, identity) it is built from the user's desired features.
  for (vpServo::vpServoIteractionMatrixType type : {vpServo::DESIRED, vpServo::MEAN}) {
    const double e = runFirstOrderPbvs(false, type, true);
    EXPECT_LT(e, 1e-3) << (type == vpServo::DESIRED ? "DESIRED" : "MEAN");
  }
}

TEST(VispServoCompatibility, DesiredAndMeanWithImplicitZeroDesiredFeatures)
{
  // vpServo::addFeature(s) stands for s* = 0 with s.duplicate() followed by init(); for DESIRED and MEAN it then asks
  // that feature for its interaction matrix. ViSP's own features (vpFeatureTranslation, vpFeatureThetaU) accept it,
  // so ours must as well: the zero translation and the identity quaternion are valid features.
  for (vpServo::vpServoIteractionMatrixType type : {vpServo::DESIRED, vpServo::MEAN}) {
    double e = -1.;
    EXPECT_NO_THROW(e = runFirstOrderPbvs(false, type, false)) << (type == vpServo::DESIRED ? "DESIRED" : "MEAN");
    EXPECT_GE(e, 0.);
    EXPECT_LT(e, 1e-3);
  }
}

namespace
{
// A user's feature that overrides error(): here the translation's error weighted per component, as one would to
// balance meters against quaternion units.
class WeightedTranslation : public vpFeatureTranslationSecondOrder
{
public:
  explicit WeightedTranslation(vpFeatureTranslationRepresentationType r) : vpFeatureTranslationSecondOrder(r) {}
  vpColVector error(const vpBasicFeature &s_star, unsigned int select = FEATURE_ALL) override
  {
    vpColVector e = vpBasicFeature::error(s_star, select);
    for (unsigned int i = 0; i < e.size(); ++i)
      e[i] *= 2. + i;
    return e;
  }
};
} // namespace

// Both tasks compute e through each feature's error(s*, select), as vpServo::computeError() does: a feature that
// overrides it gives the same error in vpServo and vpServoSecondOrder, and the sovs features themselves (whose error
// the second-order task takes in place) give the same error as well.
TEST(VispServoCompatibility, ErrorThroughTheFeaturesErrorMethod)
{
  const vpHomogeneousMatrix bMc = scene.bMc0;
  const vpHomogeneousMatrix cdMc = scene.bMcd.inverse() * bMc;
  for (bool weighted : {false, true}) {
    for (unsigned int select :
         {static_cast<unsigned int>(vpBasicFeature::FEATURE_ALL),
          vpFeatureTranslationSecondOrder::selectTx() | vpFeatureTranslationSecondOrder::selectTz()}) {
      WeightedTranslation tw(vpFeatureTranslationSecondOrder::cMo), tw_star(vpFeatureTranslationSecondOrder::cMo);
      vpFeatureTranslationSecondOrder tp(vpFeatureTranslationSecondOrder::cMo),
          tp_star(vpFeatureTranslationSecondOrder::cMo);
      vpFeatureTranslationSecondOrder &t = weighted ? tw : tp, &t_star = weighted ? tw_star : tp_star;
      vpFeatureQuaternion q(vpFeatureQuaternion::cdRc), q_star(vpFeatureQuaternion::cdRc);
      t.buildFrom(bMc.inverse() * scene.bMo);
      t_star.buildFrom(scene.bMcd.inverse() * scene.bMo);
      q.buildFrom(cdMc);
      q_star.buildFrom(vpHomogeneousMatrix());

      vpServo fo;
      fo.setServo(vpServo::EYEINHAND_CAMERA);
      fo.setLambda(1.);
      fo.addFeature(t, t_star, select);
      fo.addFeature(q, q_star);
      fo.computeControlLaw();
      vpServoSecondOrder so;
      so.addFeature(t, t_star, select);
      so.addFeature(q, q_star);
      so.setGains(paperKp, paperKd);
      so.computeControlLaw(vpColVector(6, 0.));

      const vpColVector e_fo = fo.getError(), e_so = so.getError();
      ASSERT_EQ(e_fo.size(), e_so.size());
      EXPECT_LT((e_fo - e_so).frobeniusNorm(), 1e-15) << (weighted ? "weighted" : "plain") << " select " << select;
      // The override was used: the first component carries its weight 2.
      const double plain = t.get_s(select)[0] - t_star.get_s(select)[0];
      EXPECT_NEAR(e_so[0], (weighted ? 2. : 1.) * plain, 1e-15);
    }
  }
}
