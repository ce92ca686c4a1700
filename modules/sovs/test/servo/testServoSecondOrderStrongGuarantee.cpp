// SPDX-License-Identifier: GPL-3.0-or-later
// vpServoSecondOrder leaves itself as it was when a call throws, for every e-dot estimator: the getters report the
// last successful call, and the calls that follow give exactly what an untouched twin gives.
#include <limits>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double T = 0.05; // period of the finite difference and the observer (s)

// The paper's L_s^2 task: s = (c t_o, q of cdRc), s* = (c* t_o, 0).
struct Task {
  explicit Task(vpServoSecondOrder::vpErrorDerivativeType type)
      : t(vpFeatureTranslationSecondOrder::cMo), t_star(vpFeatureTranslationSecondOrder::cMo)
  {
    task.addFeature(t, t_star);
    task.addFeature(q);
    task.setGains(paperKp, paperKd);
    task.setErrorDerivative(type, T);
    if (type == vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION)
      setMotion(0.);
  }
  // The desired frame's motion (known to FROM_MOTION only).
  void setMotion(double t_s)
  {
    vpColVector v_star(6, 0.), a_star(6, 0.);
    v_star[0] = 0.05 * std::cos(t_s);
    v_star[5] = 0.1;
    a_star[0] = -0.05 * std::sin(t_s);
    task.setDesiredCameraMotion(v_star, a_star);
  }
  void update(const vpHomogeneousMatrix &cMo, const vpHomogeneousMatrix &cdMo)
  {
    t.buildFrom(cMo);
    t_star.buildFrom(cdMo);
    q.buildFrom(cdMo * cMo.inverse());
  }
  vpFeatureTranslationSecondOrder t, t_star;
  vpFeatureQuaternion q;
  vpServoSecondOrder task;
};

::testing::AssertionResult sameOutputs(const vpServoSecondOrder &a, const vpServoSecondOrder &b)
{
  if ((a.getError() - b.getError()).frobeniusNorm() != 0.)
    return ::testing::AssertionFailure() << "the errors differ";
  if ((a.getErrorDerivative() - b.getErrorDerivative()).frobeniusNorm() != 0.)
    return ::testing::AssertionFailure() << "the e-dot estimates differ";
  if ((a.getObserverDisturbance() - b.getObserverDisturbance()).frobeniusNorm() != 0.)
    return ::testing::AssertionFailure() << "the observer disturbances differ";
  if ((a.getDesiredMotionFeedForward() - b.getDesiredMotionFeedForward()).frobeniusNorm() != 0.)
    return ::testing::AssertionFailure() << "the desired-motion feed-forwards differ";
  if ((a.getInteractionMatrix() - b.getInteractionMatrix()).frobeniusNorm() != 0. ||
      (a.getInteractionMatrixEstimate() - b.getInteractionMatrixEstimate()).frobeniusNorm() != 0. ||
      (a.getInteractionMatrixDerivative() - b.getInteractionMatrixDerivative()).frobeniusNorm() != 0. ||
      (a.getPseudoInverse() - b.getPseudoInverse()).frobeniusNorm() != 0. || a.getRank() != b.getRank())
    return ::testing::AssertionFailure() << "the interaction matrices differ";
  return ::testing::AssertionSuccess();
}

const vpServoSecondOrder::vpErrorDerivativeType estimators[] = {
    vpServoSecondOrder::ERROR_DERIVATIVE_LV, vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT,
    vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION,
    vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER};
} // namespace

// A pose 1e200 m away gives a finite error but an interaction matrix whose L^T L overflows: the call throws in its
// middle, after the error, the e-dot estimate and the observer were computed. Before, the finite difference and the
// observer then kept that error as their previous one, and the getters returned it.
TEST(ServoSecondOrderStrongGuarantee, ThrowInTheMiddleOfAStep)
{
  Random rng(70);
  const vpHomogeneousMatrix cdMo = vpPaperScene::tableI_bMcd().inverse() * vpPaperScene::tableI_bMo();
  const vpHomogeneousMatrix cMo_1 = rng.pose(0.2, 0.5) * cdMo, cMo_2 = rng.pose(0.2, 0.5) * cdMo,
                            cMo_3 = rng.pose(0.2, 0.5) * cdMo;
  vpHomogeneousMatrix cMo_far = cMo_2;
  cMo_far[0][3] = 1e200;
  const vpColVector v = toVisp(rng.twist(0.1, 0.2));
  for (vpServoSecondOrder::vpErrorDerivativeType type : estimators) {
    Task A(type), B(type);
    vpColVector a_A, a_B;
    A.update(cMo_1, cdMo);
    B.update(cMo_1, cdMo);
    A.task.computeControlLaw(v, a_A);
    B.task.computeControlLaw(v, a_B);
    A.update(cMo_far, cdMo);
    const vpColVector a_before = a_A;
    EXPECT_TRUE(throwsWith<vpException>([&] { A.task.computeControlLaw(v, a_A); }, vpException::fatalError,
                                        {"vpServoSecondOrder::computeControlLaw", "not finite"}))
        << "estimator " << type;
    EXPECT_EQ((a_A - a_before).frobeniusNorm(), 0.) << "estimator " << type;
    EXPECT_TRUE(sameOutputs(A.task, B.task)) << "estimator " << type << ", after the refused call";
    for (const vpHomogeneousMatrix &cMo : {cMo_2, cMo_3}) {
      A.update(cMo, cdMo);
      B.update(cMo, cdMo);
      if (type == vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION) {
        A.setMotion(0.1);
        B.setMotion(0.1);
      }
      A.task.computeControlLaw(v, a_A);
      B.task.computeControlLaw(v, a_B);
      EXPECT_TRUE(allFinite(a_A));
      EXPECT_EQ((a_A - a_B).frobeniusNorm(), 0.) << "estimator " << type;
      EXPECT_TRUE(sameOutputs(A.task, B.task)) << "estimator " << type;
    }
  }
}

// Bad inputs (a NaN, an infinite or a 5-value twist, a period that is zero, negative or NaN, a NaN bandwidth, a call
// before the desired motion FROM_MOTION needs) are refused with their code and value, and change nothing.
TEST(ServoSecondOrderStrongGuarantee, RefusedInputsChangeNothing)
{
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Random rng(71);
  const vpHomogeneousMatrix cdMo = vpPaperScene::tableI_bMcd().inverse() * vpPaperScene::tableI_bMo();
  const vpHomogeneousMatrix cMo_1 = rng.pose(0.2, 0.5) * cdMo, cMo_2 = rng.pose(0.2, 0.5) * cdMo;
  const vpColVector v = toVisp(rng.twist(0.1, 0.2));
  for (vpServoSecondOrder::vpErrorDerivativeType type : estimators) {
    Task A(type), B(type);
    A.update(cMo_1, cdMo);
    B.update(cMo_1, cdMo);
    A.task.computeControlLaw(v);
    B.task.computeControlLaw(v);
    vpColVector v_nan = v, v_inf = v;
    v_nan[2] = nan;
    v_inf[4] = -inf;
    EXPECT_TRUE(throwsWith<vpException>([&] { A.task.computeControlLaw(v_nan); }, vpException::badValue,
                                        {"vpServoSecondOrder::computeControlLaw", "v[2]", "nan"}));
    EXPECT_TRUE(
        throwsWith<vpException>([&] { A.task.computeControlLaw(v_inf); }, vpException::badValue, {"v[4]", "-inf"}));
    EXPECT_TRUE(throwsWith<vpException>([&] { A.task.computeControlLaw(vpColVector(5, 0.)); },
                                        vpException::dimensionError,
                                        {"vpServoSecondOrder::computeControlLaw", "got 5"}));
    for (double dt : {0., -T, nan})
      EXPECT_TRUE(
          throwsWith<vpException>([&] { A.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, dt); },
                                  vpException::badValue, {"vpServoSecondOrder::setErrorDerivative", "dt = "}));
    EXPECT_TRUE(throwsWith<vpException>([&] { A.task.setObserverBandwidth(nan); }, vpException::badValue,
                                        {"vpServoSecondOrder::setObserverBandwidth", "omega_o = nan"}));
    EXPECT_TRUE(
        throwsWith<vpException>([&] { A.task.setObserverBandwidth(-15.); }, vpException::badValue, {"omega_o = -15"}));
    vpColVector a_star_nan(6, 0.);
    a_star_nan[1] = nan;
    EXPECT_TRUE(throwsWith<vpException>([&] { A.task.setDesiredCameraMotion(vpColVector(6, 0.), a_star_nan); },
                                        vpException::badValue,
                                        {"vpServoSecondOrder::setDesiredCameraMotion", "a_star[1]"}));
    EXPECT_EQ(A.task.getErrorDerivativeType(), type);
    EXPECT_EQ(A.task.getObserverBandwidth(), 15.);
    EXPECT_EQ(A.task.hasDesiredCameraMotion(), B.task.hasDesiredCameraMotion());
    EXPECT_TRUE(sameOutputs(A.task, B.task)) << "estimator " << type;
    A.update(cMo_2, cdMo);
    B.update(cMo_2, cdMo);
    EXPECT_EQ((A.task.computeControlLaw(v) - B.task.computeControlLaw(v)).frobeniusNorm(), 0.) << "estimator " << type;
    EXPECT_TRUE(sameOutputs(A.task, B.task)) << "estimator " << type;
  }

  // Out of order: FROM_MOTION before any desired motion is refused, and the task then works once it is given.
  Task A(vpServoSecondOrder::ERROR_DERIVATIVE_LV);
  A.update(cMo_1, cdMo);
  A.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION);
  EXPECT_TRUE(throwsWith<vpException>([&] { A.task.computeControlLaw(v); }, vpException::notInitialized,
                                      {"vpServoSecondOrder::computeControlLaw", "setDesiredCameraMotion()"}));
  Task B(vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION);
  B.update(cMo_1, cdMo);
  A.setMotion(0.);
  EXPECT_EQ((A.task.computeControlLaw(v) - B.task.computeControlLaw(v)).frobeniusNorm(), 0.);
  EXPECT_TRUE(sameOutputs(A.task, B.task));
}
