/*
  vpSimulatorMujocoArm: limits enforced and reported, velocity modes, bad inputs.
*/
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

#include "gen3TestSupport.h"

namespace
{
const std::string arm_file = std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
const char *camera_site = "camera_color_optical";

} // namespace

TEST(vpSimulatorMujocoArm, DefaultsFromTheFile)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  EXPECT_EQ(robot.nq(), 7u);
  EXPECT_DOUBLE_EQ(robot.getTimeStep(), 1e-3);
  EXPECT_DOUBLE_EQ(robot.getTorqueLimits()[1], 105.0);
  EXPECT_DOUBLE_EQ(robot.getTorqueLimits()[5], 52.0);
  EXPECT_DOUBLE_EQ(robot.getVelocityLimits()[0], 1.3963);
}

// A torque beyond the limit is clamped to it, and the clamp shows in the flags, the counter and the excess.
TEST(vpSimulatorMujocoArm, TorqueAboveTheLimitIsClampedAndReported)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  robot.setJointPositions(gen3_test::homePosture());
  vpColVector tau(7, 0.0);
  tau[0] = 150.0;
  tau[6] = -60.0;
  robot.setTorque(tau);
  robot.step(3);
  const vpSimulatorMujocoArm::vpLimitStatus &status = robot.getLimitStatus();
  EXPECT_TRUE(status.torque_active);
  EXPECT_EQ(status.torque_clamp_steps, 3u);
  EXPECT_NEAR(status.max_torque_excess(0), 45.0, 1e-12);
  EXPECT_NEAR(status.max_torque_excess(6), 8.0, 1e-12);
  EXPECT_EQ(status.max_torque_excess(3), 0.0);
  EXPECT_DOUBLE_EQ(robot.getAppliedTorques()[0], 105.0);
  EXPECT_DOUBLE_EQ(robot.getAppliedTorques()[6], -52.0);

  robot.setTorque(vpColVector(7, 0.0));
  robot.step();
  EXPECT_FALSE(robot.getLimitStatus().torque_active);
  EXPECT_EQ(robot.getLimitStatus().torque_clamp_steps, 3u);
  robot.resetLimitStatus();
  EXPECT_EQ(robot.getLimitStatus().torque_clamp_steps, 0u);
}

// Free fall of the unpowered arm: joint speeds grow past their limits, the plant clamps and reports them; limited
// joints hit their range and are stopped there.
TEST(vpSimulatorMujocoArm, SpeedAndRangeAreEnforcedAndReported)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  vpColVector q0(7, 0.0);
  q0[1] = 0.5;
  robot.setJointPositions(q0);
  const vpColVector dq_max = robot.getVelocityLimits();
  for (int k = 0; k < 3000; ++k) {
    robot.step();
    const vpColVector dq = robot.getJointVelocities();
    for (unsigned int i = 0; i < 7; ++i) {
      ASSERT_LE(std::abs(dq[i]), dq_max[i] + 1e-12) << "joint " << i + 1 << " at step " << k;
    }
    const vpColVector q = robot.getJointPositions();
    ASSERT_LE(std::abs(q[1]), 2.24 + 1e-12);
    ASSERT_LE(std::abs(q[3]), 2.57 + 1e-12);
  }
  const vpSimulatorMujocoArm::vpLimitStatus &status = robot.getLimitStatus();
  EXPECT_GT(status.velocity_clamp_steps, 0u);
  EXPECT_GT(status.joint_limit_steps, 0u);
  EXPECT_GT(status.max_velocity_excess.maxCoeff(), 0.0);
}

// The internal velocity loop tracks a joint velocity command (first order, time constant 1/kv = 10 ms).
TEST(vpSimulatorMujocoArm, JointVelocityMode)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  robot.setJointPositions(gen3_test::homePosture());
  vpColVector dq_des(7, 0.0);
  dq_des[0] = 0.2;
  dq_des[5] = -0.3;
  robot.setVelocity(vpRobot::JOINT_STATE, dq_des);
  robot.step(200);
  EXPECT_EQ(robot.getControlMode(), vpSimulatorMujocoArm::JOINT_VELOCITY_CONTROL);
  EXPECT_LT((robot.getJointVelocities() - dq_des).frobeniusNorm(), 1e-3);
  // A command above the speed limit is scaled down and reported.
  dq_des[0] = 3.0;
  robot.setVelocity(vpRobot::JOINT_STATE, dq_des);
  robot.step(100);
  EXPECT_TRUE(robot.getLimitStatus().velocity_active);
  EXPECT_NEAR(robot.getJointVelocities()[0], robot.getVelocityLimits()[0], 1e-3);
}

// setVelocity(CAMERA_FRAME, v) moves the camera with twist v, expressed in the camera frame. The joint velocity
// that realises v changes along the path with cJc, and the first-order loop lags it by about |d(dq_d)/dt| / kv:
// a residual of order 1e-4 for |v| = 0.11; 1e-3 (1 %) still catches a wrong frame or order, which gives ~|v|.
TEST(vpSimulatorMujocoArm, CameraVelocityMode)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  robot.setJointPositions(gen3_test::homePosture());
  vpColVector v(6, 0.0);
  v[0] = 0.02;
  v[2] = 0.05;
  v[4] = 0.1;
  robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  robot.step(300);
  EXPECT_LT((robot.getCameraVelocity() - v).frobeniusNorm(), 1e-3);
  EXPECT_EQ(robot.getLimitStatus().torque_clamp_steps, 0u);
}

// IK places the camera; a zero camera velocity command then holds it (gravity compensated by the velocity loop).
TEST(vpSimulatorMujocoArm, CameraPoseByInverseKinematics)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  const vpHomogeneousMatrix fMc(vpTranslationVector(0.4, 0.1, 0.4), vpRotationMatrix(M_PI, 0.0, 0.0));
  robot.setCameraPose(fMc, gen3_test::homePosture());
  const vpHomogeneousMatrix cMcd = robot.get_fMc().inverse() * fMc;
  EXPECT_LT(cMcd.getTranslationVector().frobeniusNorm(), 1e-6);
  robot.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(6, 0.0));
  robot.step(1000);
  const vpHomogeneousMatrix cMc_hold = robot.get_fMc().inverse() * fMc;
  EXPECT_LT(cMc_hold.getTranslationVector().frobeniusNorm(), 1e-4);
}

TEST(vpSimulatorMujocoArm, BadInputsThrow)
{
  EXPECT_THROW(vpSimulatorMujocoArm("/nonexistent/arm.xml", camera_site), vpException);
  EXPECT_THROW(vpSimulatorMujocoArm(arm_file, "no_such_site"), vpException);
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  vpColVector tau(7, 0.0);
  tau[2] = std::numeric_limits<double>::quiet_NaN();
  try {
    robot.setTorque(tau);
    FAIL() << "NaN torque must throw";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::badValue);
    EXPECT_NE(std::string(e.getMessage()).find("tau[2] = nan"), std::string::npos) << e.getMessage();
  }
  try {
    robot.setTorque(vpColVector(6, 0.0));
    FAIL() << "a wrong size must throw";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::dimensionError);
    EXPECT_NE(std::string(e.getMessage()).find("size 6"), std::string::npos) << e.getMessage();
  }
  EXPECT_THROW(robot.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(7, 0.0)), vpException);
  EXPECT_THROW(robot.setVelocity(vpRobot::REFERENCE_FRAME, vpColVector(6, 0.0)), vpException);
  vpColVector v(6, 0.0);
  v[5] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(robot.setVelocity(vpRobot::CAMERA_FRAME, v), vpException);
  EXPECT_THROW(robot.setTimeStep(0.0), vpException);
  EXPECT_THROW(robot.setTimeStep(0.02), vpException); // kv dt = 2
  EXPECT_THROW(robot.setTorqueLimits(vpColVector(7, -1.0)), vpException);
  // The plant did not move and holds no NaN after the rejected commands.
  robot.step();
  for (unsigned int i = 0; i < 7; ++i) {
    EXPECT_TRUE(std::isfinite(robot.getJointPositions()[i]));
  }
}
