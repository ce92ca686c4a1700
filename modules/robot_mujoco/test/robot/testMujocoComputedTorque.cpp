// SPDX-License-Identifier: GPL-3.0-or-later
/*
  vpComputedTorque on the Gen3 with the ideal model (controller model == plant): the torque it computes, applied
  to the plant's forward dynamics, must give back the commanded camera acceleration.
*/
#include <cmath>
#include <iostream>
#include <random>
#include <string>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>

#include "../../../sovs/test/sovsTestSupport.h"
#include "armsTestSupport.h"

namespace
{
const std::string arm_file = vpArmDescription::gen3().model_file;
const char *camera_site = vpArmDescription::gen3CameraSite();
const int n_states = 60;

void drawState(const vpMujocoArmModel &model, std::mt19937 &rng, Eigen::VectorXd &q, Eigen::VectorXd &dq)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Index n = model.nq();
  q.resize(n);
  dq.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = model.getJointLowerLimits()(i), hi = model.getJointUpperLimits()(i);
    q(i) = std::isfinite(lo) ? 0.5 * (hi + lo) + (0.5 * (hi - lo) - 0.1) * unit(rng) : M_PI * unit(rng);
    dq(i) = unit(rng);
  }
}

Eigen::Vector3d thetaU(const vpRotationMatrix &R)
{
  const vpThetaUVector tu(R);
  return Eigen::Vector3d(tu[0], tu[1], tu[2]);
}

// Classical camera acceleration (camera frame) along q(t) = q + dq t + ddq t^2 / 2, from central differences of the
// forward kinematics (see testMujocoArmModel: truncation and rounding errors ~1e-8 for t = 1e-4).
vpArmModel::Vector6 cameraAccelerationByFiniteDifferences(vpMujocoArmModel &model, const Eigen::VectorXd &q,
                                                          const Eigen::VectorXd &dq, const Eigen::VectorXd &ddq)
{
  const double t = 1e-4;
  auto pose = [&](double tau) { return model.computeCameraPose(q + tau * dq + 0.5 * tau * tau * ddq); };
  const vpHomogeneousMatrix M0 = pose(0.0), Mp = pose(t), Mm = pose(-t), Mpp = pose(2 * t), Mmm = pose(-2 * t);
  auto position = [](const vpHomogeneousMatrix &M) {
    return Eigen::Vector3d(M.getTranslationVector()[0], M.getTranslationVector()[1], M.getTranslationVector()[2]);
  };
  const Eigen::Vector3d p_dd = (position(Mp) - 2.0 * position(M0) + position(Mm)) / (t * t);
  const Eigen::Vector3d w_d = (thetaU(Mpp.getRotationMatrix() * M0.getRotationMatrix().t()) -
                               thetaU(M0.getRotationMatrix() * Mmm.getRotationMatrix().t())) /
                              (4.0 * t * t);
  const Eigen::Matrix3d fRc =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(M0.getRotationMatrix().data);
  vpArmModel::Vector6 a;
  a.head<3>() = fRc.transpose() * p_dd;
  a.tail<3>() = fRc.transpose() * w_d;
  return a;
}

using sovs::toVisp;
} // namespace

// The chain a -> ddq (23) -> tau (24) -> plant forward dynamics -> ddq' -> a' = cJc ddq' + drift is exact up to
// rounding when the model is the plant and cJc has full rank. The residual is bounded by cond(M) cond(cJc) eps times
// the accelerations (|a| ~ 1): 1e-8 m/s², rad/s² is well above it (measured ~1e-12) and far below any modelling
// error (a 1 % mass error gives ~1e-2).
using EveryArm = arms_test::ArmPlantTest;
INSTANTIATE_TEST_SUITE_P(Arms, EveryArm, arms_test::everyArm(), arms_test::armName);

TEST_P(EveryArm, IdealModelRealisesTheCommandedAcceleration)
{
  const unsigned int n = model.nq();
  plant.setTorqueLimits(vpColVector(n, 1e6));
  vpComputedTorque ct(model);
  ct.setDamping(0.0);
  const vpMujocoDataPtr d_owner(mj_makeData(plant.getMjModel()));
  mjData *d_inv = d_owner.get();

  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q, dq, tau;
  double worst_a = 0.0, worst_tau = 0.0, worst_fd = 0.0;
  int checked = 0;
  for (int k = 0; k < n_states; ++k) {
    drawState(model, rng, q, dq);
    vpArmModel::Vector6 a;
    for (int i = 0; i < 6; ++i) {
      a(i) = unit(rng);
    }
    ct.compute(q, dq, a, tau);
    // Near-singular draws are skipped: there the damped inverse rightly does not realise a.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(model.get_cJc());
    if (svd.singularValues()(5) < 1e-2) {
      continue;
    }
    ++checked;
    plant.setState(toVisp(q), toVisp(dq));
    plant.setTorque(toVisp(tau));
    plant.step();
    EXPECT_FALSE(plant.getLimitStatus().torque_active);
    const vpColVector ddq_plant = plant.getJointAccelerations();
    const Eigen::Map<const Eigen::VectorXd> ddq_p(ddq_plant.data, n);
    const vpArmModel::Vector6 a_plant = model.get_cJc() * ddq_p + model.get_c_a_drift();
    const double err_a = (a_plant - a).cwiseAbs().maxCoeff();
    worst_a = std::max(worst_a, err_a);
    EXPECT_LT(err_a, 1e-8) << "state " << k << "\na       = " << a.transpose() << "\na_plant = " << a_plant.transpose();
    EXPECT_LT((ddq_p - ct.getJointAcceleration()).cwiseAbs().maxCoeff(), 1e-8);
    // The same without the model's drift: the camera acceleration along the plant's motion by finite differences.
    // Their truncation error grows like t^2 |ddq|^2 (the fourth derivative of the pose along the quadratic joint
    // path): 1e-5 up to |ddq| = 10 rad/s², scaled by (|ddq| / 10)^2 beyond, as near a singularity of the Panda's
    // light wrist, where the draws ask up to ~80 rad/s² (6e-4), still far below a modelling error (~1e-2).
    const vpArmModel::Vector6 a_fd = cameraAccelerationByFiniteDifferences(model, q, dq, ddq_p);
    const double err_fd = (a_fd - a).cwiseAbs().maxCoeff();
    const double ddq_max = ddq_p.cwiseAbs().maxCoeff();
    worst_fd = std::max(worst_fd, err_fd);
    EXPECT_LT(err_fd, 1e-5 * std::max(1.0, ddq_max * ddq_max / 100.0))
        << "state " << k << ", |ddq| = " << ddq_max << "\na    = " << a.transpose() << "\na_fd = " << a_fd.transpose();

    // mj_inverse at the plant's acceleration gives back the torque, once the plant's explicit friction is added.
    const mjModel *m = plant.getMjModel();
    Eigen::VectorXd tau_inv(n);
    for (unsigned int i = 0; i < n; ++i) {
      const int j = model.getJointIds()[i];
      d_inv->qpos[m->jnt_qposadr[j]] = q(i);
      d_inv->qvel[m->jnt_dofadr[j]] = dq(i);
      d_inv->qacc[m->jnt_dofadr[j]] = ddq_p(i);
    }
    mj_inverse(m, d_inv);
    for (unsigned int i = 0; i < n; ++i)
      tau_inv(i) = d_inv->qfrc_inverse[m->jnt_dofadr[model.getJointIds()[i]]] + model.get_friction()(i);
    const double err_tau = (tau_inv - tau).cwiseAbs().maxCoeff();
    worst_tau = std::max(worst_tau, err_tau);
    EXPECT_LT(err_tau, 1e-8) << "state " << k;
  }
  EXPECT_GE(checked, 50);
  std::cout << GetParam() << " CT: worst |a_plant - a| = " << worst_a << " (model drift), " << worst_fd
            << " (finite differences); worst |tau - mj_inverse| = " << worst_tau << " N·m over " << checked << " states"
            << std::endl;
}

// The null-space term damps the self-motion without touching the camera: with a = drift-compensated zero, the
// camera acceleration stays zero whatever k_null, while the joint acceleration opposes the self-motion velocity.
TEST(vpComputedTorque, NullSpaceDampingDoesNotDisturbTheCamera)
{
  vpMujocoArmModel model(arm_file, camera_site);
  vpComputedTorque ct(model);
  std::mt19937 rng(5);
  Eigen::VectorXd q, dq, tau;
  drawState(model, rng, q, dq);
  model.update(q, dq);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(model.get_cJc(), Eigen::ComputeFullV);
  const Eigen::VectorXd null_dir = svd.matrixV().col(6);
  const vpArmModel::Vector6 a = vpArmModel::Vector6::Constant(0.3);
  ct.setNullSpaceDamping(0.0);
  ct.compute(q, null_dir, a, tau);
  const Eigen::VectorXd ddq_free = ct.getJointAcceleration();
  ct.setNullSpaceDamping(10.0);
  ct.compute(q, null_dir, a, tau);
  const Eigen::VectorXd ddq_damped = ct.getJointAcceleration();
  EXPECT_LT((model.get_cJc() * (ddq_damped - ddq_free)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(null_dir.dot(ddq_damped - ddq_free), -10.0, 1e-8);
}

TEST(vpComputedTorque, BadInputsThrow)
{
  vpMujocoArmModel model(arm_file, camera_site);
  vpComputedTorque ct(model);
  Eigen::VectorXd tau;
  vpArmModel::Vector6 a = vpArmModel::Vector6::Zero();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] { ct.compute(Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(7), a, tau); }, vpException::dimensionError,
      {"size 5"}));
  a(4) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] { ct.compute(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7), a, tau); }, vpException::badValue,
      {"a[4] = inf"}));
  EXPECT_THROW(ct.compute(vpColVector(7), vpColVector(7), vpColVector(5)), vpException);
  EXPECT_THROW(ct.setDamping(-1.0), vpException);
  EXPECT_THROW(ct.setNullSpaceDamping(std::nan("")), vpException);
  const vpColVector tau_v = ct.compute(vpColVector(7, 0.0), vpColVector(7, 0.0), vpColVector(6, 0.0));
  EXPECT_EQ(tau_v.size(), 7u);
}

// The controller's model can differ from the plant: with 10 % too much mass the realised camera acceleration is off
// by a visible amount (gravity alone is ~1 m/s² of error), the situation a mismatch study is about.
TEST(vpComputedTorque, PerturbedModelMissesTheCommandedAcceleration)
{
  vpMujocoArmModel model(arm_file, camera_site), exact(arm_file, camera_site);
  model.setMassScale(1.1);
  model.setFrictionScale(0.5);
  vpSimulatorMujocoArm plant(arm_file, camera_site);
  plant.setTorqueLimits(vpColVector(7, 1e6));
  vpComputedTorque ct(model);
  std::mt19937 rng(99);
  Eigen::VectorXd q, dq, tau;
  drawState(model, rng, q, dq);
  const vpArmModel::Vector6 a = vpArmModel::Vector6::Zero();
  ct.compute(q, dq, a, tau);
  plant.setState(toVisp(q), toVisp(dq));
  plant.setTorque(toVisp(tau));
  plant.step();
  const vpColVector ddq_plant = plant.getJointAccelerations();
  exact.update(q, dq);
  const vpArmModel::Vector6 a_plant =
      exact.get_cJc() * Eigen::Map<const Eigen::VectorXd>(ddq_plant.data, 7) + exact.get_c_a_drift();
  EXPECT_GT((a_plant - a).norm(), 0.1);
}

namespace
{
double logDetJJt(vpMujocoArmModel &model, const Eigen::VectorXd &q)
{
  vpArmModel::Matrix6X J(6, model.nq());
  model.computeCameraPose(q, &J);
  const Eigen::Matrix<double, 6, 6> A = J * J.transpose();
  return std::log(A.determinant());
}

// The Gen3's model and a computed-torque controller over it, with the state and torque of a test.
class ComputedTorqueOnGen3 : public ::testing::Test
{
protected:
  vpMujocoArmModel model{arm_file, camera_site};
  vpComputedTorque ct{model};
  Eigen::VectorXd q, dq, tau;
};
} // namespace

// The analytic manipulability gradient (Lie brackets of the camera-frame Jacobian columns) against five-point finite
// differences of log det(J J^T) at 60 random states. Some states lie near a singularity, where log det varies fast
// (gradients up to ~90 per rad): with h = 1e-4 the truncation (~h^4 |f^(5)|) and the rounding (~eps |f| / h) stay
// below 2e-8 relative to the state's largest gradient component (measured: 1.6e-8); the tolerance is 1e-7 of
// (1 + that component). A wrong bracket sign or index gives errors of the order of the gradient itself.
TEST_F(ComputedTorqueOnGen3, ManipulabilityGradientMatchesFiniteDifferences)
{
  ct.setManipulabilityGain(1.0);
  ct.setDamping(0.0);
  std::mt19937 rng(11);
  double worst = 0.0;
  for (int k = 0; k < n_states; ++k) {
    drawState(model, rng, q, dq);
    ct.compute(q, dq, vpArmModel::Vector6::Zero(), tau);
    const Eigen::VectorXd &g = ct.getManipulabilityGradient();
    const double tolerance = 1e-7 * (1.0 + g.cwiseAbs().maxCoeff());
    for (unsigned int i = 0; i < 7; ++i) {
      const double h = 1e-4;
      auto f = [&](double x) {
        Eigen::VectorXd qx = q;
        qx(i) += x;
        return logDetJJt(model, qx);
      };
      const double fd = (-f(2 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2 * h)) / (12.0 * h);
      worst = std::max(worst, std::abs(g(i) - fd) / (1.0 + g.cwiseAbs().maxCoeff()));
      ASSERT_NEAR(g(i), fd, tolerance) << "state " << k << ", joint " << i + 1;
    }
  }
  std::cout << "largest relative gradient error " << worst << std::endl;
}

// The null-space objectives move the self-motion only: the camera acceleration is the commanded one whatever the
// gains, and the manipulability term does increase log det(J J^T) along the joint acceleration it adds.
TEST_F(ComputedTorqueOnGen3, NullSpaceObjectivesKeepTheCameraAndClimbTheManipulability)
{
  ct.setDamping(0.0);
  ct.setNullSpaceDamping(0.0);
  std::mt19937 rng(5);
  drawState(model, rng, q, dq);
  vpArmModel::Vector6 a;
  a << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1;
  ct.compute(q, dq, a, tau);
  const Eigen::VectorXd ddq_plain = ct.getJointAcceleration();
  ct.setManipulabilityGain(2.0);
  ct.setJointCentring(model.getJointLowerLimits(), model.getJointUpperLimits(), 3.0);
  ct.compute(q, dq, a, tau);
  const Eigen::VectorXd delta = ct.getJointAcceleration() - ddq_plain;
  EXPECT_GT(delta.norm(), 1e-3);
  EXPECT_LT((model.get_cJc() * delta).norm(), 1e-9);
  ct.setJointCentring(model.getJointLowerLimits(), model.getJointUpperLimits(), 0.0);
  ct.compute(q, dq, a, tau);
  EXPECT_GT(ct.getManipulabilityGradient().dot(ct.getJointAcceleration() - ddq_plain), 0.0);
}

// Limits-aware mapping: a command that would drive the joints past their speed or torque limits within the next
// period is scaled along its own direction, just enough; a command far from the limits is left unchanged.
TEST(vpComputedTorque, LimitsAwareMappingScalesOnlyNearTheLimits)
{
  vpMujocoArmModel model(arm_file, camera_site);
  vpComputedTorque ct(model);
  const Eigen::VectorXd q =
      Eigen::Map<const Eigen::VectorXd>(model.getKeyframe(vpArmDescription::gen3().home_keyframe).data, 7);
  const Eigen::VectorXd dq = Eigen::VectorXd::Constant(7, 0.5);
  const Eigen::VectorXd dq_max = Eigen::VectorXd::Constant(7, 1.0), tau_max = Eigen::VectorXd::Constant(7, 40.0);
  const double dt = 1e-3;
  ct.setLimits(dq_max, tau_max, dt);
  Eigen::VectorXd tau, tau_free;
  vpArmModel::Vector6 a_small;
  a_small << 0.1, 0.0, -0.1, 0.0, 0.2, 0.0;
  ct.compute(q, dq, a_small, tau);
  EXPECT_EQ(ct.getLastScale(), 1.0);
  EXPECT_EQ(ct.getScaledSteps(), 0u);
  ct.clearLimits();
  ct.compute(q, dq, a_small, tau_free);
  EXPECT_LT((tau - tau_free).norm(), 1e-12);

  // 5000 times larger: unscaled it exceeds the limits.
  const vpArmModel::Vector6 a_big = 5000.0 * a_small;
  ct.compute(q, dq, a_big, tau_free);
  EXPECT_GT((tau_free.cwiseAbs().array() / tau_max.array()).maxCoeff(), 1.0);
  ct.setLimits(dq_max, tau_max, dt);
  ct.compute(q, dq, a_big, tau);
  const double s = ct.getLastScale();
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  EXPECT_EQ(ct.getScaledSteps(), 1u);
  const Eigen::VectorXd next_speed = dq + dt * ct.getJointAcceleration();
  EXPECT_LE((tau.cwiseAbs().array() / tau_max.array()).maxCoeff(), 1.0 + 1e-9);
  EXPECT_LE((next_speed.cwiseAbs().array() / dq_max.array()).maxCoeff(), 1.0 + 1e-9);
  // Just enough: one limit is active.
  EXPECT_GT(std::max((tau.cwiseAbs().array() / tau_max.array()).maxCoeff(),
                     (next_speed.cwiseAbs().array() / dq_max.array()).maxCoeff()),
            1.0 - 1e-9);
  // Along the command's direction: the realised camera acceleration is s a_big.
  const vpArmModel::Vector6 a_real = model.get_cJc() * ct.getJointAcceleration() + model.get_c_a_drift();
  EXPECT_LT((a_real - s * a_big).norm(), 1e-8 * a_big.norm());

  EXPECT_THROW(ct.setLimits(Eigen::VectorXd::Constant(7, 0.0), tau_max, dt), vpException);
  EXPECT_THROW(ct.setLimits(dq_max, tau_max, -1.0), vpException);
  EXPECT_THROW(ct.setLimits(Eigen::VectorXd::Constant(6, 1.0), tau_max, dt), vpException);
}

// What the model returns is checked before use: a wrong size is a dimension error naming the sizes, a non-finite
// value a fatal error naming the quantity; a state that overflows the torque is a fatal error, not an infinite torque.
TEST(vpComputedTorque, WrongModelOutputsThrow)
{
  sovs_test::StoredArm arm(7); // its outputs are what the test sets
  vpComputedTorque ct(arm);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(7);
  Eigen::VectorXd tau;
  ct.compute(z, z, vpArmModel::Vector6::Zero(), tau);
  arm.M = Eigen::MatrixXd::Identity(5, 5);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { ct.compute(z, z, vpArmModel::Vector6::Zero(), tau); },
                                                 vpException::dimensionError, {"M 5 x 5"}));
  arm.M = Eigen::MatrixXd::Identity(7, 7);
  arm.M(2, 3) = std::nan("");
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { ct.compute(z, z, vpArmModel::Vector6::Zero(), tau); },
                                                 vpException::fatalError, {"model M(2, 3) = nan"}));
  arm.M = Eigen::MatrixXd::Identity(7, 7);
  arm.h(1) = 1e308;
  arm.friction(1) = 1e308;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { ct.compute(z, z, vpArmModel::Vector6::Zero(), tau); },
                                                 vpException::fatalError, {"tau[1] = inf"}));
}

// The Gen3 model at dq = 1e200 rad/s: the Coriolis terms overflow; the call throws instead of returning inf.
TEST(vpComputedTorque, HugeJointVelocityThrows)
{
  vpMujocoArmModel model(arm_file, camera_site);
  vpComputedTorque ct(model);
  Eigen::VectorXd tau;
  EXPECT_THROW(
      ct.compute(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Constant(7, 1e200), vpArmModel::Vector6::Zero(), tau),
      vpException);
}

// A finite acceleration so large (1e308) that the torque overflows is refused (fatalError naming tau), and leaves the
// caller's torque and every getter as they were: the next call then gives exactly what an untouched twin gives. Both
// the plain and the limits-aware mappings, whose scaled-step counter must not count the refused call.
TEST(vpComputedTorque, OverflowingTorqueLeavesTheControllerUnchanged)
{
  std::mt19937 rng(90);
  for (bool limits : {false, true}) {
    vpMujocoArmModel model_A(arm_file, camera_site), model_B(arm_file, camera_site);
    vpComputedTorque A(model_A), B(model_B);
    A.setManipulabilityGain(0.1);
    B.setManipulabilityGain(0.1);
    if (limits) {
      const Eigen::VectorXd dq_max = Eigen::VectorXd::Constant(7, 1.0), tau_max = Eigen::VectorXd::Constant(7, 50.0);
      A.setLimits(dq_max, tau_max, 1e-3);
      B.setLimits(dq_max, tau_max, 1e-3);
    }
    Eigen::VectorXd q, dq, tau_A, tau_B;
    drawState(model_A, rng, q, dq);
    vpArmModel::Vector6 a;
    a << 0.3, -0.2, 0.1, 0.5, -0.4, 0.2;
    A.compute(q, dq, a, tau_A);
    B.compute(q, dq, a, tau_B);
    const Eigen::VectorXd tau_before = tau_A;
    const unsigned long scaled_before = A.getScaledSteps();
    const vpArmModel::Vector6 a_huge = vpArmModel::Vector6::Constant(1e308);
    EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { A.compute(q, dq, a_huge, tau_A); }, vpException::fatalError,
                                                   {"tau", "not finite"}))
        << "limits " << limits;
    EXPECT_EQ((tau_A - tau_before).norm(), 0.0);
    EXPECT_EQ((A.getJointAcceleration() - B.getJointAcceleration()).norm(), 0.0);
    EXPECT_EQ((A.getCameraVelocity() - B.getCameraVelocity()).norm(), 0.0);
    EXPECT_EQ((A.getManipulabilityGradient() - B.getManipulabilityGradient()).norm(), 0.0);
    EXPECT_EQ(A.getSmallestSingularValue(), B.getSmallestSingularValue());
    EXPECT_EQ(A.getLastScale(), B.getLastScale());
    EXPECT_EQ(A.getScaledSteps(), scaled_before);
    Eigen::VectorXd q2, dq2;
    drawState(model_A, rng, q2, dq2);
    A.compute(q2, dq2, a, tau_A);
    B.compute(q2, dq2, a, tau_B);
    EXPECT_EQ((tau_A - tau_B).norm(), 0.0) << "limits " << limits;
    EXPECT_EQ((A.getJointAcceleration() - B.getJointAcceleration()).norm(), 0.0);
    EXPECT_EQ(A.getScaledSteps(), B.getScaledSteps());
  }
}
