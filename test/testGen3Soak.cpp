// SPDX-License-Identifier: GPL-3.0-or-later
// A long run of SO-PBVS on the simulated Gen3 under computed torque, every rate at 1 kHz, with the paper's pose noise
// (0.5 cm, 0.5 deg) and a desired pose that jumps every 10 s among reachable poses near the Table I goal: no
// exception, every command and state finite, the quaternion feature of unit norm to 1e-12, every jump converged
// before the next, no limit reached, and the resident memory flat after the first minute.
// One hour of simulated time (SOVS_SOAK_SECONDS; shorter and without the memory check under the sanitizers, see
// test/CMakeLists.txt).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTime.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include <visp3/study/scenarios.h>

#include "gen3TestSetup.h"

namespace
{
using namespace gen3_test;

const sovs::study::Scene &scene = tableIScene();
const double rate = 1000.;                     // Hz: measurement, law, computed torque and physics
const double segment = 10.;                    // s between two jumps of the desired pose
const double sigma_t = 0.005;                  // m, position noise per axis (the paper's)
const double sigma_r = vpMath::rad(0.5);       // rad, orientation noise per axis (the paper's)
const unsigned long steps_per_segment = 10000; // segment * rate

// Resident set size in bytes, from /proc/self/statm (second field, in pages).
double residentBytes()
{
  std::ifstream statm("/proc/self/statm");
  unsigned long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// The desired poses, visited in turn: the Table I goal moved by up to 4 cm and turned by up to 8 deg.
std::vector<vpHomogeneousMatrix> desiredPoses()
{
  const double offsets[8][6] = {{0., 0., 0., 0., 0., 0.},           {0.04, 0., 0., 0., 8., 0.},
                                {0., -0.04, 0.02, 8., 0., 0.},      {-0.04, 0.02, -0.02, 0., -5., 8.},
                                {0.02, 0.04, 0., -8., 0., -5.},     {0., 0., 0.04, 5., 5., 5.},
                                {-0.02, -0.02, -0.04, 0., 8., -8.}, {0.04, 0.04, 0.02, -5., -8., 0.}};
  std::vector<vpHomogeneousMatrix> poses;
  for (const auto &d : offsets)
    poses.push_back(vpHomogeneousMatrix(d[0], d[1], d[2], 0., 0., 0.) * scene.bMcd0 *
                    vpPaperScene::pose(0., 0., 0., d[3], d[4], d[5]));
  return poses;
}

bool finite(const Eigen::VectorXd &x)
{
  return x.allFinite();
}
} // namespace

TEST(Gen3Soak, SecondOrderPbvsWithNoiseAndJumpsStaysHealthy)
{
  const std::vector<vpHomogeneousMatrix> goals = desiredPoses();
  const unsigned long segments = static_cast<unsigned long>(std::lround(SOVS_SOAK_SECONDS / segment));
  const unsigned long total = segments * steps_per_segment;

  vpSimulatorMujocoArm plant(gen3());
  setUpPlant(plant, 1. / rate);
  vpMujocoArmModel model(gen3());
  // Every goal must be reachable inside the joint ranges (inverseKinematics() throws otherwise).
  for (const vpHomogeneousMatrix &g : goals)
    model.inverseKinematics(g, ikGuess(plant.getModel()));
  const vpColVector q0 = plant.setCameraPose(goals[0], ikGuess(plant.getModel()));
  vpComputedTorque ct(model);
  holdRedundancy(ct, q0);

  PaperTask paper;
  const vpFeatureQuaternion &q = paper.q;

  std::mt19937 rng(1);
  Eigen::VectorXd q_j(7), dq_j(7), tau_j(7);
  vpArmModel::Vector6 a_j;
  vpColVector v(6), a(6), tau(7);
  double worst_norm_error = 0., worst_final_t = 0., worst_final_r = 0., rss_minute = 0., rss_max = 0.;
  const double start = vpTime::measureTimeMs();

  for (unsigned long k = 0; k < total; ++k) {
    const vpHomogeneousMatrix &bMcd = goals[(k / steps_per_segment) % goals.size()];
    const vpColVector qv = plant.getJointPositions(), dqv = plant.getJointVelocities();
    q_j = Eigen::Map<const Eigen::VectorXd>(qv.data, 7);
    dq_j = Eigen::Map<const Eigen::VectorXd>(dqv.data, 7);
    ASSERT_TRUE(finite(q_j) && finite(dq_j))
        << "non-finite joint state at t = " << static_cast<double>(k) / rate << " s";

    try {
      model.update(q_j, dq_j);
      const vpHomogeneousMatrix bMc = model.get_fMc();
      const vpArmModel::Vector6 v_j = model.get_cJc() * dq_j;
      for (unsigned int i = 0; i < 6; ++i)
        v[i] = v_j[i];
      const vpHomogeneousMatrix cdMc = bMcd.inverse() * vpPaperScene::noisyPose(bMc, sigma_t, sigma_r, rng);
      paper.buildFrom(cdMc);
      paper.task.computeControlLaw(v, a);
      for (unsigned int i = 0; i < 6; ++i)
        a_j[i] = a[i];
      ct.computeFromUpdatedModel(q_j, dq_j, a_j, tau_j);
    } catch (const vpException &e) {
      FAIL() << "exception at t = " << static_cast<double>(k) / rate << " s: " << e.getMessage();
    }
    ASSERT_TRUE(a_j.allFinite() && finite(tau_j))
        << "non-finite command at t = " << static_cast<double>(k) / rate << " s";
    const double norm2 =
        q.get_q0() * q.get_q0() + q.get_q1() * q.get_q1() + q.get_q2() * q.get_q2() + q.get_q3() * q.get_q3();
    worst_norm_error = std::max(worst_norm_error, std::fabs(std::sqrt(norm2) - 1.));

    // The true error just before the next jump: the previous one has been absorbed.
    if (k % steps_per_segment == steps_per_segment - 1) {
      const vpHomogeneousMatrix cdMc_true = bMcd.inverse() * plant.get_fMc();
      worst_final_t = std::max(worst_final_t, cdMc_true.getTranslationVector().frobeniusNorm());
      worst_final_r = std::max(worst_final_r, vpThetaUVector(cdMc_true.getRotationMatrix()).getTheta());
    }
    if (k % 60000 == 59999) {
      const double rss = residentBytes();
      if (k == 59999)
        rss_minute = rss;
      rss_max = std::max(rss_max, rss);
    }

    Eigen::Map<Eigen::VectorXd>(tau.data, 7) = tau_j;
    plant.setTorque(tau);
    plant.step();
  }
  const double rss_end = residentBytes();
  const vpSimulatorMujocoArm::vpLimitStatus &limits = plant.getLimitStatus();
  std::printf("soak: %.0f s simulated in %.1f s, %lu jumps; worst |q| - 1 = %.2e; worst error before a jump %.2f mm, "
              "%.3f deg; RSS %.2f MB at 1 min, %.2f MB at most, %.2f MB at the end; limits: %lu torque, %lu velocity, "
              "%lu joint-range steps\n",
              static_cast<double>(total) / rate, 1e-3 * (vpTime::measureTimeMs() - start), segments - 1, worst_norm_error,
              1e3 * worst_final_t, vpMath::deg(worst_final_r), rss_minute / 1e6, rss_max / 1e6, rss_end / 1e6,
              limits.torque_clamp_steps, limits.velocity_clamp_steps, limits.joint_limit_steps);

  EXPECT_LT(worst_norm_error, 1e-12);
  // Measured over the hour: 0.51 mm and 0.050 deg left by the noise 10 s after a jump, where a jump that was not
  // absorbed would leave at least 4 cm and 8 deg (the smallest jump); the bounds leave a factor of 6.
  EXPECT_LT(worst_final_t, 3e-3);
  EXPECT_LT(worst_final_r, vpMath::rad(0.3));
  EXPECT_EQ(limits.torque_clamp_steps, 0u);
  EXPECT_EQ(limits.velocity_clamp_steps, 0u);
  EXPECT_EQ(limits.joint_limit_steps, 0u);
  // The loop allocates a few vectors per step and frees them: a leak of one byte per step would add 3.6 MB per hour.
  if (SOVS_SOAK_CHECK_MEMORY && rss_minute > 0.) {
    EXPECT_LT(rss_end - rss_minute, 1e6) << "resident memory grew after the first minute";
  }
}
