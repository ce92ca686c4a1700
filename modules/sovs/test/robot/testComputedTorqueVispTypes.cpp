// SPDX-License-Identifier: GPL-3.0-or-later
// The ViSP-typed front ends of vpArmModel and vpComputedTorque give exactly what the Eigen calls give, refuse wrong
// sizes and values with a coded message, and a refused setter leaves the mapping as it was. The arm is a small model
// with a full-rank camera Jacobian and state-dependent dynamics, so no simulator is needed.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpComputedTorque.h>

#include "../sovsTestSupport.h"

using sovs_test::throwsWith;

namespace
{
const unsigned int n = 7;

// A redundant arm (7 joints): a constant camera Jacobian of rank 6, the drift, the bias forces and the friction
// affine in the state, a diagonal inertia.
class AffineArm : public sovs_test::StoredArm
{
public:
  AffineArm() : StoredArm(n)
  {
    for (Eigen::Index i = 0; i < 6; ++i)
      for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(n); ++j)
        cJc(i, j) = (i == j ? 1.0 : 0.0) + 0.1 * static_cast<double>((i + 2 * j) % 5) - 0.2;
  }
  void update(const ConstVectorRef &q, const ConstVectorRef &dq) override
  {
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(n); ++i) {
      M(i, i) = 1.0 + 0.5 * static_cast<double>(i) + 0.1 * q(i) * q(i);
      h(i) = 9.81 * std::sin(q(i)) + 0.3 * dq(i) * dq(i);
      friction(i) = 0.05 * dq(i);
    }
    c_a_drift = 0.2 * cJc * dq;
  }
};

vpColVector joints(double offset, double step)
{
  vpColVector x(n);
  for (unsigned int i = 0; i < n; ++i)
    x[i] = offset + step * i;
  return x;
}

vpColVector acceleration()
{
  vpColVector a(6);
  for (unsigned int i = 0; i < 6; ++i)
    a[i] = 0.3 - 0.1 * i;
  return a;
}

void expectEqual(const vpColVector &visp, const Eigen::Ref<const Eigen::VectorXd> &eigen)
{
  ASSERT_EQ(static_cast<Eigen::Index>(visp.size()), eigen.size());
  for (unsigned int i = 0; i < visp.size(); ++i)
    EXPECT_EQ(visp[i], eigen(i)) << "entry " << i;
}
} // namespace

TEST(ComputedTorqueVispTypes, ArmModelGettersCopyTheEigenResults)
{
  AffineArm twin, model;
  vpArmModel &arm = model; // the ViSP overloads of the interface
  const vpColVector q = joints(0.1, 0.2), dq = joints(-0.3, 0.1);
  arm.update(q, dq);
  twin.update(sovs::asEigen(q), sovs::asEigen(dq));
  vpMatrix cJc, M;
  vpColVector drift, h, friction;
  arm.get_cJc(cJc);
  arm.get_M(M);
  arm.get_c_a_drift(drift);
  arm.get_h(h);
  arm.get_friction(friction);
  ASSERT_EQ(cJc.getRows(), 6u);
  ASSERT_EQ(cJc.getCols(), n);
  for (unsigned int i = 0; i < 6; ++i)
    for (unsigned int j = 0; j < n; ++j)
      EXPECT_EQ(cJc[i][j], twin.get_cJc()(i, j));
  ASSERT_EQ(M.getRows(), n);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = 0; j < n; ++j)
      EXPECT_EQ(M[i][j], twin.get_M()(i, j));
  expectEqual(drift, twin.get_c_a_drift());
  expectEqual(h, twin.get_h());
  expectEqual(friction, twin.get_friction());
  EXPECT_GT(drift.frobeniusNorm(), 0.);
}

TEST(ComputedTorqueVispTypes, FrontEndsGiveTheEigenResults)
{
  AffineArm arm_v, arm_e;
  vpComputedTorque visp(arm_v), eigen(arm_e);
  const vpColVector q = joints(0.1, 0.2), dq = joints(-0.3, 0.1), a = acceleration();
  const vpColVector q_min = joints(-2., 0.), q_max = joints(2., 0.), dq_max = joints(1., 0.), tau_max = joints(50., 0.);
  visp.setRestPosture(q, 2.);
  eigen.setRestPosture(sovs::asEigen(q), 2.);
  visp.setJointCentring(q_min, q_max, 1.);
  eigen.setJointCentring(sovs::asEigen(q_min), sovs::asEigen(q_max), 1.);
  visp.setManipulabilityGain(0.5);
  eigen.setManipulabilityGain(0.5);
  visp.setLimits(dq_max, tau_max, 1e-3);
  eigen.setLimits(sovs::asEigen(dq_max), sovs::asEigen(tau_max), 1e-3);

  const vpColVector tau_v = visp.compute(q, dq, a);
  Eigen::VectorXd tau_e;
  eigen.compute(sovs::asEigen(q), sovs::asEigen(dq), sovs::asEigen(a), tau_e);
  expectEqual(tau_v, tau_e);
  vpColVector ddq, v, grad;
  visp.getJointAcceleration(ddq);
  visp.getCameraVelocity(v);
  visp.getManipulabilityGradient(grad);
  expectEqual(ddq, eigen.getJointAcceleration());
  expectEqual(v, eigen.getCameraVelocity());
  expectEqual(grad, eigen.getManipulabilityGradient());
  EXPECT_GT(grad.frobeniusNorm(), 0.) << "the gradient term is exercised";

  // The model already updated at (q, dq): the same torque without a second update.
  const vpColVector tau_u = visp.computeFromUpdatedModel(q, dq, a);
  expectEqual(tau_u, tau_e);
}

TEST(ComputedTorqueVispTypes, WrongSizesAndValuesAreRefused)
{
  AffineArm arm;
  vpComputedTorque ct(arm);
  const vpColVector q = joints(0.1, 0.2), dq = joints(-0.3, 0.1), a = acceleration();
  const int dim = vpException::dimensionError, bad = vpException::badValue;
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.compute(vpColVector(5, 0.), dq, a); }, dim, {"q has size 5", "7"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { ct.computeFromUpdatedModel(q, vpColVector(8, 0.), a); }, dim, {"dq has size 8"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { ct.computeFromUpdatedModel(q, dq, vpColVector(4, 0.)); }, dim, {"a has size 4"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.setRestPosture(vpColVector(6, 0.), 1.); }, dim, {"q_rest has size 6"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { ct.setLimits(vpColVector(6, 1.), joints(1., 0.), 1e-3); }, dim, {"dq_max"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.setJointCentring(joints(-1., 0.), vpColVector(2, 1.), 1.); }, dim,
                                      {"q_max has size 2"}));

  vpColVector q_nan = q;
  q_nan[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.compute(q_nan, dq, a); }, bad, {"vpComputedTorque", "q[2] = nan"}));
  vpColVector a_inf = a;
  a_inf[5] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.computeFromUpdatedModel(q, dq, a_inf); }, bad, {"a[5] = inf"}));
  vpColVector rest_nan = q;
  rest_nan[6] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.setRestPosture(rest_nan, 1.); }, bad, {"q_rest[6] = nan"}));
}

// A range or a limit refused at the last joint must not leave the joints before it changed: the next torque equals
// that of a twin that never saw the call.
TEST(ComputedTorqueVispTypes, RefusedLimitsLeaveTheMappingAsItWas)
{
  AffineArm arm, arm_twin;
  vpComputedTorque ct(arm), twin(arm_twin);
  const vpColVector q = joints(0.1, 0.2), dq = joints(-0.3, 0.1), a = acceleration();
  for (vpComputedTorque *c : {&ct, &twin}) {
    c->setJointCentring(joints(-2., 0.), joints(2., 0.), 3.);
    c->setLimits(joints(1., 0.), joints(50., 0.), 1e-3);
  }

  vpColVector q_min = joints(-1., 0.), q_max = joints(1., 0.);
  q_min[n - 1] = 1.5; // empty range at joint 7
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.setJointCentring(q_min, q_max, 3.); }, vpException::badValue,
                                      {"vpComputedTorque::setJointCentring", "joint 7", "q_min = 1.5", "q_max = 1"}));
  vpColVector dq_max = joints(0.5, 0.), tau_max = joints(10., 0.);
  dq_max[1] = 0.;
  EXPECT_TRUE(throwsWith<vpException>([&] { ct.setLimits(dq_max, tau_max, 1e-3); }, vpException::badValue,
                                      {"vpComputedTorque::setLimits", "joint 2", "dq_max = 0"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { ct.setLimits(joints(0.5, 0.), tau_max, 0.); }, vpException::badValue, {"dt = 0"}));

  const vpColVector tau = ct.compute(q, dq, a), tau_twin = twin.compute(q, dq, a);
  expectEqual(tau, sovs::asEigen(tau_twin));
  EXPECT_EQ(ct.getLastScale(), twin.getLastScale());
}
