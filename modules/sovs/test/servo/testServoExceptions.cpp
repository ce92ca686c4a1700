// SPDX-License-Identifier: GPL-3.0-or-later
// Bad inputs to the tasks and the integrator are refused with a coded exception whose message names the value. Every
// class uses the codes of vpException (DEVELOPERS.md): badValue for a bad value (a non-finite twist, a gain or a time
// step out of range), dimensionError for a size, notInitialized for a call before its setup, fatalError for a
// non-finite result.
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <visp3/sovs/vpCameraVelocityIntegrator.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoFirstOrderAcceleration.h>
#include <visp3/sovs/vpPBVSVelocityController.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
const int dimensionError = vpException::dimensionError;
const int badValue = vpException::badValue;
const int notInitialized = vpException::notInitialized;

// A valid 6-dimensional PBVS task.
struct Task {
  Task() : t(vpFeatureTranslationSecondOrder::cdMc)
  {
    const vpHomogeneousMatrix cdMc(0.1, -0.2, 0.3, 0.2, -0.1, 0.4);
    t.buildFrom(cdMc);
    q.buildFrom(cdMc);
    task.addFeature(t);
    task.addFeature(q);
    task.setGains(paperKp, paperKd);
  }
  vpFeatureTranslationSecondOrder t;
  vpFeatureQuaternion q;
  vpServoSecondOrder task;
};
} // namespace

TEST(ServoExceptions, EmptyTask)
{
  vpServoSecondOrder task;
  task.setGains(1., 1.);
  EXPECT_TRUE(throwsWith<vpException>([&] { task.computeControlLaw(vpColVector(6, 0.)); }, notInitialized,
                                      {"vpServoSecondOrder::computeControlLaw", "no feature", "addFeature()"}));
}

TEST(ServoExceptions, DesiredFeatureOfAnotherType)
{
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc), t_cMo(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc), q_cRcd(vpFeatureQuaternion::cRcd);
  vpFeaturePointSecondOrder p;
  vpServoSecondOrder task;
  // Another feature class, even with as many selected components as a point has.
  EXPECT_TRUE(throwsWith<vpException>([&] { task.addFeature(t, q); }, badValue,
                                      {"vpServoSecondOrder::addFeature", "feature 0", "type and representation"}));
  EXPECT_TRUE(throwsWith<vpException>(
      [&] {
        task.addFeature(t, p,
                        vpFeatureTranslationSecondOrder::selectTx() | vpFeatureTranslationSecondOrder::selectTy());
      },
      badValue, {"vpFeaturePointSecondOrder"}));
  // The same class in another representation.
  EXPECT_TRUE(throwsWith<vpException>([&] { task.addFeature(t, t_cMo); }, badValue, {"type and representation"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { task.addFeature(q, q_cRcd); }, badValue, {"type and representation"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { task.addFeature(t, 0u); }, badValue, {"0x0", "keeps no component"}));
  EXPECT_EQ(task.getDimension(), 0u);

  // A representation changed after addFeature() is caught at the next step.
  vpFeatureTranslationSecondOrder t_star(vpFeatureTranslationSecondOrder::cdMc);
  t.buildFrom(vpHomogeneousMatrix(0.1, 0., 0., 0., 0., 0.));
  t_star.buildFrom(vpHomogeneousMatrix());
  task.addFeature(t, t_star);
  task.setGains(1., 1.);
  EXPECT_NO_THROW(task.computeControlLaw(vpColVector(6, 0.)));
  t_star.setFeatureTranslationType(vpFeatureTranslationSecondOrder::cMo);
  EXPECT_TRUE(throwsWith<vpException>([&] { task.computeControlLaw(vpColVector(6, 0.)); }, badValue,
                                      {"vpServoSecondOrder::computeControlLaw", "type and representation"}));
}

TEST(ServoExceptions, TwistThatIsNotSixLongOrNotFinite)
{
  Task T;
  EXPECT_TRUE(
      throwsWith<vpException>([&] { T.task.computeControlLaw(vpColVector(5, 0.)); }, dimensionError, {"6", "got 5"}));
  vpColVector v(6, 0.);
  v[2] = NaN;
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.computeControlLaw(v); }, badValue,
                                      {"vpServoSecondOrder::computeControlLaw", "v[2]", "nan"}));

  vpCameraVelocityIntegrator integrator;
  EXPECT_TRUE(throwsWith<vpException>([&] { integrator.integrate(vpColVector(4, 0.), 0.01); }, dimensionError,
                                      {"a must have 6", "got 4"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { vpCameraVelocityIntegrator bad(vpColVector(7, 0.)); }, dimensionError,
                                      {"v0", "got 7"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { integrator.integrate(v, 0.01); }, badValue, {"a[2]", "nan"}));

  // A ready ViSP task, so that the velocity law itself succeeds and the twist is what is refused.
  vpServo fo_task;
  fo_task.setServo(vpServo::EYEINHAND_CAMERA);
  fo_task.setLambda(2.35);
  fo_task.addFeature(T.t);
  fo_task.addFeature(T.q);
  vpServoFirstOrderAcceleration fo(fo_task);
  EXPECT_TRUE(
      throwsWith<vpException>([&] { fo.computeControlLaw(vpColVector(3, 0.), 0.); }, dimensionError, {"got 3"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.computeControlLaw(v); }, badValue, {"v_c[2]", "nan"}));
}

TEST(ServoExceptions, NegativeOrNonFiniteGains)
{
  Task T;
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setGains(-1., 6.8); }, badValue,
                                      {"vpServoSecondOrder::setGains", "kp = -1"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setGains(11.56, -2.5); }, badValue, {"kd = -2.5"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setGains(NaN, 1.); }, badValue, {"kp = nan"}));
  // The refused gains left the previous ones in place.
  EXPECT_EQ(T.task.getKp(), paperKp);
  EXPECT_EQ(T.task.getKd(), paperKd);

  vpServo fo_task;
  EXPECT_TRUE(
      throwsWith<vpException>([&] { vpServoFirstOrderAcceleration fo(fo_task, -8.); }, badValue, {"gamma = -8"}));
  vpServoFirstOrderAcceleration fo(fo_task);
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.setGamma(0.); }, badValue, {"gamma = 0"}));
  EXPECT_EQ(fo.getGamma(), 8.);
}

TEST(ServoExceptions, TimeStepNotPositive)
{
  Task T;
  EXPECT_TRUE(throwsWith<vpException>(
      [&] { T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, 0.); }, badValue,
      {"vpServoSecondOrder::setErrorDerivative", "dt = 0 s"}));
  EXPECT_TRUE(throwsWith<vpException>(
      [&] { T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, -0.01); }, badValue,
      {"dt = -0.01 s"}));
  EXPECT_TRUE(throwsWith<vpException>(
      [&] { T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, NaN); }, badValue, {"dt = nan"}));
  // The other estimators need no time step.
  EXPECT_NO_THROW(T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT));

  vpCameraVelocityIntegrator integrator;
  EXPECT_TRUE(throwsWith<vpException>([&] { integrator.integrate(vpColVector(6, 0.), 0.); }, badValue, {"dt = 0 s"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { integrator.integrate(vpColVector(6, 0.), -1e-3); }, badValue, {"dt = -0.001 s"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { integrator.integrate(vpColVector(6, 0.), NaN); }, badValue, {"dt = nan"}));

  vpServo fo_task;
  vpServoFirstOrderAcceleration fo(fo_task);
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.setFeedForward(true, 0.); }, badValue, {"dt = 0 s"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.computeControlLaw(vpColVector(6, 0.), -1.); }, badValue, {"t = -1 s"}));
}

TEST(ServoExceptions, DesiredRatesOfTheWrongSize)
{
  Task T;
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setDesiredFeatureRate(vpColVector(5, 0.)); }, dimensionError,
                                      {"5 values", "dimension 6"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setDesiredFeatureAcceleration(vpColVector(7, 0.)); }, dimensionError,
                                      {"7 values", "dimension 6"}));
  vpColVector bad(6, 0.);
  bad[1] = NaN;
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setDesiredFeatureRate(bad); }, badValue,
                                      {"vpServoSecondOrder::setDesiredFeatureRate", "s*_dot[1]"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setDesiredFeatureAcceleration(bad); }, badValue, {"s*_ddot[1]"}));
}

TEST(ServoExceptions, OtherSettings)
{
  Task T;
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setPseudoInverseThreshold(1.5); }, badValue,
                                      {"vpServoSecondOrder::setPseudoInverseThreshold", "1.5"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setInteractionMatrixType(vpServo::USER_DEFINED); }, badValue,
                                      {"CURRENT, DESIRED or MEAN"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setObserverBandwidth(0.); }, badValue,
                                      {"vpServoSecondOrder::setObserverBandwidth", "omega_o = 0"}));
}

TEST(ServoExceptions, FeatureUsedBeforeBuildFrom)
{
  vpFeatureTranslationSecondOrder t;
  vpFeatureQuaternion q;
  q.buildFrom(vpHomogeneousMatrix());
  vpServoSecondOrder task;
  task.addFeature(t);
  task.addFeature(q);
  task.setGains(1., 1.);
  EXPECT_TRUE(throwsWith<vpException>([&] { task.computeControlLaw(vpColVector(6, 0.)); }, notInitialized,
                                      {"vpFeatureTranslationSecondOrder::computeInteraction", "buildFrom"}));
  t.buildFrom(vpHomogeneousMatrix(0.1, 0., 0., 0., 0., 0.));
  EXPECT_NO_THROW(task.computeControlLaw(vpColVector(6, 0.)));
}

TEST(ServoExceptions, GainsNeverSet)
{
  // Without setGains() the law would command a = 0 with the error at 0.37 m: a call before the setup.
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q;
  const vpHomogeneousMatrix cdMc(0.1, -0.2, 0.3, 0.2, -0.1, 0.4);
  t.buildFrom(cdMc);
  q.buildFrom(cdMc);
  vpServoSecondOrder task;
  task.addFeature(t);
  task.addFeature(q);
  EXPECT_TRUE(throwsWith<vpException>([&] { task.computeControlLaw(vpColVector(6, 0.)); }, notInitialized,
                                      {"vpServoSecondOrder::computeControlLaw", "setGains(kp, kd)"}));
  task.setGains(paperKp, paperKd);
  EXPECT_GT(task.computeControlLaw(vpColVector(6, 0.)).frobeniusNorm(), 1.);

  const vpHomogeneousMatrix cdMo(0., 0., 1., 0., 0., 0.);
  vpPBVSVelocityController so(vpPBVSVelocityController::SECOND_ORDER, vpPBVSVelocityController::TRANSLATION_CDMC, cdMo);
  EXPECT_TRUE(throwsWith<vpException>([&] { so.update(cdMc.inverse() * cdMo, vpColVector(6, 0.), 0.05); },
                                      notInitialized, {"vpPBVSVelocityController::update", "setGains(kp, kd)"}));
  so.setGains(4.5, 0.5);
  EXPECT_GT(so.update(cdMc.inverse() * cdMo, vpColVector(6, 0.), 0.05).frobeniusNorm(), 0.);
  // The first-order law runs on vpServo, which has a default gain.
  vpPBVSVelocityController fo(vpPBVSVelocityController::FIRST_ORDER, vpPBVSVelocityController::TRANSLATION_CDMC, cdMo);
  EXPECT_NO_THROW(fo.update(cdMc.inverse() * cdMo, vpColVector(6, 0.), 0.05));
}

TEST(ServoExceptions, DesiredFeatureNeverBuilt)
{
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo), t_star(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureQuaternion q;
  t.buildFrom(vpHomogeneousMatrix(0.1, 0., 1., 0., 0., 0.));
  q.buildFrom(vpHomogeneousMatrix());
  vpServoSecondOrder task;
  task.addFeature(t, t_star);
  task.addFeature(q);
  task.setGains(1., 1.);
  EXPECT_TRUE(throwsWith<vpException>(
      [&] { task.computeControlLaw(vpColVector(6, 0.)); }, notInitialized,
      {"vpServoSecondOrder::computeControlLaw", "desired feature of feature 0", "never built"}));
  t_star.buildFrom(vpHomogeneousMatrix(0., 0., 1., 0., 0., 0.));
  EXPECT_NO_THROW(task.computeControlLaw(vpColVector(6, 0.)));
}

TEST(ServoExceptions, ErrorDerivativeOutsideTheList)
{
  Task T;
  T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, 0.01);
  for (int bad : {-1, 5, 42}) {
    EXPECT_TRUE(throwsWith<vpException>(
        [&] { T.task.setErrorDerivative(static_cast<vpServoSecondOrder::vpErrorDerivativeType>(bad), 0.01); }, badValue,
        {"vpServoSecondOrder::setErrorDerivative", std::to_string(bad), "ERROR_DERIVATIVE_OBSERVER"}));
  }
  // The refused value left the estimator as it was.
  EXPECT_EQ(T.task.getErrorDerivativeType(), vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE);

  const vpHomogeneousMatrix cdMo(0., 0., 1., 0., 0., 0.);
  EXPECT_TRUE(throwsWith<vpException>(
      [&] {
        vpPBVSVelocityController c(static_cast<vpPBVSVelocityController::vpLawType>(7),
                                   vpPBVSVelocityController::TRANSLATION_CMO, cdMo);
      },
      badValue, {"vpPBVSVelocityController::vpPBVSVelocityController", "law type 7"}));
  EXPECT_TRUE(throwsWith<vpException>(
      [&] {
        vpPBVSVelocityController c(vpPBVSVelocityController::SECOND_ORDER,
                                   static_cast<vpPBVSVelocityController::vpTranslationType>(-3), cdMo);
      },
      badValue, {"translation type -3"}));
}

TEST(ServoExceptions, DesiredCameraMotion)
{
  Task T;
  const vpColVector six(6, 0.);
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setDesiredCameraMotion(vpColVector(5, 0.), six); }, dimensionError,
                                      {"vpServoSecondOrder::setDesiredCameraMotion", "v_star", "got 5"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setDesiredCameraMotion(six, vpColVector(7, 0.)); }, dimensionError,
                                      {"a_star", "got 7"}));
  vpColVector bad(6, 0.);
  bad[4] = NaN;
  EXPECT_TRUE(throwsWith<vpException>([&] { T.task.setDesiredCameraMotion(bad, six); }, badValue,
                                      {"vpServoSecondOrder::setDesiredCameraMotion", "v_star[4]", "nan"}));
  bad[4] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(
      throwsWith<vpException>([&] { T.task.setDesiredCameraMotion(six, bad); }, badValue, {"a_star[4]", "inf"}));
  EXPECT_FALSE(T.task.hasDesiredCameraMotion());

  // FROM_MOTION before any desired motion was given.
  T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION);
  EXPECT_TRUE(throwsWith<vpException>(
      [&] { T.task.computeControlLaw(six); }, notInitialized,
      {"vpServoSecondOrder::computeControlLaw", "ERROR_DERIVATIVE_FROM_MOTION", "setDesiredCameraMotion()"}));
  T.task.setDesiredCameraMotion(six, six);
  EXPECT_NO_THROW(T.task.computeControlLaw(six));
}

TEST(ServoExceptions, FeatureDestroyedAfterAddFeature)
{
  // ViSP's vpServo would read freed memory here; the sovs features tell the task.
  vpFeatureQuaternion q;
  q.buildFrom(vpHomogeneousMatrix(0., 0., 0., 0.1, 0.2, 0.3));
  vpServoSecondOrder task;
  task.addFeature(q);
  task.setGains(1., 1.);
  {
    vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo),
        t_star(vpFeatureTranslationSecondOrder::cMo);
    t.buildFrom(vpHomogeneousMatrix(0.1, 0., 1., 0., 0., 0.));
    t_star.buildFrom(vpHomogeneousMatrix(0., 0., 1., 0., 0., 0.));
    task.addFeature(t, t_star);
    EXPECT_NO_THROW(task.computeControlLaw(vpColVector(6, 0.)));
  }
  EXPECT_TRUE(throwsWith<vpException>([&] { task.computeControlLaw(vpColVector(6, 0.)); }, notInitialized,
                                      {"vpServoSecondOrder::computeControlLaw", "feature 1", "destroyed"}));

  // A copy of a feature is a new feature that no task holds; the task keeps the original.
  vpServoSecondOrder task2;
  task2.setGains(1., 1.);
  {
    vpFeatureQuaternion copy(q);
    task2.addFeature(q);
  }
  EXPECT_NO_THROW(task2.computeControlLaw(vpColVector(6, 0.)));
}

TEST(ServoExceptions, TaskDestroyedBeforeOrAfterItsFeatures)
{
  // Both orders of destruction are fine when the task is not used after its features are gone.
  std::unique_ptr<vpServoSecondOrder> task(new vpServoSecondOrder);
  {
    vpFeatureQuaternion q;
    q.buildFrom(vpHomogeneousMatrix());
    task->addFeature(q);
  }
  task.reset();
  vpFeatureQuaternion q;
  q.buildFrom(vpHomogeneousMatrix());
  {
    vpServoSecondOrder scoped;
    scoped.addFeature(q);
    scoped.addFeature(q);
  }
  // The desired feature dies first, then the task, then the current feature: the task detached itself from the
  // survivor, whose destructor must not call into it.
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  {
    std::unique_ptr<vpServoSecondOrder> owner(new vpServoSecondOrder);
    {
      vpFeatureTranslationSecondOrder t_star(vpFeatureTranslationSecondOrder::cdMc);
      owner->addFeature(t, t_star);
    }
  }
  // q and t outlived their tasks: destroying them now must not call into a task (ASan would see it).
  SUCCEED();
}

TEST(ServoExceptions, NonFiniteResult)
{
  // t = 1e300 is a finite feature, but the normal matrix of the pseudo-inverse overflows: the call throws instead of
  // returning a NaN command, and names it.
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo), t_star(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureQuaternion q;
  t.set_t(1e300, 0., 1.);
  t_star.set_t(0., 0., 1.);
  q.buildFrom(vpHomogeneousMatrix());
  vpServoSecondOrder task;
  task.addFeature(t, t_star);
  task.addFeature(q);
  task.setGains(paperKp, paperKd);
  EXPECT_TRUE(throwsWith<vpException>([&] { task.computeControlLaw(vpColVector(6, 0.)); }, vpException::fatalError,
                                      {"vpServoSecondOrder::computeControlLaw", "not finite"}));
  // s - s* overflows: named as the error.
  t.set_t(1.7e308, 0., 1.);
  t_star.set_t(-1.7e308, 0., 1.);
  EXPECT_TRUE(throwsWith<vpException>([&] { task.computeControlLaw(vpColVector(6, 0.)); }, vpException::fatalError,
                                      {"e[0] = inf"}));
}
