// SPDX-License-Identifier: GPL-3.0-or-later
// Arm models for the tests and benchmarks of the joint mapping: one that returns what its user stores, and a
// redundant arm whose outputs depend on the state. Without GoogleTest, so that the benchmarks include it too.
#ifndef sovsTestArms_h
#define sovsTestArms_h

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>
#include <visp3/sovs/vpArmModel.h>

namespace sovs_test
{
/*!
  An arm model that returns what the test stores in its members: the camera pose, the camera Jacobian, the drift, the
  inertia, the bias forces and the friction of nq joints, all zero but for the Jacobian and the inertia, both the
  identity, and the pose, the identity too. update() changes nothing; a derived model overrides it to make the outputs
  depend on the state.
*/
class StoredArm : public vpStoredArmModel
{
public:
  explicit StoredArm(unsigned int nq_) : vpStoredArmModel(nq_), joints(nq_)
  {
    cJc = Matrix6X::Identity(6, nq_);
    M = Eigen::MatrixXd::Identity(nq_, nq_);
  }
  unsigned int nq() const override { return joints; }
  void update(const ConstVectorRef &, const ConstVectorRef &) override {}

  using vpStoredArmModel::c_a_drift;
  using vpStoredArmModel::cJc;
  using vpStoredArmModel::fMc;
  using vpStoredArmModel::friction;
  using vpStoredArmModel::h;
  using vpStoredArmModel::M;

private:
  unsigned int joints;
};

/*!
  A redundant arm (7 joints) with a constant camera Jacobian of rank 6 and a full state-dependent inertia
  \f${\bf M} = {\bf B}{\bf B}^\top + \mathrm{diag}(0.5 + 0.2 i + 0.05 q_i^2)\f$, bias forces
  \f$g \sin q_i + 0.2 \dot q_i^2\f$, friction \f$c \dot q_i\f$ and the drift
  \f$0.1 {\bf J}\dot q + d \|\dot q\|^2 {\bf e}_1\f$, with the coefficients \e g, \e c and \e d of the constructor.
  Its camera pose is the user's.
*/
class AffineArm : public StoredArm
{
public:
  static constexpr int n = 7;
  explicit AffineArm(double gravity_ = 4.0, double friction_coefficient_ = 0.05, double drift_coefficient_ = 0.05)
      : StoredArm(n), B(n, n), gravity(gravity_), friction_coefficient(friction_coefficient_),
        drift_coefficient(drift_coefficient_)
  {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < n; ++j)
        cJc(i, j) = (i == j ? 1.0 : 0.0) + 0.1 * static_cast<double>((i + 2 * j) % 5) - 0.2;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        B(i, j) = 0.1 * std::sin(1.0 + i + 2.0 * j);
  }
  void update(const ConstVectorRef &q, const ConstVectorRef &dq) override
  {
    M = B * B.transpose();
    for (int i = 0; i < n; ++i) {
      M(i, i) += 0.5 + 0.2 * i + 0.05 * q(i) * q(i);
      h(i) = gravity * std::sin(q(i)) + 0.2 * dq(i) * dq(i);
      friction(i) = friction_coefficient * dq(i);
    }
    c_a_drift = 0.1 * cJc * dq;
    c_a_drift(0) += drift_coefficient * dq.squaredNorm();
  }

  Eigen::MatrixXd B;

private:
  double gravity, friction_coefficient, drift_coefficient;
};

/*!
  A camera flying freely, as an arm of six joints whose velocities are the camera twist: cJc = I, and the classical
  acceleration a = v_dot - [v x w; 0], so the drift is -[v x w; 0]. Unit inertia, no bias force; the pose is the
  test's.
*/
class FreeCameraArm : public StoredArm
{
public:
  FreeCameraArm() : StoredArm(6) {}
  void update(const ConstVectorRef &, const ConstVectorRef &dq) override
  {
    c_a_drift.setZero();
    c_a_drift.head<3>() = -dq.head<3>().cross(dq.tail<3>());
  }
};

//! The corners of a square of side 2 \e half (m) in the plane z = 0 of the object frame.
inline std::vector<vpPoint> square(double half)
{
  return {vpPoint(-half, -half, 0.0), vpPoint(half, -half, 0.0), vpPoint(half, half, 0.0), vpPoint(-half, half, 0.0)};
}

/*!
  Visibility rows that cannot hold, set on \e constrained (a vpConstrainedJointMapping or a
  vpConstrainedVelocityCommand): a target point 40 px from the left border of a 640 x 480 image (600 px focal length,
  margin 20 px), 1 m ahead, and an acceleration limit of 0.5 m/s²; a camera moving at 1 m/s along x, the point coming
  towards the border at 600 px/s, cannot stop in time.
*/
template <class Constrained> void setUnstoppableApproach(Constrained &constrained)
{
  constrained.setAccelerationLimits(Eigen::VectorXd::Constant(6, 0.5));
  constrained.setVisibility(vpCameraParameters(600.0, 600.0, 320.0, 240.0), 640, 480, 20.0);
  constrained.setObjectPoints({vpPoint(0.0, 0.0, 0.0)});
  constrained.setObjectPose(vpHomogeneousMatrix(-280.0 / 600.0, 0.0, 1.0, 0.0, 0.0, 0.0)); // u = 40 px
}

//! A vector of \e n values drawn uniformly in [\e lo, \e hi) from \e rng.
inline Eigen::VectorXd randomVector(std::mt19937 &rng, int n, double lo, double hi)
{
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i)
    x(i) = u(rng);
  return x;
}
} // namespace sovs_test

#endif
