// SPDX-License-Identifier: GPL-3.0-or-later
// SO-PBVS (20) through the joint mapping (23) and computed torque (24), on every arm of the data folder: with the
// ideal model (controller model = plant file), no noise and every rate at 1 kHz, the task error must follow the
// closed-form solution of the PD dynamics (19) within 2 % of |e(0)|, and settle (|e| below 2 % of |e(0)| for good)
// within 15 % of the closed form's settling time: the law is no arm's own.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../../../sovs/test/sovsTestSupport.h"
#include "armsTestSupport.h"

namespace
{
const double kp = 11.56, kd = 6.8; // the paper's gains (1/s², 1/s), critically damped: kd² = 4 kp
const double rate = 1000.;         // Hz: the servo, the torque loop and the physics step
const double duration = 6.;        // s
const double settled = 0.02;       // the study's convergence threshold, a fraction of |e(0)|

// |e(t)| / |e(0)| = (1 + lambda t) exp(-lambda t), lambda = kd / 2: (19) at critical damping from rest.
double closedForm(double t)
{
  const double lambda = kd / 2.;
  return (1. + lambda * t) * std::exp(-lambda * t);
}

// The time after which the closed form stays below `settled`, by bisection on its decreasing branch.
double closedFormSettlingTime()
{
  double lo = 0., hi = duration;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (closedForm(mid) > settled ? lo : hi) = mid;
  }
  return hi;
}

using EveryArm = arms_test::ArmTest;
INSTANTIATE_TEST_SUITE_P(Arms, EveryArm, arms_test::everyArm(), arms_test::armName);
} // namespace

// Table I's scene where the arm reaches both its camera poses (the Gen3, in whose base frame the paper gives them);
// otherwise Table I's motion (the camera's displacement from its start to the goal) from the camera pose of the
// arm's home posture, so that the same relative motion is asked of every arm. The plant runs at the arm's hard speed
// limits where the file has them, its nominal ones otherwise. The 7-DoF arms hold their start posture in the null
// space of cJc.
TEST_P(EveryArm, FollowsTheClosedFormOfTheSecondOrderLawAt1kHz)
{
  const vpPaperScene table = vpPaperScene::tableI();
  vpSimulatorMujocoArm plant(arm);
  plant.setTimeStep(1. / rate);
  const vpColVector dq_max = arm.velocityLimits(arm.hard_speed_limits.size() > 0 ? "hard" : "nominal");
  plant.setVelocityLimits(dq_max);
  const unsigned int n = plant.nq();

  vpMujocoArmModel model(arm);
  vpHomogeneousMatrix bMcd;
  vpColVector q0;
  try {
    model.inverseKinematics(table.bMcd0, arm.home);
    q0 = model.inverseKinematics(table.bMc0, arm.home);
    bMcd = table.bMcd0;
  } catch (const vpException &) {
    q0 = arm.home;
    model.update(arm.home, vpColVector(n, 0.));
    bMcd = model.get_fMc() * table.bMc0.inverse() * table.bMcd0;
  }
  plant.setJointPositions(q0);

  vpComputedTorque ct(model);
  if (n > 6) {
    ct.setNullSpaceDamping(10.);
    ct.setRestPosture(q0, 25.);
  }
  sovs_test::PaperPbvsTask pbvs(kp, kd);
  vpServoSecondOrder &task = pbvs.task;

  Eigen::VectorXd q_j(n), dq_j(n), tau_j(n);
  vpColVector v(6), a(6, 0.), tau(n), e0;
  vpArmModel::Vector6 a_j;
  double deviation = 0., t_settled = 0., final_error = 0.;
  const unsigned int steps = static_cast<unsigned int>(std::lround(duration * rate));
  for (unsigned int k = 0; k <= steps; ++k) {
    const vpColVector qv = plant.getJointPositions(), dqv = plant.getJointVelocities();
    q_j = Eigen::Map<const Eigen::VectorXd>(qv.data, n);
    dq_j = Eigen::Map<const Eigen::VectorXd>(dqv.data, n);
    model.update(q_j, dq_j);
    // The ideal measurement: the camera pose and twist from the encoders through the exact model.
    const vpArmModel::Vector6 v_j = model.get_cJc() * dq_j;
    for (unsigned int i = 0; i < 6; ++i)
      v[i] = v_j[i];
    const vpHomogeneousMatrix cdMc = bMcd.inverse() * model.get_fMc();
    pbvs.buildFrom(cdMc);
    task.computeControlLaw(v, a);
    const vpColVector e = task.getError();
    if (k == 0)
      e0 = e;
    // The arm starts at rest, so e_dot(0) = 0 and each component follows e_i(0) times the closed form.
    for (unsigned int i = 0; i < 6; ++i)
      deviation = std::max(deviation, std::fabs(e[i] - e0[i] * closedForm(k / rate)));
    final_error = e.frobeniusNorm();
    if (final_error > settled * e0.frobeniusNorm())
      t_settled = (k + 1) / rate;
    if (k == steps)
      break;
    for (unsigned int i = 0; i < 6; ++i)
      a_j[i] = a[i];
    ct.computeFromUpdatedModel(q_j, dq_j, a_j, tau_j);
    Eigen::Map<Eigen::VectorXd>(tau.data, n) = tau_j;
    plant.setTorque(tau);
    plant.step();
  }
  deviation /= e0.frobeniusNorm();
  const double t_pd = closedFormSettlingTime();
  const vpSimulatorMujocoArm::vpLimitStatus &limits = plant.getLimitStatus();
  std::cout << GetParam() << ": max |e - e_PD| = " << 100. * deviation << " % of |e(0)| = " << e0.frobeniusNorm()
            << ", settled at " << t_settled << " s (closed form " << t_pd << " s), |e(end)| = " << final_error
            << ", peak speed " << limits.peak_velocity_ratio.maxCoeff() << " of the limit, peak torque "
            << limits.peak_torque_ratio.maxCoeff() << " of the limit" << std::endl;
  EXPECT_LT(deviation, 0.02);
  EXPECT_NEAR(t_settled, t_pd, 0.15 * t_pd);
  EXPECT_LT(final_error, 1e-4);
  EXPECT_EQ(limits.torque_clamp_steps, 0u);
  EXPECT_EQ(limits.velocity_clamp_steps, 0u);
  EXPECT_EQ(limits.joint_limit_steps, 0u);
}
