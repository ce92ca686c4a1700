// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpConstrainedVelocityCommand.cpp
  \brief The constrained joint mapping at velocity level: the next joint velocity command of a velocity interface.
*/
#include <visp3/sovs/vpConstrainedVelocityCommand.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include <visp3/core/vpException.h>

namespace
{
// The squared singular values below (threshold_factor lambda)^2 are damped, as in vpComputedTorque.
const double damping_threshold_factor = 100.0;

// Runs a setter of the joint mapping; its refusal is thrown again, same code, named by this class's method.
template <typename F> void forward(const char *where, F &&f)
{
  try {
    f();
  } catch (const vpException &e) {
    throw vpException(e.getCode(), std::string("vpConstrainedVelocityCommand::") + where + ": " + e.getStringMessage());
  }
}

void checkVector(const char *name, const vpConstrainedVelocityCommand::ConstVectorRef &x, Eigen::Index n,
                 const char *unit)
{
  if (x.size() != n)
    throw vpException(vpException::dimensionError,
                      "vpConstrainedVelocityCommand::compute: %s has size %ld, the model has %ld joints", name,
                      static_cast<long>(x.size()), static_cast<long>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(x(i)))
      throw vpException(vpException::badValue, "vpConstrainedVelocityCommand::compute: %s[%ld] = %g %s is not finite",
                        name, static_cast<long>(i), x(i), unit);
}

// The period, checked with the model before the joint mapping is built on them.
double checkedPeriod(const vpArmModel &model, double dt)
{
  if (!(std::isfinite(dt) && dt > 0.0))
    throw vpException(vpException::badValue,
                      "vpConstrainedVelocityCommand::vpConstrainedVelocityCommand: the control period dt = %g s must "
                      "be finite and > 0",
                      dt);
  if (model.nq() == 0)
    throw vpException(vpException::dimensionError,
                      "vpConstrainedVelocityCommand::vpConstrainedVelocityCommand: the arm model has no joint");
  return dt;
}
} // namespace

//! The smaller Gram matrix of the camera Jacobian, its eigen-decomposition and the damped inverses of its
//! eigenvalues, sized once.
struct vpConstrainedVelocityCommand::PseudoInverse {
  //! Sized for a Gram matrix of \e m x \e m: m = min(nq, 6).
  explicit PseudoInverse(Eigen::Index m) : gram(Eigen::MatrixXd::Zero(m, m)), eig(m), inv_s2(Eigen::VectorXd::Zero(m))
  {
  }
  Eigen::MatrixXd gram;                               //!< J J^T, or J^T J for fewer than six joints
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig; //!< its eigen-decomposition
  Eigen::VectorXd inv_s2;                             //!< the damped inverses of its eigenvalues
};

vpConstrainedVelocityCommand::~vpConstrainedVelocityCommand() = default;

vpConstrainedVelocityCommand::vpConstrainedVelocityCommand(vpArmModel &arm_model, double dt_)
    : model(arm_model), n(static_cast<Eigen::Index>(arm_model.nq())), dt(checkedPeriod(arm_model, dt_)), lambda(1e-4),
      mapping(arm_model, dt), pinv(new PseudoInverse(std::min<Eigen::Index>(n, 6)))
{
  Jp = Eigen::MatrixXd::Zero(n, 6);
  dq_ref = ddq_ref = ddq = tau = dq_cmd = dq_out = dq_ref_out = Eigen::VectorXd::Zero(n);
  v_out.setZero();
}

void vpConstrainedVelocityCommand::setDamping(double lambda_)
{
  if (!(std::isfinite(lambda_) && lambda_ >= 0.0))
    throw vpException(vpException::badValue,
                      "vpConstrainedVelocityCommand::setDamping: lambda = %g must be finite and >= 0", lambda_);
  lambda = lambda_;
}

void vpConstrainedVelocityCommand::setJointLimits(const ConstVectorRef &q_min, const ConstVectorRef &q_max,
                                                  const ConstVectorRef &dq_max)
{
  forward("setJointLimits", [&]() { mapping.setJointLimits(q_min, q_max, dq_max); });
}

void vpConstrainedVelocityCommand::setAccelerationLimits(const ConstVectorRef &ddq_max)
{
  forward("setAccelerationLimits", [&]() { mapping.setAccelerationLimits(ddq_max); });
}

void vpConstrainedVelocityCommand::setVisibility(const vpCameraParameters &cam, unsigned int width, unsigned int height,
                                                 double margin, double k0, double k1)
{
  forward("setVisibility", [&]() { mapping.setVisibility(cam, width, height, margin, k0, k1); });
}

void vpConstrainedVelocityCommand::clearVisibility()
{
  mapping.clearVisibility();
}

void vpConstrainedVelocityCommand::setObjectPoints(const std::vector<vpPoint> &points)
{
  forward("setObjectPoints", [&]() { mapping.setObjectPoints(points); });
}

void vpConstrainedVelocityCommand::setObjectPose(const vpHomogeneousMatrix &fMo)
{
  forward("setObjectPose", [&]() { mapping.setObjectPose(fMo); });
}

void vpConstrainedVelocityCommand::setCostWeights(double epsilon, double w_visibility, double w_hard)
{
  forward("setCostWeights", [&]() { mapping.setCostWeights(epsilon, w_visibility, w_hard); });
}

void vpConstrainedVelocityCommand::pseudoInverse()
{
  // J^+ = V diag(s_i / (s_i^2 + l_i^2)) U^T from the eigen-decomposition of the smaller Gram matrix: J J^T (6 x 6)
  // for an arm of 6 joints or more, J^T J (n x n) below, so that no direction outside the range of J is inverted.
  const vpArmModel::Matrix6X &J = model.get_cJc();
  Eigen::MatrixXd &gram = pinv->gram;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> &eig = pinv->eig;
  Eigen::VectorXd &inv_s2 = pinv->inv_s2;
  const bool wide = n >= 6;
  if (wide)
    gram.noalias() = J * J.transpose();
  else
    gram.noalias() = J.transpose() * J;
  eig.compute(gram);
  const double eta = damping_threshold_factor * lambda;
  for (Eigen::Index i = 0; i < inv_s2.size(); ++i) {
    const double s2 = std::max(eig.eigenvalues()(i), 0.0);
    double l2 = 0.0;
    if (eta > 0.0 && s2 < eta * eta)
      l2 = lambda * lambda * (1.0 - s2 / (eta * eta));
    const double den = s2 + l2;
    inv_s2(i) = den > 0.0 ? 1.0 / den : 0.0;
  }
  if (wide)
    Jp.noalias() = J.transpose() * (eig.eigenvectors() * inv_s2.asDiagonal() * eig.eigenvectors().transpose());
  else
    Jp.noalias() = (eig.eigenvectors() * inv_s2.asDiagonal() * eig.eigenvectors().transpose()) * J.transpose();
}

vpConstrainedVelocityCommand::Status vpConstrainedVelocityCommand::compute(const ConstVectorRef &q,
                                                                           const ConstVectorRef &dq,
                                                                           const vpArmModel::Vector6 &v,
                                                                           Eigen::VectorXd &dq_next)
{
  checkVector("q", q, n, "rad");
  checkVector("dq", dq, n, "rad/s");
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(v(i)))
      throw vpException(vpException::badValue, "vpConstrainedVelocityCommand::compute: v[%d] = %g is not finite", i,
                        v(i));
  model.update(q, dq);
  const vpArmModel::Matrix6X &J = model.get_cJc();
  if (J.cols() != n)
    throw vpException(vpException::dimensionError,
                      "vpConstrainedVelocityCommand::compute: the model's Jacobian has %ld columns, not %ld",
                      static_cast<long>(J.cols()), static_cast<long>(n));
  if (!J.allFinite())
    throw vpException(vpException::fatalError, "vpConstrainedVelocityCommand::compute: the model's Jacobian at q is "
                                               "not finite");
  pseudoInverse();
  dq_ref.noalias() = Jp * v;
  ddq_ref = (dq_ref - dq) / dt;
  if (!ddq_ref.allFinite())
    throw vpException(vpException::badValue,
                      "vpConstrainedVelocityCommand::compute: the command J^+ v or its rate (J^+ v - dq) / dt is not "
                      "finite (|v| = %g)",
                      v.norm());
  // The mapping checks its inputs and the model's outputs and changes nothing when it throws.
  const Status status = mapping.compute(q, dq, ddq_ref, ddq, tau);
  dq_cmd = dq;
  dq_cmd.noalias() += dt * ddq;
  dq_out = dq_cmd;
  dq_ref_out = dq_ref;
  v_out.noalias() = J * dq_cmd;
  dq_next = dq_cmd;
  return status;
}

vpColVector vpConstrainedVelocityCommand::compute(const vpColVector &q, const vpColVector &dq, const vpColVector &v)
{
  if (v.size() != 6)
    throw vpException(vpException::dimensionError,
                      "vpConstrainedVelocityCommand::compute: v has %u values, a camera twist has 6", v.size());
  const Eigen::Map<const Eigen::VectorXd> q_e(q.data, q.size()), dq_e(dq.data, dq.size());
  vpArmModel::Vector6 v_e;
  for (unsigned int i = 0; i < 6; ++i)
    v_e(i) = v[i];
  Eigen::VectorXd out;
  compute(q_e, dq_e, v_e, out);
  vpColVector r(static_cast<unsigned int>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    r[static_cast<unsigned int>(i)] = out(i);
  return r;
}
