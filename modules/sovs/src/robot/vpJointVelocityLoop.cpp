// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpJointVelocityLoop.cpp
  \brief The computed-torque joint velocity loop of a robot's drive, over any vpArmModel.
*/
#include <visp3/sovs/vpJointVelocityLoop.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include <visp3/core/vpException.h>

vpJointVelocityLoop::vpJointVelocityLoop(vpArmModel &model_) : model(model_), n(model_.nq())
{
  const Eigen::Index ne = static_cast<Eigen::Index>(n);
  dq_max = tau_max = Eigen::VectorXd::Constant(ne, std::numeric_limits<double>::infinity());
  dq_des = dq_des_last = dq_ref = ddq = tau_loop = tau_0 = Eigen::VectorXd::Zero(ne);
  v_cam_des.setZero();
}

void vpJointVelocityLoop::setGain(double kv_)
{
  if (!std::isfinite(kv_) || kv_ <= 0.0) {
    throw vpException(vpException::badValue, "vpJointVelocityLoop::setGain: kv = %g 1/s must be finite and > 0", kv_);
  }
  kv = kv_;
}

void vpJointVelocityLoop::setCameraVelocityDamping(double lambda)
{
  if (!std::isfinite(lambda) || lambda < 0.0) {
    throw vpException(vpException::badValue,
                      "vpJointVelocityLoop::setCameraVelocityDamping: lambda = %g must be finite and >= 0", lambda);
  }
  lambda_cam = lambda;
}

void vpJointVelocityLoop::checkLimits(const char *where, const char *name,
                                      const Eigen::Ref<const Eigen::VectorXd> &x) const
{
  if (x.size() != static_cast<Eigen::Index>(n)) {
    throw vpException(vpException::dimensionError, "vpJointVelocityLoop::%s: %s has size %ld, the arm has %u joints",
                      where, name, static_cast<long>(x.size()), n);
  }
  for (unsigned int i = 0; i < n; ++i) {
    if (!(x(i) > 0.0)) {
      throw vpException(vpException::badValue, "vpJointVelocityLoop::%s: %s[%u] = %g must be > 0", where, name, i,
                        x(i));
    }
  }
}

void vpJointVelocityLoop::setVelocityLimits(const Eigen::Ref<const Eigen::VectorXd> &dq_max_)
{
  checkLimits("setVelocityLimits", "dq_max", dq_max_);
  dq_max = dq_max_;
}

void vpJointVelocityLoop::setTorqueLimits(const Eigen::Ref<const Eigen::VectorXd> &tau_max_)
{
  checkLimits("setTorqueLimits", "tau_max", tau_max_);
  tau_max = tau_max_;
}

void vpJointVelocityLoop::setJointVelocity(const Eigen::Ref<const Eigen::VectorXd> &dq_des_)
{
  if (dq_des_.size() != static_cast<Eigen::Index>(n)) {
    throw vpException(vpException::dimensionError,
                      "vpJointVelocityLoop::setJointVelocity: dq_des has size %ld, the arm has %u joints",
                      static_cast<long>(dq_des_.size()), n);
  }
  for (unsigned int i = 0; i < n; ++i) {
    if (!std::isfinite(dq_des_(i))) {
      throw vpException(vpException::badValue, "vpJointVelocityLoop::setJointVelocity: dq_des[%u] = %g is not finite",
                        i, dq_des_(i));
    }
  }
  dq_des = dq_des_;
  command = JOINT_VELOCITY;
}

void vpJointVelocityLoop::setCameraVelocity(const vpArmModel::Vector6 &v_c)
{
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(v_c(i))) {
      throw vpException(vpException::badValue, "vpJointVelocityLoop::setCameraVelocity: v_c[%d] = %g is not finite", i,
                        v_c(i));
    }
  }
  v_cam_des = v_c;
  command = CAMERA_VELOCITY;
}

void vpJointVelocityLoop::computeTorque(const vpArmModel::ConstVectorRef &q, const vpArmModel::ConstVectorRef &dq,
                                        Eigen::Ref<Eigen::VectorXd> tau)
{
  if (tau.size() != static_cast<Eigen::Index>(n)) {
    throw vpException(vpException::dimensionError,
                      "vpJointVelocityLoop::computeTorque: tau has size %ld, the arm has %u joints",
                      static_cast<long>(tau.size()), n);
  }
  model.update(q, dq);
  if (command == JOINT_VELOCITY) {
    dq_ref = dq_des;
  } else {
    const vpArmModel::Matrix6X &cJc = model.get_cJc();
    Eigen::Matrix<double, 6, 6> A = cJc * cJc.transpose();
    A.diagonal().array() += lambda_cam * lambda_cam;
    dq_ref.noalias() = cJc.transpose() * A.ldlt().solve(v_cam_des);
  }
  dq_des_last = dq_ref;
  // A uniform scale keeps the commanded direction (the camera path) while respecting every speed limit.
  scale = 1.0;
  for (unsigned int i = 0; i < n; ++i) {
    const double ratio = std::abs(dq_ref(i)) / dq_max(i);
    if (ratio > 1.0) {
      scale = std::min(scale, 1.0 / ratio);
    }
  }
  if (scale < 1.0) {
    dq_ref *= scale;
  }
  // tau = tau_0 + alpha tau_loop with the largest alpha in [0, 1] that keeps every torque within its limit.
  ddq.noalias() = kv * (dq_ref - dq);
  tau_loop.noalias() = model.get_M() * ddq;
  tau_0 = model.get_h() + model.get_friction();
  alpha = 1.0;
  for (unsigned int i = 0; i < n; ++i) {
    if (tau_loop(i) > 0.0) {
      alpha = std::min(alpha, (tau_max(i) - tau_0(i)) / tau_loop(i));
    } else if (tau_loop(i) < 0.0) {
      alpha = std::min(alpha, (-tau_max(i) - tau_0(i)) / tau_loop(i));
    }
  }
  alpha = std::max(alpha, 0.0);
  tau = tau_0;
  tau.noalias() += alpha * tau_loop;
}
