/*!
  \file vpComputedTorque.cpp
  \brief Joint-space resolution (23) of a camera acceleration and computed torque (24).
*/
#include <visp3/sovs/vpComputedTorque.h>

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include <visp3/core/vpException.h>

namespace
{
// Singular values of cJc below this threshold get damped; above it the pseudo-inverse is exact. The Gen3 camera
// Jacobian has singular values of order 0.1 to 1 (m or rad per rad) away from singularities.
const double damping_threshold_factor = 100.0;

void checkSize(const char *name, Eigen::Index size, unsigned int expected)
{
  if (size != static_cast<Eigen::Index>(expected)) {
    std::ostringstream os;
    os << "vpComputedTorque: " << name << " has size " << size << ", the model has " << expected << " joints";
    throw vpException(vpException::dimensionError, os.str());
  }
}

template <typename Derived> void checkFinite(const char *name, const Eigen::MatrixBase<Derived> &x)
{
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) {
      std::ostringstream os;
      os << "vpComputedTorque: " << name << "[" << i << "] = " << x(i) << " is not finite";
      throw vpException(vpException::badValue, os.str());
    }
  }
}
// The state and the command of one control step, as compute() and computeFromUpdatedModel() take them.
void checkState(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const vpArmModel::Vector6 &a, unsigned int n)
{
  checkSize("q", q.size(), n);
  checkSize("dq", dq.size(), n);
  checkFinite("q", q);
  checkFinite("dq", dq);
  checkFinite("a", a);
}

// A gain or damping that must be finite and >= 0; `what` names it with its unit.
void checkNonNegative(const char *what, double value, const char *unit)
{
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream os;
    os << "vpComputedTorque: " << what << " = " << value << unit << " must be finite and >= 0";
    throw vpException(vpException::badValue, os.str());
  }
}
} // namespace

vpComputedTorque::vpComputedTorque(vpArmModel &arm_model)
    : model(arm_model), k_null(10.0), k_posture(0.0), lambda(1e-4), q_rest(), ddq(), ddq0(), v(), Jp(), N()
{
  const Eigen::Index n = static_cast<Eigen::Index>(model.nq());
  ddq = Eigen::VectorXd::Zero(n);
  ddq0 = Eigen::VectorXd::Zero(n);
  q_rest = Eigen::VectorXd::Zero(n);
  v.setZero();
  Jp = Eigen::MatrixXd::Zero(n, 6);
  N = Eigen::MatrixXd::Zero(n, n);
}

void vpComputedTorque::setNullSpaceDamping(double k)
{
  checkNonNegative("null-space damping k_null", k, " 1/s");
  k_null = k;
}

void vpComputedTorque::setRestPosture(const Eigen::VectorXd &q, double k)
{
  checkSize("q_rest", q.size(), model.nq());
  checkFinite("q_rest", q);
  checkNonNegative("posture gain k_posture", k, " 1/s²");
  q_rest = q;
  k_posture = k;
}

void vpComputedTorque::setDamping(double lambda_)
{
  checkNonNegative("pseudo-inverse damping lambda", lambda_, "");
  lambda = lambda_;
}

void vpComputedTorque::compute(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const vpArmModel::Vector6 &a,
                               Eigen::VectorXd &tau)
{
  checkState(q, dq, a, model.nq());

  model.update(q, dq);
  resolve(q, dq, a, tau);
}

void vpComputedTorque::computeFromUpdatedModel(const Eigen::VectorXd &q, const Eigen::VectorXd &dq,
                                               const vpArmModel::Vector6 &a, Eigen::VectorXd &tau)
{
  checkState(q, dq, a, model.nq());
  resolve(q, dq, a, tau);
}

void vpComputedTorque::resolve(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const vpArmModel::Vector6 &a,
                               Eigen::VectorXd &tau)
{
  const unsigned int n = model.nq();
  const vpArmModel::Matrix6X &cJc = model.get_cJc();
  v.noalias() = cJc * dq;

  // Damped pseudo-inverse from the eigen-decomposition of cJc cJc^T = U S^2 U^T (fixed 6x6, no allocation):
  // cJc^+ = cJc^T U diag(1 / (s_i^2 + l_i^2)) U^T, with the numerical filtering of Maciejewski and Klein,
  // l_i^2 = lambda^2 (1 - (s_i / eps)^2) for s_i < eps, so only the smallest singular values are damped.
  const Eigen::Matrix<double, 6, 6> JJt = cJc * cJc.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(JJt);
  const double eps = damping_threshold_factor * lambda;
  Eigen::Matrix<double, 6, 1> inv_s2;
  for (int i = 0; i < 6; ++i) {
    const double s2 = std::max(eig.eigenvalues()(i), 0.0);
    double l2 = 0.0;
    if (eps > 0.0 && s2 < eps * eps) {
      l2 = lambda * lambda * (1.0 - s2 / (eps * eps));
    }
    const double den = s2 + l2;
    inv_s2(i) = den > 0.0 ? 1.0 / den : 0.0;
  }
  const Eigen::Matrix<double, 6, 6> JJt_inv = eig.eigenvectors() * inv_s2.asDiagonal() * eig.eigenvectors().transpose();
  Jp.noalias() = cJc.transpose() * JJt_inv;

  // (23) with the drift, plus the self-motion damping projected onto the null space of cJc.
  ddq0.noalias() = -k_null * dq;
  if (k_posture > 0.0) {
    ddq0.noalias() -= k_posture * (q - q_rest);
  }
  N.setIdentity();
  N.noalias() -= Jp * cJc;
  const vpArmModel::Vector6 a_task = a - model.get_c_a_drift();
  ddq.noalias() = Jp * a_task;
  ddq.noalias() += N * ddq0;

  // (24), the friction term evaluated by the model.
  if (tau.size() != static_cast<Eigen::Index>(n)) {
    tau.resize(n);
  }
  tau.noalias() = model.get_M() * ddq;
  tau += model.get_h();
  tau += model.get_friction();
}

vpColVector vpComputedTorque::compute(const vpColVector &q, const vpColVector &dq, const vpColVector &a)
{
  const unsigned int n = model.nq();
  checkSize("q", q.size(), n);
  checkSize("dq", dq.size(), n);
  if (a.size() != 6) {
    std::ostringstream os;
    os << "vpComputedTorque: the camera acceleration a has size " << a.size() << ", expected 6";
    throw vpException(vpException::dimensionError, os.str());
  }
  const Eigen::Map<const Eigen::VectorXd> q_e(q.data, n);
  const Eigen::Map<const Eigen::VectorXd> dq_e(dq.data, n);
  const Eigen::Map<const vpArmModel::Vector6> a_e(a.data);
  Eigen::VectorXd tau;
  compute(q_e, dq_e, a_e, tau);
  vpColVector tau_v(n);
  Eigen::Map<Eigen::VectorXd>(tau_v.data, n) = tau;
  return tau_v;
}
