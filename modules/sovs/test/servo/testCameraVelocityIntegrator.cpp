// SPDX-License-Identifier: GPL-3.0-or-later
// vpCameraVelocityIntegrator: the acceleration-to-velocity step of the paper's real-robot mode (section IV).
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/sovs/vpCameraVelocityIntegrator.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

TEST(CameraVelocityIntegrator, StartsFromRestOrGivenTwist)
{
  vpCameraVelocityIntegrator rest;
  EXPECT_EQ(rest.getVelocity().size(), 6u);
  EXPECT_EQ(rest.getVelocity().frobeniusNorm(), 0.);
  const vpColVector v0 = toVisp(Random(40).twist(0.3, 0.6));
  vpCameraVelocityIntegrator moving(v0);
  EXPECT_EQ((moving.getVelocity() - v0).frobeniusNorm(), 0.);
  moving.reset();
  EXPECT_EQ(moving.getVelocity().frobeniusNorm(), 0.);
}

TEST(CameraVelocityIntegrator, ExactWithoutRotation)
{
  // With w = 0 and no angular acceleration, v_dot = a is constant: v(dt) = v + a dt, to rounding.
  Random rng(41);
  for (unsigned int k = 0; k < 50; ++k) {
    Vector6 v = rng.twist(0.5, 0.), a = rng.twist(2., 0.);
    v.tail<3>().setZero();
    a.tail<3>().setZero();
    const double dt = rng.uniform(1e-3, 0.1);
    vpCameraVelocityIntegrator integrator(toVisp(v));
    const Vector6 v1 = toEigen(integrator.integrate(toVisp(a), dt));
    EXPECT_LT((v1 - (v + a * dt)).norm(), 4e-16 * (1. + v1.norm()));
  }
}

namespace
{
// Held acceleration of the k-th period: a smooth function of time, so that the reference is a genuine ODE solution.
Vector6 heldAcceleration(double t)
{
  Vector6 a;
  a << 0.4 * std::cos(2. * t), -0.3 * std::sin(t), 0.2, 0.8 * std::sin(3. * t), 0.5 * std::cos(t), -0.6;
  return a;
}

// Error at 1 s of the integrator with period dt against RK4 with 100 substeps per period on the same held
// accelerations (RK4 error ~ (dt/100)^4, negligible).
double globalError(double dt)
{
  Vector6 v0;
  v0 << 0.3, -0.2, 0.1, 0.5, -0.4, 0.7;
  vpCameraVelocityIntegrator integrator(toVisp(v0));
  Vector6 reference = v0;
  const unsigned int steps = static_cast<unsigned int>(1. / dt + 0.5);
  for (unsigned int k = 0; k < steps; ++k) {
    const Vector6 a = heldAcceleration(k * dt);
    integrator.integrate(toVisp(a), dt);
    for (unsigned int i = 0; i < 100; ++i)
      reference = FreeFlyingCamera::rk4(reference, a, dt / 100.);
  }
  return (toEigen(integrator.getVelocity()) - reference).norm();
}
} // namespace

// Heun's method is second order: halving dt divides the global error by 4. A first-order scheme (explicit Euler)
// would give 2, and the missing [v x w; 0] term would give an O(1) error that does not shrink.
TEST(CameraVelocityIntegrator, SecondOrderAgainstFineReference)
{
  const double e20 = globalError(0.02), e10 = globalError(0.01), e5 = globalError(0.005);
  std::printf("integrator error at 1 s: dt 20 ms %.2e, 10 ms %.2e, 5 ms %.2e (ratios %.2f, %.2f)\n", e20, e10, e5,
              e20 / e10, e10 / e5);
  EXPECT_GT(e20 / e10, 3.5);
  EXPECT_LT(e20 / e10, 4.5);
  EXPECT_GT(e10 / e5, 3.5);
  EXPECT_LT(e10 / e5, 4.5);
  EXPECT_LT(e10, 1e-4);
}

// The paper's real-robot loop: SO-PBVS acceleration, integrated into a velocity command for ViSP's simulated
// velocity-controlled camera (10 ms period). The simulator holds each command over the period, the integrator gives
// the end-of-period twist, so the PD is realised up to O(dt); it still converges like exp(-3.4 t).
TEST(CameraVelocityIntegrator, DrivesVpSimulatorCameraToConvergence)
{
  const TableIScene scene;
  const double dt = 0.01;
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  vpServoSecondOrder task;
  task.addFeature(t);
  task.addFeature(q);
  task.setGains(paperKp, paperKd);

  vpSimulatorCamera robot;
  robot.setSamplingTime(dt);
  robot.setMaxTranslationVelocity(10.);
  robot.setMaxRotationVelocity(10.);
  robot.setPosition(scene.bMc0);
  vpCameraVelocityIntegrator integrator;

  double e_norm = 0., converged_at = -1.;
  bool finite = true;
  for (unsigned int k = 0; k <= 600; ++k) {
    const vpHomogeneousMatrix cdMc = scene.bMcd.inverse() * robot.getPosition();
    t.buildFrom(cdMc);
    q.buildFrom(cdMc);
    const vpColVector a = task.computeControlLaw(integrator.getVelocity());
    const vpColVector &v = integrator.integrate(a, dt);
    finite = finite && allFinite(v);
    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
    e_norm = task.getError().frobeniusNorm();
    if (converged_at < 0. && e_norm < 1e-3)
      converged_at = k * dt;
  }
  std::printf("SO-PBVS through the integrator on vpSimulatorCamera: |e| < 1e-3 after %.2f s, |e(6 s)| = %.2e\n",
              converged_at, e_norm);
  EXPECT_TRUE(finite);
  EXPECT_LT(e_norm, 1e-4);
}

// A step whose result would not be finite is refused, naming dt and the acceleration, and the twist is kept: the
// next valid step gives exactly what an untouched twin gives.
TEST(CameraVelocityIntegrator, RefusesStepsThatOverflowAndKeepsItsTwist)
{
  const vpColVector v0 = toVisp(Random(42).twist(0.3, 0.6)), a = toVisp(Random(43).twist(1., 2.));
  const vpColVector huge(6, 1e300); // 1e298 m/s and rad/s after the first half-step: their cross product overflows
  struct Case {
    vpColVector a;
    double dt;
    int code;
    std::initializer_list<std::string> parts;
  };
  vpColVector nan_a = a, short_a(5, 0.);
  nan_a[4] = std::nan("");
  const Case cases[] = {
      {huge, 1e-2, vpException::badValue, {"vpCameraVelocityIntegrator::integrate", "a[0] = 1e+300", "dt = 0.01"}},
      {a, 1e300, vpException::badValue, {"vpCameraVelocityIntegrator::integrate", "dt = 1e+300", "non-finite"}},
      {nan_a, 1e-2, vpException::badValue, {"vpCameraVelocityIntegrator::integrate", "a[4]", "nan"}},
      {short_a, 1e-2, vpException::dimensionError, {"vpCameraVelocityIntegrator::integrate", "got 5"}},
      {a, 0., vpException::badValue, {"vpCameraVelocityIntegrator::integrate", "dt = 0 s"}},
      {a, -1e-3, vpException::badValue, {"dt = -0.001 s"}},
      {a, std::numeric_limits<double>::infinity(), vpException::badValue, {"dt = inf s"}},
  };
  for (const Case &c : cases) {
    vpCameraVelocityIntegrator integrator(v0), twin(v0);
    EXPECT_TRUE(throwsWith<vpException>([&] { integrator.integrate(c.a, c.dt); }, c.code, c.parts));
    EXPECT_EQ((integrator.getVelocity() - v0).frobeniusNorm(), 0.);
    EXPECT_EQ((integrator.integrate(a, 0.01) - twin.integrate(a, 0.01)).frobeniusNorm(), 0.);
  }
  vpCameraVelocityIntegrator integrator(v0);
  vpColVector bad_v0 = v0;
  bad_v0[0] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(throwsWith<vpException>([&] { integrator.reset(bad_v0); }, vpException::badValue,
                                      {"vpCameraVelocityIntegrator::reset", "v0[0]", "inf"}));
  EXPECT_EQ((integrator.getVelocity() - v0).frobeniusNorm(), 0.);
}
