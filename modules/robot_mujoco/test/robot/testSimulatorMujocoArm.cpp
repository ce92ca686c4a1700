// SPDX-License-Identifier: GPL-3.0-or-later
/*
  vpSimulatorMujocoArm: limits enforced and reported, velocity modes, bad inputs.
*/
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpPoseVector.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpPaperScene.h>

#include "../../../sovs/test/sovsTestSupport.h"
#include "armsTestSupport.h"
#include "gen3TestSupport.h"

namespace
{
const std::string arm_file = vpArmDescription::gen3().model_file;
const char *camera_site = vpArmDescription::gen3CameraSite();

// Positions and velocities after each of `steps` physics steps, checked against the speed limit and the ranges:
// |q(t+h) - q(t)| <= h dq_max and q_min <= q <= q_max at every step. Returns the largest speed ratio seen.
double checkMotionBounds(vpSimulatorMujocoArm &robot, unsigned int steps, const char *what)
{
  const vpColVector dq_max = robot.getVelocityLimits();
  const Eigen::VectorXd q_min = robot.getModel().getJointLowerLimits(), q_max = robot.getModel().getJointUpperLimits();
  const double h = robot.getTimeStep();
  double worst = 0.0;
  vpColVector q_prev = robot.getJointPositions();
  for (unsigned int k = 0; k < steps; ++k) {
    robot.step();
    const vpColVector q = robot.getJointPositions(), dq = robot.getJointVelocities();
    for (unsigned int i = 0; i < robot.nq(); ++i) {
      const double moved = std::abs(q[i] - q_prev[i]);
      // One rounding of q + h dq (|q| < 10 rad) on top of the bound.
      EXPECT_LE(moved, h * dq_max[i] + 1e-14) << what << ": joint " << i + 1 << " at step " << k;
      EXPECT_LE(std::abs(dq[i]), dq_max[i] * (1.0 + 1e-12)) << what << ": joint " << i + 1 << " at step " << k;
      EXPECT_GE(q[i], q_min(i)) << what << ": joint " << i + 1 << " at step " << k;
      EXPECT_LE(q[i], q_max(i)) << what << ": joint " << i + 1 << " at step " << k;
      worst = std::max(worst, moved / (h * dq_max[i]));
    }
    if (::testing::Test::HasFailure()) {
      return worst;
    }
    q_prev = q;
  }
  return worst;
}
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
  const vpColVector tau = gen3_test::joints({{0, 150.0}, {6, -60.0}});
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

using EveryArm = arms_test::ArmPlantTest;
INSTANTIATE_TEST_SUITE_P(Arms, EveryArm, arms_test::everyArm(), arms_test::armName);

// From the home posture, its gravity torque plus half its torque limit pushes the last joint that has a range (the
// Gen3's joint 6, the UR5e's 6, the Panda's 7) towards its upper end, and the rest of the arm falls under gravity:
// no joint ever leaves its speed limit or range, the pushed joint runs at its speed limit and stops exactly at the
// range's end, and the plant reports both.
TEST_P(EveryArm, SpeedAndRangeAreEnforcedAndReported)
{
  vpSimulatorMujocoArm &robot = plant;
  const unsigned int n = robot.nq();
  unsigned int pushed = n;
  for (unsigned int i = n; i-- > 0 && pushed == n;)
    if (std::isfinite(model.getJointUpperLimits()(i)))
      pushed = i;
  ASSERT_LT(pushed, n);
  robot.setJointPositions(arm.home);
  const double q_end = model.getJointUpperLimits()(pushed), dq_max = robot.getVelocityLimits()[pushed];
  const double h = robot.getTimeStep();
  const unsigned int steps =
      static_cast<unsigned int>(std::ceil((q_end - arm.home[pushed]) / (dq_max * h))) + 500; // + 0.5 s
  double peak_speed = 0.0;
  for (unsigned int k = 0; k < steps; ++k) {
    const vpColVector q = robot.getJointPositions(), dq = robot.getJointVelocities();
    model.update(q, vpColVector(n, 0.0));
    vpColVector tau(n);
    for (unsigned int i = 0; i < n; ++i)
      tau[i] = i == pushed ? model.get_h()(i) + 0.5 * arm.torque_limits[pushed] : 0.0;
    robot.setTorque(tau);
    checkMotionBounds(robot, 1, GetParam().c_str());
    if (HasFailure())
      return;
    peak_speed = std::max(peak_speed, std::abs(robot.getJointVelocities()[pushed]));
  }
  EXPECT_NEAR(robot.getJointPositions()[pushed], q_end, 1e-9);
  EXPECT_NEAR(peak_speed, dq_max, 1e-12);
  const vpSimulatorMujocoArm::vpLimitStatus &status = robot.getLimitStatus();
  EXPECT_GT(status.velocity_clamp_steps, 0u);
  EXPECT_GT(status.joint_limit_steps, 0u);
  EXPECT_GT(status.max_velocity_excess(pushed), 0.0);
  std::cout << GetParam() << ": joint " << pushed + 1 << " pushed to its end " << q_end << " rad at " << peak_speed
            << " rad/s; " << status.velocity_clamp_steps << " speed-clamped and " << status.joint_limit_steps
            << " range-stopped steps" << std::endl;
}

// 50 N·m on the light wrist joint 7 for 0.1 s would spin it at tens of rad/s: the speed limit holds the motion
// itself (not only the reported velocity) to h dq_max per step, and the demanded speed shows in the peak ratio.
TEST(vpSimulatorMujocoArm, SpeedLimitActsOnTheMotion)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  robot.setJointPositions(vpColVector(7, 0.3));
  vpColVector tau(7, 0.0);
  tau[6] = 50.0;
  robot.setTorque(tau);
  const double q7 = robot.getJointPositions()[6];
  checkMotionBounds(robot, 100, "50 N·m on joint 7");
  const double dq7_max = robot.getVelocityLimits()[6];
  EXPECT_LE(robot.getJointPositions()[6] - q7, 0.1 * dq7_max + 1e-12);
  EXPECT_GT(robot.getJointPositions()[6] - q7, 0.9 * 0.1 * dq7_max);
  EXPECT_NEAR(robot.getJointVelocities()[6], dq7_max, 1e-12);
  const vpSimulatorMujocoArm::vpLimitStatus &status = robot.getLimitStatus();
  EXPECT_GT(status.velocity_clamp_steps, 90u);
  EXPECT_GT(status.peak_velocity_ratio(6), 1.0);
  EXPECT_GT(std::abs(robot.getLimitTorques()[6]), 0.0);
}

// A joint-velocity command the drives cannot reach at once (their torques saturate while they accelerate the arm):
// every joint still moves in its commanded direction, and settles on the command.
TEST(vpSimulatorMujocoArm, SaturatedVelocityLoopMovesEveryJointTowardsItsCommand)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  robot.setJointPositions(vpColVector(7, 0.3));
  robot.setVelocity(vpRobot::JOINT_STATE, vpColVector(7, 1.0));
  const vpColVector q0 = robot.getJointPositions();
  for (int k = 0; k < 500; ++k) {
    robot.step();
    const vpColVector dq = robot.getJointVelocities();
    for (unsigned int i = 0; i < 7; ++i) {
      ASSERT_GE(dq[i], 0.0) << "joint " << i + 1 << " at step " << k;
      ASSERT_LE(dq[i], 1.0 + 1e-9) << "joint " << i + 1 << " at step " << k;
    }
  }
  EXPECT_GT(robot.getLimitStatus().torque_clamp_steps, 0u);
  const vpColVector moved = robot.getJointPositions() - q0;
  for (unsigned int i = 0; i < 7; ++i) {
    EXPECT_NEAR(robot.getJointVelocities()[i], 1.0, 1e-3) << "joint " << i + 1;
    EXPECT_GT(moved[i], 0.3) << "joint " << i + 1;
    EXPECT_LE(robot.getLimitStatus().peak_torque_ratio(i), 1.0 + 1e-12) << "joint " << i + 1;
  }
}

// Random torque sequences (within and beyond the torque limits, each held 1 to 200 ms) from random postures, with
// both friction models: the motion never exceeds the speed limit nor leaves a range.
TEST(vpSimulatorMujocoArm, MotionStaysWithinSpeedAndRangeUnderRandomTorques)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> hold(1, 200);
  for (int trial = 0; trial < 6; ++trial) {
    vpSimulatorMujocoArm robot(arm_file, camera_site);
    if (trial % 2 == 1) {
      robot.setFrictionMode(vpSimulatorMujocoArm::FRICTION_MUJOCO);
    }
    const Eigen::VectorXd q_min = robot.getModel().getJointLowerLimits();
    const Eigen::VectorXd q_max = robot.getModel().getJointUpperLimits();
    vpColVector q0(7);
    for (unsigned int i = 0; i < 7; ++i) {
      q0[i] = std::isfinite(q_min(i)) ? 0.95 * unit(rng) * q_max(i) : M_PI * unit(rng);
    }
    robot.setJointPositions(q0);
    const vpColVector tau_max = robot.getTorqueLimits();
    double worst = 0.0;
    for (int segment = 0; segment < 15; ++segment) {
      vpColVector tau(7);
      for (unsigned int i = 0; i < 7; ++i) {
        tau[i] = 1.5 * tau_max[i] * unit(rng);
      }
      robot.setTorque(tau);
      std::ostringstream what;
      what << "trial " << trial << ", segment " << segment;
      worst = std::max(worst, checkMotionBounds(robot, static_cast<unsigned int>(hold(rng)), what.str().c_str()));
      if (HasFailure()) {
        return;
      }
    }
    // The sequences do drive joints onto their speed limit, so the bound is exercised.
    EXPECT_GT(worst, 0.999) << "trial " << trial;
    EXPECT_GT(robot.getLimitStatus().velocity_clamp_steps, 0u) << "trial " << trial;
  }
}

// A torque MuJoCo cannot integrate (limits raised to 1e12 N·m and 1e9 rad/s, 1e9 N·m on the wrist, which the inertia
// coupling passes to every joint) is an exception that names the time, the joint and the quantity; the simulation is
// not silently reset.
TEST(vpSimulatorMujocoArm, InstabilityIsAnException)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  robot.setJointPositions(gen3_test::homePosture());
  robot.setTorqueLimits(vpColVector(7, 1e12));
  robot.setVelocityLimits(vpColVector(7, 1e9));
  vpColVector tau(7, 0.0);
  tau[6] = 1e9;
  robot.setTorque(tau);
  try {
    robot.step(1000);
    FAIL() << "an unstable simulation must throw";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::fatalError);
    const std::string msg = e.getMessage();
    EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint "), std::string::npos) << msg;
    EXPECT_NE(msg.find("acceleration"), std::string::npos) << msg;
  }
  EXPECT_GE(robot.getTime(), 0.0);
  EXPECT_LT(robot.getTime(), 0.002);
}

// A MuJoCo engine error (mju_error, which MuJoCo raises on internal failures such as a stack overflow) is a ViSP
// exception once a sovs arm exists, not MuJoCo's default "Press Enter to exit" followed by exit(1).
TEST(vpSimulatorMujocoArm, MujocoErrorIsAnException)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  try {
    mju_error("simulated engine failure");
    FAIL() << "mju_error must throw";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::fatalError);
    EXPECT_NE(std::string(e.getMessage()).find("MuJoCo engine error: simulated engine failure"), std::string::npos)
        << e.getMessage();
  }
  // The arm is still usable.
  robot.setJointPositions(gen3_test::homePosture());
  robot.step(10);
  EXPECT_NEAR(robot.getTime(), 0.01, 1e-12);
}

// The internal velocity loop tracks a joint velocity command (first order, time constant 1/kv = 10 ms).
TEST(vpSimulatorMujocoArm, JointVelocityMode)
{
  vpSimulatorMujocoArm robot(arm_file, camera_site);
  robot.setJointPositions(gen3_test::homePosture());
  vpColVector dq_des = gen3_test::joints({{0, 0.2}, {5, -0.3}});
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
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([&] { robot.setTorque(tau); }, vpException::badValue, {"tau[2] = nan"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { robot.setTorque(vpColVector(6, 0.0)); },
                                                 vpException::dimensionError, {"size 6"}));
  EXPECT_THROW(robot.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(7, 0.0)), vpException);
  EXPECT_THROW(robot.setVelocity(vpRobot::MIXT_FRAME, vpColVector(6, 0.0)), vpException);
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

// Through a plain vpRobot reference, as ViSP code drives robots: with a sampling time each setVelocity() advances the
// simulation by that time; the positions, velocities and Jacobians agree with each other and with the plant's own
// getters.
TEST(vpSimulatorMujocoArm, IsAViSPRobot)
{
  vpSimulatorMujocoArm arm(arm_file, camera_site, "end_effector");
  arm.setCameraPose(vpPaperScene::tableII_bMc0(), gen3_test::homePosture());
  vpRobotSimulator &robot = arm;
  robot.setSamplingTime(0.05);
  EXPECT_EQ(robot.getRobotState(), vpRobot::STATE_STOP);

  // Joint state.
  vpColVector q;
  robot.getPosition(vpRobot::JOINT_STATE, q);
  EXPECT_EQ((q - arm.getJointPositions()).frobeniusNorm(), 0.0);

  // Camera frame: 20 calls of 50 ms move the camera by about 1 s of the commanded twist (first-order lag 10 ms).
  vpColVector v(6, 0.0);
  v[2] = 0.05;
  v[4] = 0.1;
  const vpHomogeneousMatrix fMc0 = arm.get_fMc();
  for (int k = 0; k < 20; ++k) {
    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  }
  EXPECT_EQ(robot.getRobotState(), vpRobot::STATE_VELOCITY_CONTROL);
  EXPECT_NEAR(arm.getTime(), 1.0, 1e-9);
  EXPECT_LT((arm.getVelocity(vpRobot::CAMERA_FRAME) - v).frobeniusNorm(), 1e-3);
  const vpColVector moved = vpExponentialMap::inverse(fMc0.inverse() * arm.get_fMc(), 1.0);
  EXPECT_LT((moved - v).frobeniusNorm(), 0.02 * v.frobeniusNorm());

  // The pose vector of REFERENCE_FRAME is the camera pose (translation, Rxyz).
  vpColVector p;
  robot.getPosition(vpRobot::REFERENCE_FRAME, p);
  const vpHomogeneousMatrix fMc(vpTranslationVector(p[0], p[1], p[2]),
                                vpRotationMatrix(vpRxyzVector(p[3], p[4], p[5])));
  EXPECT_LT((vpColVector(vpPoseVector(fMc.inverse() * arm.get_fMc()))).frobeniusNorm(), 1e-12);

  // The camera twist given in the base frame: the same motion as its camera-frame expression.
  const vpColVector v_f = vpVelocityTwistMatrix(vpTranslationVector(), arm.get_fMc().getRotationMatrix()) * v;
  robot.setVelocity(vpRobot::REFERENCE_FRAME, v_f);
  EXPECT_LT((arm.getVelocity(vpRobot::CAMERA_FRAME) - v).frobeniusNorm(), 2e-3);

  // Jacobians: eJe dq is the end-effector twist, cVe eJe dq the camera twist, fJe the same twist in the base frame.
  vpMatrix eJe, fJe;
  robot.get_eJe(eJe);
  robot.get_fJe(fJe);
  vpVelocityTwistMatrix cVe;
  arm.get_cVe(cVe);
  const vpColVector dq = arm.getJointVelocities();
  EXPECT_LT((cVe * (eJe * dq) - arm.getCameraVelocity()).frobeniusNorm(), 1e-12);
  EXPECT_LT((eJe * dq - arm.getVelocity(vpRobot::END_EFFECTOR_FRAME)).frobeniusNorm(), 1e-12);
  const vpRotationMatrix fRe = (arm.get_fMc() * arm.get_eMc().inverse()).getRotationMatrix();
  EXPECT_LT((fJe * dq - vpVelocityTwistMatrix(vpTranslationVector(), fRe) * (eJe * dq)).frobeniusNorm(), 1e-12);
  // The end-effector site of the Gen3 file is 6 cm from the camera, on the same body.
  EXPECT_NEAR(arm.get_eMc().getTranslationVector().frobeniusNorm(), 0.0564, 2e-3);

  // Displacement: joint motion since the last call, and the camera's, in its previous frame.
  vpColVector d;
  robot.getDisplacement(vpRobot::JOINT_STATE, d);
  robot.getDisplacement(vpRobot::CAMERA_FRAME, d);
  const vpHomogeneousMatrix before = arm.get_fMc();
  robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  robot.getDisplacement(vpRobot::CAMERA_FRAME, d);
  EXPECT_LT((vpColVector(vpPoseVector(before.inverse() * arm.get_fMc())) - d).frobeniusNorm(), 1e-12);

  // STATE_STOP brings the arm to rest.
  robot.setRobotState(vpRobot::STATE_STOP);
  arm.step(200);
  EXPECT_LT(arm.getJointVelocities().frobeniusNorm(), 1e-6);

  // setPosition(JOINT_STATE) and by camera pose.
  robot.setPosition(vpRobot::JOINT_STATE, gen3_test::homePosture());
  EXPECT_EQ((arm.getJointPositions() - gen3_test::homePosture()).frobeniusNorm(), 0.0);
  robot.setPosition(vpRobot::REFERENCE_FRAME, p);
  EXPECT_LT((vpColVector(vpPoseVector(fMc.inverse() * arm.get_fMc()))).frobeniusNorm(), 1e-6);

  EXPECT_THROW(robot.setVelocity(vpRobot::MIXT_FRAME, v), vpException);
  EXPECT_THROW(robot.setSamplingTime(-1.0), vpException);
  EXPECT_THROW(robot.setSamplingTime(1e-4), vpException);
  EXPECT_THROW(vpSimulatorMujocoArm(arm_file, camera_site, "no_such_site"), vpException);
}

// The Cartesian saturation of ViSP's robots: a twist beyond getMaxTranslationVelocity() is scaled down.
TEST(vpSimulatorMujocoArm, SaturatesCameraTwistsLikeViSPRobots)
{
  vpSimulatorMujocoArm arm(arm_file, camera_site);
  arm.setJointPositions(gen3_test::homePosture());
  arm.setMaxTranslationVelocity(0.02);
  vpColVector v(6, 0.0);
  v[0] = 0.05;
  arm.setVelocity(vpRobot::CAMERA_FRAME, v);
  arm.step(300);
  EXPECT_NEAR(arm.getCameraVelocity()[0], 0.02, 1e-4);
}

// The sampling time is a whole number of physics steps, in either call order: 0.0014 s at 1 ms (which advanced 1 ms),
// 0.004 s then a 9 ms step (which advanced nothing) and 4294967.296 s (whose step count overflowed an unsigned int
// and advanced 0 s) are refused, naming both values, and the sampling time in force is kept.
TEST(vpSimulatorMujocoArm, SamplingTimeIsAWholeNumberOfPhysicsSteps)
{
  vpSimulatorMujocoArm arm(arm_file, camera_site);
  arm.setJointPositions(gen3_test::homePosture());
  arm.setSamplingTime(0.004);
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([&] { arm.setSamplingTime(0.0014); }, vpException::badValue,
                                         {"vpSimulatorMujocoArm::setSamplingTime", "T = 0.0014 s", "dt = 0.001 s"}));
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([&] { arm.setSamplingTime(4294967.296); }, vpException::badValue,
                                         {"vpSimulatorMujocoArm::setSamplingTime", "T = 4.29497e+06 s", "1000000"}));
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([&] { arm.setSamplingTime(1e300); }, vpException::badValue, {"T = 1e+300 s"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setSamplingTime(1e-4); }, vpException::badValue,
                                                 {"T = 0.0001 s", "dt = 0.001 s"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setSamplingTime(std::nan("")); }, vpException::badValue,
                                                 {"T = nan"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setTimeStep(0.009); }, vpException::badValue,
                                                 {"vpSimulatorMujocoArm::setTimeStep", "T = 0.004 s", "dt = 0.009 s"}));
  EXPECT_EQ(arm.getTimeStep(), 0.001);
  EXPECT_EQ(arm.getSamplingTime(), 0.004);
  // What is kept still works: one call advances exactly 4 steps of 1 ms; a 2 ms step then gives 2 steps.
  const vpColVector dq(arm.nq(), 0.0);
  arm.setVelocity(vpRobot::JOINT_STATE, dq);
  EXPECT_NEAR(arm.getTime(), 0.004, 1e-15);
  arm.setTimeStep(0.002);
  arm.setVelocity(vpRobot::JOINT_STATE, dq);
  EXPECT_NEAR(arm.getTime(), 0.008, 1e-15);
  // A long sampling time that is a whole number of steps advances all of it (one call of 1000 steps).
  arm.setSamplingTime(2.0);
  arm.setVelocity(vpRobot::JOINT_STATE, dq);
  EXPECT_NEAR(arm.getTime(), 2.008, 1e-12);
  // Back to no stepping: a call only changes the command.
  arm.setSamplingTime(0.0);
  arm.setVelocity(vpRobot::JOINT_STATE, dq);
  EXPECT_NEAR(arm.getTime(), 2.008, 1e-12);
}

// The vpRobot state machine: position control and stop hold the arm instead of running the last velocity command;
// the torque state is entered by setTorque() only; unsupported states are refused with the state unchanged.
TEST(vpSimulatorMujocoArm, RobotStatesHoldOrAreRefused)
{
  for (vpRobot::vpRobotStateType hold : {vpRobot::STATE_POSITION_CONTROL, vpRobot::STATE_STOP}) {
    vpSimulatorMujocoArm arm(arm_file, camera_site);
    arm.setJointPositions(gen3_test::homePosture());
    vpColVector dq(arm.nq(), 0.0);
    dq[0] = 0.3;
    arm.setVelocity(vpRobot::JOINT_STATE, dq);
    arm.step(200);
    EXPECT_NEAR(arm.getJointVelocities()[0], 0.3, 1e-3);
    EXPECT_EQ(arm.setRobotState(hold), hold);
    arm.step(200);
    const vpColVector q_held = arm.getJointPositions();
    arm.step(1000);
    EXPECT_LT(arm.getJointVelocities().frobeniusNorm(), 1e-6) << "state " << hold;
    EXPECT_LT((arm.getJointPositions() - q_held).frobeniusNorm(), 1e-6) << "state " << hold;
    // setVelocity() enters velocity control again.
    arm.setVelocity(vpRobot::JOINT_STATE, dq);
    EXPECT_EQ(arm.getRobotState(), vpRobot::STATE_VELOCITY_CONTROL);
    arm.step(200);
    EXPECT_NEAR(arm.getJointVelocities()[0], 0.3, 1e-3);
  }

  vpSimulatorMujocoArm arm(arm_file, camera_site);
  arm.setJointPositions(gen3_test::homePosture());
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] { arm.setRobotState(vpRobot::STATE_FORCE_TORQUE_CONTROL); }, vpException::badValue,
      {"vpSimulatorMujocoArm::setRobotState", "STATE_FORCE_TORQUE_CONTROL", "setTorque"}));
  EXPECT_EQ(arm.getRobotState(), vpRobot::STATE_STOP);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setRobotState(vpRobot::STATE_ACCELERATION_CONTROL); },
                                                 vpException::badValue,
                                                 {"vpSimulatorMujocoArm::setRobotState", "state 3"}));
  int outOfRange = 42; // not a constant: the cast of a constant out of the enumeration is a warning
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([&] { arm.setRobotState(static_cast<vpRobot::vpRobotStateType>(outOfRange)); },
                                         vpException::badValue, {"state 42"}));
  EXPECT_EQ(arm.getRobotState(), vpRobot::STATE_STOP);
  arm.setTorque(vpColVector(arm.nq(), 0.0));
  EXPECT_EQ(arm.getRobotState(), vpRobot::STATE_FORCE_TORQUE_CONTROL);
  EXPECT_EQ(arm.setRobotState(vpRobot::STATE_FORCE_TORQUE_CONTROL), vpRobot::STATE_FORCE_TORQUE_CONTROL);
  EXPECT_EQ(arm.getControlMode(), vpSimulatorMujocoArm::TORQUE_CONTROL);
}

// The rest of the vpRobot surface: wrong sizes, unsupported frames and non-finite values are refused and change
// neither the command nor the state; a joint position outside its range is refused with the arm where it was.
TEST(vpSimulatorMujocoArm, RobotSurfaceRefusesBadInputs)
{
  vpSimulatorMujocoArm arm(arm_file, camera_site);
  arm.setJointPositions(gen3_test::homePosture());
  vpColVector dq(arm.nq(), 0.0);
  dq[1] = 0.2;
  arm.setVelocity(vpRobot::JOINT_STATE, dq);
  const vpSimulatorMujocoArm::vpControlMode mode = arm.getControlMode();
  vpColVector twist_nan(6, 0.0), joint_nan = dq;
  twist_nan[4] = std::nan("");
  joint_nan[3] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(5, 0.0)); },
                                                 vpException::dimensionError,
                                                 {"vpSimulatorMujocoArm::setVelocity", "5"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setVelocity(vpRobot::JOINT_STATE, vpColVector(6, 0.0)); },
                                                 vpException::dimensionError,
                                                 {"vpSimulatorMujocoArm::setVelocity", "6"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setVelocity(vpRobot::CAMERA_FRAME, twist_nan); },
                                                 vpException::badValue, {"vpSimulatorMujocoArm::setVelocity", "nan"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setVelocity(vpRobot::JOINT_STATE, joint_nan); },
                                                 vpException::badValue, {"vpSimulatorMujocoArm::setVelocity", "inf"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setVelocity(vpRobot::MIXT_FRAME, vpColVector(6, 0.0)); },
                                                 vpException::badValue,
                                                 {"vpSimulatorMujocoArm::setVelocity", "frame"}));
  EXPECT_EQ(arm.getControlMode(), mode);
  arm.step(300);
  EXPECT_NEAR(arm.getJointVelocities()[1], 0.2, 1e-3);

  vpColVector p;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.getPosition(vpRobot::MIXT_FRAME, p); },
                                                 vpException::badValue,
                                                 {"vpSimulatorMujocoArm::getPosition", "frame"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.getVelocity(vpRobot::MIXT_FRAME, p); },
                                                 vpException::badValue,
                                                 {"vpSimulatorMujocoArm::getVelocity", "frame"}));
  const vpColVector q_before = arm.getJointPositions();
  vpColVector q_out = gen3_test::homePosture();
  q_out[1] = 10.0;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setPosition(vpRobot::JOINT_STATE, q_out); },
                                                 vpException::badValue, {"q[1] = 10", "range"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setPosition(vpRobot::JOINT_STATE, vpColVector(3, 0.0)); },
                                                 vpException::dimensionError, {"3"}));
  vpColVector pose_nan(6, 0.0);
  pose_nan[0] = std::nan("");
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.setPosition(vpRobot::REFERENCE_FRAME, pose_nan); },
                                                 vpException::badValue, {"setPosition", "nan"}));
  EXPECT_EQ((arm.getJointPositions() - q_before).frobeniusNorm(), 0.0);
}
