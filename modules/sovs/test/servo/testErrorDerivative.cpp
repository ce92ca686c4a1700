// SPDX-License-Identifier: GPL-3.0-or-later
// The three estimators of e_dot of vpServoSecondOrder (section III-B): their values on a known motion, and the
// tracking of a moving desired feature, where L v - s*_dot and the finite difference track and L v lags.
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
// s = (c t_o, q of cdRc), s* = (c* t_o, 0): the paper's L_s^2 task.
struct Task {
  Task() : t(vpFeatureTranslationSecondOrder::cMo), t_star(vpFeatureTranslationSecondOrder::cMo)
  {
    task.addFeature(t, t_star);
    task.addFeature(q);
    task.setGains(paperKp, paperKd);
  }
  void update(const vpHomogeneousMatrix &wMc, const vpHomogeneousMatrix &wMcd, const vpHomogeneousMatrix &wMo)
  {
    t.buildFrom(wMc.inverse() * wMo);
    t_star.buildFrom(wMcd.inverse() * wMo);
    q.buildFrom(wMcd.inverse() * wMc);
  }
  vpFeatureTranslationSecondOrder t, t_star;
  vpFeatureQuaternion q;
  vpServoSecondOrder task;
};

const TableIScene scene;
} // namespace

TEST(ErrorDerivative, EstimatorsOnAKnownMotion)
{
  Random rng(21);
  for (unsigned int k = 0; k < 20; ++k) {
    const Vector6 v = rng.twist(0.3, 0.5);
    const vpHomogeneousMatrix wMc = scene.bMc0 * rng.pose(0.1, 0.3);
    Task T;

    // LV: e_dot = L v, the exact error rate for a fixed s*, checked by central differences along the motion
    // (h = 1e-5: truncation and rounding below 1e-9, tolerance 1e-7).
    const double h = 1e-5;
    T.update(wMc * expTwist(v, h), scene.bMcd, scene.bMo);
    T.task.computeControlLaw(toVisp(v));
    const Eigen::VectorXd e_plus = toEigenX(T.task.getError());
    T.update(wMc * expTwist(v, -h), scene.bMcd, scene.bMo);
    T.task.computeControlLaw(toVisp(v));
    const Eigen::VectorXd e_minus = toEigenX(T.task.getError());
    T.update(wMc, scene.bMcd, scene.bMo);
    T.task.computeControlLaw(toVisp(v));
    const Eigen::VectorXd e_dot_lv = toEigenX(T.task.getErrorDerivative());
    EXPECT_LT((e_dot_lv - (e_plus - e_minus) / (2. * h)).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((e_dot_lv - toEigen(T.task.getInteractionMatrix()) * v).cwiseAbs().maxCoeff(), 1e-15);

    // LV_MINUS_SDOT subtracts exactly the given s*_dot.
    vpColVector s_star_dot(6);
    for (unsigned int i = 0; i < 6; ++i)
      s_star_dot[i] = rng.uniform(-0.2, 0.2);
    T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT);
    T.task.setDesiredFeatureRate(s_star_dot);
    T.task.computeControlLaw(toVisp(v));
    EXPECT_LT((toEigenX(T.task.getErrorDerivative()) - (e_dot_lv - toEigenX(s_star_dot))).cwiseAbs().maxCoeff(), 1e-15);

    // FINITE_DIFFERENCE: the first call has no previous error and falls back to L v - s*_dot; the next one is
    // (e_k - e_k-1) / dt, which is e_dot to O(dt |e_ddot|) (dt = 10 ms, |e_ddot| < 1: 1e-2).
    const double dt = 0.01;
    T.task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, dt);
    T.task.computeControlLaw(toVisp(v));
    EXPECT_LT((toEigenX(T.task.getErrorDerivative()) - (e_dot_lv - toEigenX(s_star_dot))).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::VectorXd e_k1 = toEigenX(T.task.getError());
    T.update(wMc * expTwist(v, dt), scene.bMcd, scene.bMo);
    T.task.computeControlLaw(toVisp(v));
    const Eigen::VectorXd e_k = toEigenX(T.task.getError());
    const Eigen::VectorXd e_dot_fd = toEigenX(T.task.getErrorDerivative());
    EXPECT_LT((e_dot_fd - (e_k - e_k1) / dt).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((e_dot_fd - e_dot_lv).cwiseAbs().maxCoeff(), 1e-2);
    EXPECT_GT((e_dot_fd - e_dot_lv).cwiseAbs().maxCoeff(), 0.);

    // After a reset the finite difference restarts from L v - s*_dot.
    T.task.resetErrorDerivative();
    T.task.computeControlLaw(toVisp(v));
    const Eigen::VectorXd e_dot_restart = toEigenX(T.task.getErrorDerivative());
    EXPECT_LT(
        (e_dot_restart - (toEigen(T.task.getInteractionMatrix()) * v - toEigenX(s_star_dot))).cwiseAbs().maxCoeff(),
        1e-15);
  }
}

namespace
{
const double dt = 1e-3; // control period (s)

// The desired camera translates from rest, keeping its orientation, so that q* = 0 stays exact and only c* t_o moves:
// b p*(t) = b p*(0) + A (1 - cos t, 1 - cos 2t, (1 - cos t) / 2), A = 0.1 m.
struct DesiredTrajectory {
  const double A = 0.1;
  Eigen::Vector3d p(double t) const
  {
    return A * Eigen::Vector3d(1. - std::cos(t), 1. - std::cos(2. * t), 0.5 * (1. - std::cos(t)));
  }
  Eigen::Vector3d p_dot(double t) const
  {
    return A * Eigen::Vector3d(std::sin(t), 2. * std::sin(2. * t), 0.5 * std::sin(t));
  }
  Eigen::Vector3d p_ddot(double t) const
  {
    return A * Eigen::Vector3d(std::cos(t), 4. * std::cos(2. * t), 0.5 * std::cos(t));
  }
  vpHomogeneousMatrix bMcd(const vpHomogeneousMatrix &bMcd0, double t) const
  {
    return makePose(rotationOf(bMcd0), translationOf(bMcd0) + p(t));
  }
};

// Max |e| over 6 s of tracking, starting at the desired pose at rest.
double trackingError(vpServoSecondOrder::vpErrorDerivativeType type)
{
  const DesiredTrajectory traj;
  const Eigen::Matrix3d bRcd = rotationOf(scene.bMcd);
  Task T;
  T.task.setErrorDerivative(type, dt);
  FreeFlyingCamera camera(scene.bMcd);
  double worst = 0.;
  for (unsigned int k = 0; k <= 6000; ++k) {
    const double t = k * dt;
    T.update(camera.wMc, traj.bMcd(scene.bMcd, t), scene.bMo);
    // c* t_o = bRcd^T (b t_o - b p*(t)) with bRcd fixed.
    Vector6 s_star_dot = Vector6::Zero(), s_star_ddot = Vector6::Zero();
    s_star_dot.head<3>() = -bRcd.transpose() * traj.p_dot(t);
    s_star_ddot.head<3>() = -bRcd.transpose() * traj.p_ddot(t);
    T.task.setDesiredFeatureRate(toVisp(s_star_dot));
    T.task.setDesiredFeatureAcceleration(toVisp(s_star_ddot));
    const vpColVector a = T.task.computeControlLaw(toVisp(camera.v));
    worst = std::max(worst, T.task.getError().infinityNorm());
    camera.step(toEigen(a), dt);
  }
  return worst;
}
} // namespace

// With L v - s*_dot and s*_ddot the tracking error obeys the PD with zero initial conditions, so it only sees the
// zero-order hold: of order dt |s*_dddot| / kp ~ 1e-5 m. The finite difference adds a dt/2 delay on e_dot, of the same
// order. L v omits s*_dot, so it lags by about kd |s*_dot| / kp = 0.59 * 0.2 m/s ~ 0.1 m.
TEST(ErrorDerivative, TrackingAMovingDesiredFeature)
{
  const double lv = trackingError(vpServoSecondOrder::ERROR_DERIVATIVE_LV);
  const double lv_sdot = trackingError(vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT);
  const double fd = trackingError(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE);
  std::printf("tracking max |e| over 6 s: L v %.3e, L v - s*_dot %.4e, finite difference %.4e\n", lv, lv_sdot, fd);
  EXPECT_LT(lv_sdot, 1e-4);
  EXPECT_LT(fd, 1e-4);
  EXPECT_GT(lv, 0.02);
  EXPECT_GT(lv, 100. * std::max(lv_sdot, fd));
}

namespace
{
// The desired camera translates with a constant acceleration A (in the base frame), from rest, without rotating. For
// s = (c* t_c, q) the error then obeys e_ddot = c*Rc a + d exactly, with the constant d = -c*Rb A on the translation
// and 0 on the rotation: the observer's model holds, and with a law at 20 Hz its estimate must converge to d, and the
// error to zero, which no estimator of the paper achieves.
struct ObserverRun {
  double d_error_1s = 0.; // max |d_hat - d| at t = 1 s, relative to |d|
  double d_error = 0.;    // max |d_hat - d| at the end (m/s^2)
  double e_final = 0.;    // max |e| at the end
  double e_dot_final = 0.;
};

ObserverRun constantAcceleration(vpServoSecondOrder::vpErrorDerivativeType type)
{
  const double T = 0.05;
  const Eigen::Vector3d A(0.05, -0.03, 0.02);
  const Eigen::Matrix3d bRcd = rotationOf(scene.bMcd);
  const Eigen::Vector3d d_true = -bRcd.transpose() * A;
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q;
  vpServoSecondOrder task;
  task.addFeature(t);
  task.addFeature(q);
  task.setGains(paperKp, paperKd);
  task.setErrorDerivative(type, T);
  FreeFlyingCamera camera(scene.bMcd);
  ObserverRun r;
  for (unsigned int k = 0; k <= 200; ++k) {
    const double time = k * T;
    const vpHomogeneousMatrix bMcd = makePose(bRcd, translationOf(scene.bMcd) + 0.5 * A * time * time);
    const vpHomogeneousMatrix cdMc = bMcd.inverse() * camera.wMc;
    t.buildFrom(cdMc);
    q.buildFrom(cdMc);
    const vpColVector a = task.computeControlLaw(toVisp(camera.v));
    const Eigen::VectorXd d_hat = toEigenX(task.getObserverDisturbance());
    const double d_error =
        std::max((d_hat.head<3>() - d_true).cwiseAbs().maxCoeff(), d_hat.tail<3>().cwiseAbs().maxCoeff());
    if (k == 20)
      r.d_error_1s = d_error / d_true.cwiseAbs().maxCoeff();
    r.d_error = d_error;
    r.e_final = task.getError().infinityNorm();
    r.e_dot_final = task.getErrorDerivative().infinityNorm();
    camera.step(toEigen(a), T, 50);
  }
  return r;
}
} // namespace

TEST(ErrorDerivative, ObserverRejectsAConstantDesiredAcceleration)
{
  const ObserverRun obs = constantAcceleration(vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER);
  const ObserverRun lv = constantAcceleration(vpServoSecondOrder::ERROR_DERIVATIVE_LV);
  std::printf("constant desired acceleration, 20 Hz: observer |d_hat - d| %.1e (relative) at 1 s, %.1e m/s^2 at 10 s, "
              "|e| %.1e, |e_dot| %.1e at 10 s; L v: |e| %.2e at 10 s\n",
              obs.d_error_1s, obs.d_error, obs.e_final, obs.e_dot_final, lv.e_final);
  // The observer's slowest eigenvalues (default 15 rad/s) have the modulus e^{-0.375} = 0.69 per period, 5e-4 after
  // 20 periods (3.6e-4 measured). After 200 periods only rounding is left (1e-13 measured): 1e-11 leaves two decades
  // for the rounding of other compilers and flags, eleven below |d|.
  EXPECT_LT(obs.d_error_1s, 1e-3);
  EXPECT_LT(obs.d_error, 1e-11);
  EXPECT_LT(obs.e_final, 1e-11);
  EXPECT_LT(obs.e_dot_final, 1e-11);
  // L v damps the camera's own velocity instead of the error's rate: the error grows with the desired frame's speed,
  // to kd |v*| / kp ~ 0.3 m at 10 s.
  EXPECT_GT(lv.e_final, 0.1);
}
