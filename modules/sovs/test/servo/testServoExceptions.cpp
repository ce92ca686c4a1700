// Bad inputs to the tasks and the integrator are refused with a coded exception whose message names the value.
#include <limits>

#include <gtest/gtest.h>

#include <visp3/sovs/vpCameraVelocityIntegrator.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoFirstOrderAcceleration.h>
#include <visp3/sovs/vpServoSecondOrder.h>
#include <visp3/visual_features/vpFeatureException.h>
#include <visp3/vs/vpServoException.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
const int servoError = vpServoException::servoError;
const int dimensionError = vpException::dimensionError;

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
  EXPECT_TRUE(throwsWith<vpServoException>([&] { task.computeControlLaw(vpColVector(6, 0.)); },
                                           vpServoException::noFeatureError, {"no feature"}));
}

TEST(ServoExceptions, FeatureAndDesiredOfDifferentSizes)
{
  vpFeatureTranslationSecondOrder t;
  vpFeaturePointSecondOrder p;
  vpServoSecondOrder task;
  EXPECT_TRUE(throwsWith<vpException>([&] { task.addFeature(t, p); }, dimensionError, {"3", "s* has 2"}));
  // The sizes are compared after selection: two translation components against the two of the point are fine.
  EXPECT_NO_THROW(
      task.addFeature(t, p, vpFeatureTranslationSecondOrder::selectTx() | vpFeatureTranslationSecondOrder::selectTy()));
  EXPECT_TRUE(throwsWith<vpServoException>([&] { task.addFeature(t, 0u); }, vpServoException::noFeatureError, {"0x0"}));
  EXPECT_EQ(task.getDimension(), 2u);
}

TEST(ServoExceptions, TwistThatIsNotSixLongOrNotFinite)
{
  Task T;
  EXPECT_TRUE(
      throwsWith<vpException>([&] { T.task.computeControlLaw(vpColVector(5, 0.)); }, dimensionError, {"6", "got 5"}));
  vpColVector v(6, 0.);
  v[2] = NaN;
  EXPECT_TRUE(throwsWith<vpServoException>([&] { T.task.computeControlLaw(v); }, servoError, {"v[2]", "nan"}));

  vpCameraVelocityIntegrator integrator;
  EXPECT_TRUE(throwsWith<vpException>([&] { integrator.integrate(vpColVector(4, 0.), 0.01); }, dimensionError,
                                      {"a must have 6", "got 4"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { vpCameraVelocityIntegrator bad(vpColVector(7, 0.)); }, dimensionError,
                                      {"v0", "got 7"}));
  EXPECT_TRUE(throwsWith<vpServoException>([&] { integrator.integrate(v, 0.01); }, servoError, {"a[2]", "nan"}));

  // A ready ViSP task, so that the velocity law itself succeeds and the twist is what is refused.
  vpServo fo_task;
  fo_task.setServo(vpServo::EYEINHAND_CAMERA);
  fo_task.setLambda(2.35);
  fo_task.addFeature(T.t);
  fo_task.addFeature(T.q);
  vpServoFirstOrderAcceleration fo(fo_task);
  EXPECT_TRUE(
      throwsWith<vpException>([&] { fo.computeControlLaw(vpColVector(3, 0.), 0.); }, dimensionError, {"got 3"}));
  EXPECT_TRUE(throwsWith<vpServoException>([&] { fo.computeControlLaw(v); }, servoError, {"v_c[2]", "nan"}));
}

TEST(ServoExceptions, NegativeOrNonFiniteGains)
{
  Task T;
  EXPECT_TRUE(throwsWith<vpServoException>([&] { T.task.setGains(-1., 6.8); }, servoError, {"kp = -1"}));
  EXPECT_TRUE(throwsWith<vpServoException>([&] { T.task.setGains(11.56, -2.5); }, servoError, {"kd = -2.5"}));
  EXPECT_TRUE(throwsWith<vpServoException>([&] { T.task.setGains(NaN, 1.); }, servoError, {"kp = nan"}));
  // The refused gains left the previous ones in place.
  EXPECT_EQ(T.task.getKp(), paperKp);
  EXPECT_EQ(T.task.getKd(), paperKd);

  vpServo fo_task;
  EXPECT_TRUE(throwsWith<vpServoException>([&] { vpServoFirstOrderAcceleration fo(fo_task, -8.); }, servoError,
                                           {"gamma = -8"}));
  vpServoFirstOrderAcceleration fo(fo_task);
  EXPECT_TRUE(throwsWith<vpServoException>([&] { fo.setGamma(0.); }, servoError, {"gamma = 0"}));
  EXPECT_EQ(fo.getGamma(), 8.);
}

TEST(ServoExceptions, TimeStepNotPositive)
{
  Task T;
  EXPECT_TRUE(throwsWith<vpServoException>(
      [&] { T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, 0.); }, servoError,
      {"dt = 0 s"}));
  EXPECT_TRUE(throwsWith<vpServoException>(
      [&] { T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, -0.01); }, servoError,
      {"dt = -0.01 s"}));
  // The other estimators need no time step.
  EXPECT_NO_THROW(T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT));

  vpCameraVelocityIntegrator integrator;
  EXPECT_TRUE(
      throwsWith<vpServoException>([&] { integrator.integrate(vpColVector(6, 0.), 0.); }, servoError, {"dt = 0 s"}));
  EXPECT_TRUE(throwsWith<vpServoException>([&] { integrator.integrate(vpColVector(6, 0.), -1e-3); }, servoError,
                                           {"dt = -0.001 s"}));
  EXPECT_TRUE(
      throwsWith<vpServoException>([&] { integrator.integrate(vpColVector(6, 0.), NaN); }, servoError, {"dt = nan"}));

  vpServo fo_task;
  vpServoFirstOrderAcceleration fo(fo_task);
  EXPECT_TRUE(throwsWith<vpServoException>([&] { fo.setFeedForward(true, 0.); }, servoError, {"dt = 0 s"}));
  EXPECT_TRUE(
      throwsWith<vpServoException>([&] { fo.computeControlLaw(vpColVector(6, 0.), -1.); }, servoError, {"t = -1 s"}));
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
  EXPECT_TRUE(throwsWith<vpServoException>([&] { T.task.setDesiredFeatureRate(bad); }, servoError, {"s*_dot[1]"}));
  EXPECT_TRUE(
      throwsWith<vpServoException>([&] { T.task.setDesiredFeatureAcceleration(bad); }, servoError, {"s*_ddot[1]"}));
}

TEST(ServoExceptions, OtherSettings)
{
  Task T;
  EXPECT_TRUE(throwsWith<vpServoException>([&] { T.task.setPseudoInverseThreshold(1.5); }, servoError, {"1.5"}));
  EXPECT_TRUE(throwsWith<vpServoException>([&] { T.task.setInteractionMatrixType(vpServo::USER_DEFINED); }, servoError,
                                           {"CURRENT, DESIRED or MEAN"}));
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
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { task.computeControlLaw(vpColVector(6, 0.)); },
                                             vpFeatureException::notInitializedError,
                                             {"vpFeatureTranslationSecondOrder", "buildFrom"}));
  t.buildFrom(vpHomogeneousMatrix(0.1, 0., 0., 0., 0., 0.));
  EXPECT_NO_THROW(task.computeControlLaw(vpColVector(6, 0.)));
}
