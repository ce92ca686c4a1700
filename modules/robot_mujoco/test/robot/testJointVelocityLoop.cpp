// SPDX-License-Identifier: GPL-3.0-or-later
// vpJointVelocityLoop over the Gen3's vpMujocoArmModel: the first-order response it commands, the damped
// minimum-norm camera command, the speed and torque scales, and its bad inputs.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/LU>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/sovs/vpJointVelocityLoop.h>

#include "../../../sovs/test/sovsTestSupport.h"

namespace
{
const vpArmDescription gen3 = vpArmDescription::gen3();

struct State {
  Eigen::VectorXd q, dq, dq_des;
};

// A state inside the joint ranges (0.1 rad from the stops) with speeds up to 0.5 rad/s, and a command up to 1 rad/s.
State drawState(const vpMujocoArmModel &model, std::mt19937 &rng)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Index n = model.nq();
  State s;
  s.q.resize(n);
  s.dq.resize(n);
  s.dq_des.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = model.getJointLowerLimits()(i), hi = model.getJointUpperLimits()(i);
    s.q(i) = std::isfinite(lo) ? 0.5 * (hi + lo) + (0.5 * (hi - lo) - 0.1) * unit(rng) : M_PI * unit(rng);
    s.dq(i) = 0.5 * unit(rng);
    s.dq_des(i) = unit(rng);
  }
  return s;
}

// The joint acceleration that a torque gives on a plant equal to the model at its last update.
Eigen::VectorXd acceleration(const vpMujocoArmModel &model, const Eigen::VectorXd &tau)
{
  return model.get_M().lu().solve(tau - model.get_h() - model.get_friction());
}

// The Gen3's model and a loop over it with the defaults.
class JointVelocityLoop : public ::testing::Test
{
protected:
  vpMujocoArmModel model{gen3};
  vpJointVelocityLoop loop{model};
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
};
} // namespace

TEST_F(JointVelocityLoop, CommandsAFirstOrderResponse)
{
  loop.setGain(40.0);
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    const State s = drawState(model, rng);
    loop.setJointVelocity(s.dq_des);
    loop.computeTorque(s.q, s.dq, tau);
    EXPECT_EQ(loop.getVelocityScale(), 1.0);
    EXPECT_EQ(loop.getTorqueScale(), 1.0);
    const Eigen::VectorXd ddq = acceleration(model, tau), expected = 40.0 * (s.dq_des - s.dq);
    EXPECT_LT((ddq - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff())) << "state " << k;
    // The model was updated at the state given.
    EXPECT_LT(
        (model.get_fMc().getTranslationVector() - model.computeCameraPose(s.q).getTranslationVector()).frobeniusNorm(),
        1e-12);
  }
}

TEST_F(JointVelocityLoop, CameraCommandIsTheMinimumNormJointVelocity)
{
  loop.setCameraVelocityDamping(0.0);
  std::mt19937 rng(12);
  for (int k = 0; k < 20; ++k) {
    const State s = drawState(model, rng);
    vpArmModel::Vector6 v_c;
    for (int i = 0; i < 6; ++i)
      v_c(i) = 0.1 * s.dq_des(i);
    loop.setCameraVelocity(v_c);
    EXPECT_EQ(loop.getCommand(), vpJointVelocityLoop::CAMERA_VELOCITY);
    loop.computeTorque(s.q, s.dq, tau);
    const Eigen::MatrixXd J = model.get_cJc();
    // Without damping the reference is J^+ v: it gives the twist and has no part in the null space of J.
    const Eigen::VectorXd dq_pinv = J.completeOrthogonalDecomposition().pseudoInverse() * v_c;
    EXPECT_LT((loop.getReferenceVelocity() - dq_pinv).cwiseAbs().maxCoeff(), 1e-8) << "state " << k;
    EXPECT_LT((J * loop.getReferenceVelocity() - v_c).cwiseAbs().maxCoeff(), 1e-9) << "state " << k;
  }
  // Damping shortens the joint velocity (the damped least-squares solution is never longer than J^+ v).
  const State s = drawState(model, rng);
  vpArmModel::Vector6 v_c;
  v_c << 0.05, -0.02, 0.1, 0.2, -0.1, 0.3;
  loop.setCameraVelocity(v_c);
  loop.computeTorque(s.q, s.dq, tau);
  const double undamped = loop.getReferenceVelocity().norm();
  loop.setCameraVelocityDamping(0.5);
  loop.computeTorque(s.q, s.dq, tau);
  EXPECT_LT(loop.getReferenceVelocity().norm(), undamped);
}

TEST_F(JointVelocityLoop, SpeedLimitScalesTheCommandUniformly)
{
  const Eigen::VectorXd dq_max = Eigen::VectorXd::Constant(7, 0.3);
  loop.setVelocityLimits(dq_max);
  std::mt19937 rng(13);
  const State s = drawState(model, rng);
  const Eigen::VectorXd command = 3.0 * s.dq_des; // up to 3 rad/s, ten times the limit
  loop.setJointVelocity(command);
  loop.computeTorque(s.q, s.dq, tau);
  const double ratio = command.cwiseAbs().maxCoeff() / 0.3;
  ASSERT_GT(ratio, 1.0);
  EXPECT_NEAR(loop.getVelocityScale(), 1.0 / ratio, 1e-15);
  EXPECT_LT((loop.getReferenceVelocity() - command / ratio).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(loop.getReferenceVelocity().cwiseAbs().maxCoeff(), 0.3, 1e-15);
  EXPECT_EQ((loop.getDesiredVelocity() - command).cwiseAbs().maxCoeff(), 0.0);
}

TEST_F(JointVelocityLoop, TorqueLimitScalesTheAccelerationWithinEveryLimit)
{
  std::mt19937 rng(14);
  const State s = drawState(model, rng);
  // Limits a little above what gravity and friction need, so that a fast command saturates.
  model.update(s.q, s.dq);
  const Eigen::VectorXd tau_0 = model.get_h() + model.get_friction();
  const Eigen::VectorXd tau_max = tau_0.cwiseAbs() + Eigen::VectorXd::Constant(7, 2.0);
  loop.setTorqueLimits(tau_max);
  loop.setJointVelocity(10.0 * s.dq_des);
  loop.computeTorque(s.q, s.dq, tau);
  const double alpha = loop.getTorqueScale();
  ASSERT_GT(alpha, 0.0);
  ASSERT_LT(alpha, 1.0);
  int on_limit = 0;
  for (int i = 0; i < 7; ++i) {
    EXPECT_LE(std::abs(tau(i)), tau_max(i) * (1.0 + 1e-12)) << "joint " << i;
    on_limit += std::abs(std::abs(tau(i)) - tau_max(i)) < 1e-9 * tau_max(i) ? 1 : 0;
  }
  EXPECT_GE(on_limit, 1); // the largest alpha puts one joint on its limit
  // Every joint still accelerates towards its command: the whole acceleration is scaled, its direction kept.
  const Eigen::VectorXd ddq = acceleration(model, tau), full = loop.getGain() * (10.0 * s.dq_des - s.dq);
  EXPECT_LT((ddq - alpha * full).cwiseAbs().maxCoeff(), 1e-9 * full.cwiseAbs().maxCoeff());
}

TEST_F(JointVelocityLoop, BadInputsThrowAndChangeNothing)
{
  vpJointVelocityLoop twin(model);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setGain(0.0); }, vpException::badValue,
                                                 {"vpJointVelocityLoop::setGain", "kv = 0"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setGain(nan); }, vpException::badValue, {"kv = nan"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setCameraVelocityDamping(-1.0); }, vpException::badValue,
                                                 {"setCameraVelocityDamping", "lambda = -1"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setVelocityLimits(Eigen::VectorXd::Ones(6)); },
                                                 vpException::dimensionError,
                                                 {"setVelocityLimits", "size 6", "7 joints"}));
  Eigen::VectorXd limits = Eigen::VectorXd::Ones(7);
  limits(3) = 0.0;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setVelocityLimits(limits); }, vpException::badValue,
                                                 {"dq_max[3] = 0", "> 0"}));
  limits(3) = nan;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setTorqueLimits(limits); }, vpException::badValue,
                                                 {"setTorqueLimits", "tau_max[3] = nan"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setJointVelocity(Eigen::VectorXd::Ones(8)); },
                                                 vpException::dimensionError, {"setJointVelocity", "size 8"}));
  Eigen::VectorXd dq_des = Eigen::VectorXd::Ones(7);
  dq_des(5) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setJointVelocity(dq_des); }, vpException::badValue,
                                                 {"dq_des[5] = inf"}));
  vpArmModel::Vector6 v_c = vpArmModel::Vector6::Zero();
  v_c(2) = nan;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { loop.setCameraVelocity(v_c); }, vpException::badValue,
                                                 {"setCameraVelocity", "v_c[2] = nan"}));
  Eigen::VectorXd tau_short(6);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] { loop.computeTorque(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7), tau_short); },
      vpException::dimensionError, {"computeTorque", "tau has size 6"}));
  // The model's own check of the state passes through.
  Eigen::VectorXd tau_twin(7);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] { loop.computeTorque(Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(7), tau); }, vpException::dimensionError,
      {"size 5"}));

  // Nothing changed: the loop gives what an untouched one gives.
  EXPECT_EQ(loop.getGain(), twin.getGain());
  EXPECT_EQ(loop.getCommand(), vpJointVelocityLoop::JOINT_VELOCITY);
  std::mt19937 rng(15);
  const State s = drawState(model, rng);
  loop.computeTorque(s.q, s.dq, tau);
  twin.computeTorque(s.q, s.dq, tau_twin);
  EXPECT_EQ((tau - tau_twin).cwiseAbs().maxCoeff(), 0.0);
}
