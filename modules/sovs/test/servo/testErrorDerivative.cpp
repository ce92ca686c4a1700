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
