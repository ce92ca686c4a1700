// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/sovs/vpPoseFilter.h>

#include "../feature/vpFeatureCheck.h"

namespace
{
typedef Eigen::Matrix<double, 6, 1> Vector6;

// Exponential of SE(3) for the body twist xi = (rho, phi) held for unit time, as vpExponentialMap::direct().
void expSE3(const Vector6 &xi, Eigen::Quaterniond &q, Eigen::Vector3d &t)
{
  const Eigen::Vector3d rho = xi.head<3>(), phi = xi.tail<3>();
  const double theta = phi.norm();
  // V = I + A [phi]x + B [phi]x^2; the series below 1e-4 rad are exact to rounding.
  double A, B;
  if (theta < 1e-4) {
    A = 0.5 - theta * theta / 24.;
    B = 1. / 6. - theta * theta / 120.;
    q = Eigen::Quaterniond(1., 0.5 * phi[0], 0.5 * phi[1], 0.5 * phi[2]).normalized();
  } else {
    A = (1. - std::cos(theta)) / (theta * theta);
    B = (theta - std::sin(theta)) / (theta * theta * theta);
    q = Eigen::Quaterniond(Eigen::AngleAxisd(theta, phi / theta));
  }
  t = rho + A * phi.cross(rho) + B * phi.cross(phi.cross(rho));
}

// Rotation vector of a unit quaternion, the angle in [0, pi].
Eigen::Vector3d logSO3(const Eigen::Quaterniond &q)
{
  const double sign = q.w() < 0. ? -1. : 1.;
  const Eigen::Vector3d u = sign * q.vec();
  const double s = u.norm();
  if (s < 1e-12)
    return 2. * u;
  return 2. * std::atan2(s, sign * q.w()) / s * u;
}

Eigen::Quaterniond expSO3(const Eigen::Vector3d &phi)
{
  const double theta = phi.norm();
  if (theta < 1e-12)
    return Eigen::Quaterniond(1., 0.5 * phi[0], 0.5 * phi[1], 0.5 * phi[2]).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(theta, phi / theta));
}

void checkPositive(double x, const char *where, const char *name)
{
  if (!std::isfinite(x) || x <= 0.)
    throw vpException(vpException::badValue, "%s: %s = %g must be finite and > 0", where, name, x);
}

} // namespace

vpPoseFilter::vpPoseFilter(vpObjectMotionModel model_)
    : model(STATIC_OBJECT), initialized(false), q_oc(Eigen::Quaterniond::Identity()), p_oc(Eigen::Vector3d::Zero()),
      drift(Vector6::Zero()), position(), orientation(), gain_t(0.), gain_r(0.), cMo_filtered()
{
  position.P.setZero();
  orientation.P.setZero();
  position.sigma = 0.005;
  orientation.sigma = vpMath::rad(0.5);
  position.q = 0.0005;
  orientation.q = vpMath::rad(0.05);
  position.s = 0.02;
  orientation.s = 0.01;
  setObjectMotionModel(model_);
}

void vpPoseFilter::setMeasurementNoise(double sigma_t, double sigma_r)
{
  checkPositive(sigma_t, "vpPoseFilter::setMeasurementNoise", "sigma_t");
  checkPositive(sigma_r, "vpPoseFilter::setMeasurementNoise", "sigma_r");
  position.sigma = sigma_t;
  orientation.sigma = sigma_r;
}

void vpPoseFilter::setProcessNoise(double q_t, double q_r)
{
  checkPositive(q_t, "vpPoseFilter::setProcessNoise", "q_t");
  checkPositive(q_r, "vpPoseFilter::setProcessNoise", "q_r");
  position.q = q_t;
  orientation.q = q_r;
}

void vpPoseFilter::setObjectAccelerationNoise(double s_t, double s_r)
{
  checkPositive(s_t, "vpPoseFilter::setObjectAccelerationNoise", "s_t");
  checkPositive(s_r, "vpPoseFilter::setObjectAccelerationNoise", "s_r");
  position.s = s_t;
  orientation.s = s_r;
}

void vpPoseFilter::setObjectMotionModel(vpObjectMotionModel m)
{
  if (m != STATIC_OBJECT && m != CONSTANT_VELOCITY_OBJECT)
    throw vpException(vpException::badValue,
                      "vpPoseFilter::setObjectMotionModel: the model %d is not STATIC_OBJECT (0) or "
                      "CONSTANT_VELOCITY_OBJECT (1)",
                      static_cast<int>(m));
  model = m;
  reset();
}

void vpPoseFilter::reset()
{
  initialized = false;
  drift.setZero();
  gain_t = gain_r = 0.;
}

void vpPoseFilter::initializeVariance(Group &g) const
{
  g.P.setZero();
  g.P(0, 0) = g.sigma * g.sigma;
  // The object velocity starts at zero with the variance its acceleration noise builds in one second.
  if (model == CONSTANT_VELOCITY_OBJECT)
    g.P(1, 1) = g.s * g.s;
}

void vpPoseFilter::predictVariance(Group &g, double dt) const
{
  // Per axis, (pose, drift) with pose_{k+1} = pose_k + dt drift: P <- F P F^T + Q.
  if (model == CONSTANT_VELOCITY_OBJECT) {
    Eigen::Matrix2d F;
    F << 1., dt, 0., 1.;
    Eigen::Matrix2d Q;
    Q << dt * dt * dt / 3., dt * dt / 2., dt * dt / 2., dt;
    g.P = F * g.P * F.transpose() + g.s * g.s * Q;
  }
  g.P(0, 0) += g.q * g.q * dt;
}

Eigen::Vector2d vpPoseFilter::correctVariance(Group &g) const
{
  const double S = g.P(0, 0) + g.sigma * g.sigma;
  const Eigen::Vector2d K(g.P(0, 0) / S, g.P(1, 0) / S);
  const Eigen::RowVector2d HP = g.P.row(0);
  g.P -= K * HP;
  return K;
}

void vpPoseFilter::predict(const vpColVector &v, const vpColVector &a, double dt)
{
  const char *where = "vpPoseFilter::predict";
  const Vector6 tw = sovs_detail::toVector6(v, where, "v"), acc = sovs_detail::toVector6(a, where, "a");
  checkPositive(dt, where, "dt");
  if (!initialized)
    return;

  // Into temporaries, committed once the new state is known to be finite.
  // Camera displacement: exp(dt v + dt^2/2 v_dot) with the body-twist rate v_dot = a + [v x w; 0].
  Vector6 v_dot = acc;
  v_dot.head<3>() += tw.head<3>().cross(tw.tail<3>());
  Eigen::Quaterniond q_cam;
  Eigen::Vector3d t_cam;
  expSE3(dt * tw + 0.5 * dt * dt * v_dot, q_cam, t_cam);
  Eigen::Vector3d p = p_oc + q_oc * t_cam;
  Eigen::Quaterniond q = q_oc * q_cam;
  if (model == CONSTANT_VELOCITY_OBJECT) {
    // The object's motion as a drift of the camera's pose in the object frame, position and orientation apart.
    p += dt * drift.head<3>();
    q = expSO3(dt * drift.tail<3>()) * q;
  }
  q.normalize();
  Group pos = position, ori = orientation;
  predictVariance(pos, dt);
  predictVariance(ori, dt);
  checkState(where, p, q, drift, pos, ori);
  p_oc = p;
  q_oc = q;
  position = pos;
  orientation = ori;
  writeOutput();
}

const vpHomogeneousMatrix &vpPoseFilter::correct(const vpHomogeneousMatrix &cMo)
{
  const char *where = "vpPoseFilter::correct";
  double R[3][3];
  sovs_detail::rotationEntries(cMo, R);
  for (unsigned int i = 0; i < 3; ++i)
    sovs_detail::checkFinite(cMo[i][3], where, i == 0 ? "tx" : (i == 1 ? "ty" : "tz"));
  sovs_detail::checkRotation(R, where);

  // The measured camera pose in the object frame: oRc = cRo^T, o_t_c = -cRo^T c_t_o.
  Eigen::Matrix3d R_co;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      R_co(i, j) = R[i][j];
  const Eigen::Matrix3d R_oc = R_co.transpose();
  const Eigen::Vector3d p_m = -R_oc * Eigen::Vector3d(cMo[0][3], cMo[1][3], cMo[2][3]);
  const Eigen::Quaterniond q_m = Eigen::Quaterniond(R_oc).normalized();

  Eigen::Vector3d p = p_m;
  Eigen::Quaterniond q = q_m;
  Vector6 drift_new = Vector6::Zero();
  Group pos = position, ori = orientation;
  double k_t = 1., k_r = 1.;
  if (!initialized) {
    initializeVariance(pos);
    initializeVariance(ori);
  } else {
    const Eigen::Vector3d dp = p_m - p_oc;
    const Eigen::Vector3d dtheta = logSO3(q_m * q_oc.conjugate());
    const Eigen::Vector2d K_t = correctVariance(pos), K_r = correctVariance(ori);
    p = p_oc + K_t[0] * dp;
    q = expSO3(K_r[0] * dtheta) * q_oc;
    q.normalize();
    drift_new = drift;
    if (model == CONSTANT_VELOCITY_OBJECT) {
      drift_new.head<3>() += K_t[1] * dp;
      drift_new.tail<3>() += K_r[1] * dtheta;
    }
    k_t = K_t[0];
    k_r = K_r[0];
  }
  checkState(where, p, q, drift_new, pos, ori);
  p_oc = p;
  q_oc = q;
  drift = drift_new;
  position = pos;
  orientation = ori;
  gain_t = k_t;
  gain_r = k_r;
  initialized = true;
  writeOutput();
  return cMo_filtered;
}

void vpPoseFilter::checkState(const char *where, const Eigen::Vector3d &p, const Eigen::Quaterniond &q,
                              const Vector6 &drift_new, const Group &pos, const Group &ori)
{
  using sovs_detail::allFinite;
  if (!allFinite(p) || !allFinite(q.coeffs()) || !allFinite(drift_new) || !allFinite(pos.P) || !allFinite(ori.P))
    throw vpException(vpException::fatalError,
                      "%s: the filtered pose is not finite (position %g %g %g, quaternion %g %g %g %g): check the "
                      "twist, the acceleration, dt and the measurement; the filter is unchanged",
                      where, p[0], p[1], p[2], q.w(), q.x(), q.y(), q.z());
}

void vpPoseFilter::writeOutput()
{
  // cMo = oMc^-1: cRo = oRc^T, c_t_o = -oRc^T o_t_c.
  const Eigen::Matrix3d R_co = q_oc.toRotationMatrix().transpose();
  const Eigen::Vector3d t_co = -R_co * p_oc;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 3; ++j)
      cMo_filtered[i][j] = R_co(i, j);
    cMo_filtered[i][3] = t_co[i];
  }
}

const vpHomogeneousMatrix &vpPoseFilter::get_cMo() const
{
  if (!initialized)
    throw vpException(vpException::notInitialized,
                      "vpPoseFilter::get_cMo: no measurement since the last reset; call correct() first");
  return cMo_filtered;
}

vpColVector vpPoseFilter::getObjectVelocity() const
{
  // drift = (-u_o - w_o x p, -w_o) for the object twist (u_o, w_o) in o.
  const Eigen::Vector3d w_o = -drift.tail<3>();
  const Eigen::Vector3d u_o = -drift.head<3>() - w_o.cross(p_oc);
  vpColVector out(6);
  for (unsigned int i = 0; i < 3; ++i) {
    out[i] = u_o[i];
    out[3 + i] = w_o[i];
  }
  return out;
}
