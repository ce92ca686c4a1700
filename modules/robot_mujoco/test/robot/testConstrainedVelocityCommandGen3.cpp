// SPDX-License-Identifier: GPL-3.0-or-later
// vpConstrainedVelocityCommand over the Gen3's vpMujocoArmModel: the unconstrained command against Eigen's
// pseudo-inverse of the model's Jacobian; over random states, twists and marker poses every row on the command (speed,
// acceleration, range to 1e-9, and the visibility barrier recomputed from the model's forward kinematics by finite
// differences along the commanded motion); the relaxation when the marker cannot be stopped before the margin.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpPoint.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/sovs/vpConstrainedVelocityCommand.h>
#include <visp3/sovs/vpEigenViSP.h>

#include "gen3TestSupport.h"

namespace
{
const double inf = std::numeric_limits<double>::infinity();
const double dt = 0.05; // a 20 Hz velocity interface
const unsigned int width = 1280, height = 720;
const double margin = 20.0, k0 = 100.0, k1 = 20.0;
const vpCameraParameters cam(910.0, 910.0, 640.0, 360.0);
const double half_side = 0.0125; // a 25 mm marker

typedef Eigen::Matrix<double, 6, 1> Vector6;

std::vector<vpPoint> corners()
{
  return {vpPoint(-half_side, -half_side, 0.0), vpPoint(half_side, -half_side, 0.0), vpPoint(half_side, half_side, 0.0),
          vpPoint(-half_side, half_side, 0.0)};
}

// The four border distances less the margin (px) of each corner seen from the camera of the model at q.
std::vector<double> borderDistances(vpMujocoArmModel &model, const Eigen::VectorXd &q, const vpHomogeneousMatrix &fMo)
{
  model.update(q, Eigen::VectorXd::Zero(q.size()));
  const vpHomogeneousMatrix cMo = model.get_fMc().inverse() * fMo;
  std::vector<double> h;
  for (vpPoint p : corners()) {
    p.changeFrame(cMo);
    const double u = cam.get_u0() + cam.get_px() * p.get_X() / p.get_Z();
    const double v = cam.get_v0() + cam.get_py() * p.get_Y() / p.get_Z();
    for (double d : {u - margin, width - 1.0 - margin - u, v - margin, height - 1.0 - margin - v})
      h.push_back(d);
  }
  return h;
}

// The barrier values h_dd + k1 h_d + k0 h at t = 0 along q(t) = q + t dq + t^2 ddq / 2, by central differences.
std::vector<double> barriers(vpMujocoArmModel &model, const Eigen::VectorXd &q, const Eigen::VectorXd &dq,
                             const Eigen::VectorXd &ddq, const vpHomogeneousMatrix &fMo, std::vector<double> &h)
{
  const double eps = 2e-4;
  h = borderDistances(model, q, fMo);
  const std::vector<double> hp = borderDistances(model, q + eps * dq + 0.5 * eps * eps * ddq, fMo);
  const std::vector<double> hm = borderDistances(model, q - eps * dq + 0.5 * eps * eps * ddq, fMo);
  std::vector<double> b;
  for (size_t i = 0; i < h.size(); ++i)
    b.push_back((hp[i] - 2.0 * h[i] + hm[i]) / (eps * eps) + k1 * (hp[i] - hm[i]) / (2.0 * eps) + k0 * h[i]);
  return b;
}

class ConstrainedVelocityCommandGen3 : public ::testing::Test
{
protected:
  vpArmDescription arm = vpArmDescription::fromFile(gen3_test::modelFile());
  vpMujocoArmModel model{vpArmDescription::gen3()};
  vpMujocoArmModel check_model{vpArmDescription::gen3()}; // for the finite differences
  Eigen::VectorXd home = sovs::asEigen(gen3_test::homePosture());
};
} // namespace

TEST_F(ConstrainedVelocityCommandGen3, WithNoRowActiveTheCommandIsThePseudoInverseOfTheTwist)
{
  vpConstrainedVelocityCommand command(model, dt);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(7), dq(7);
    Vector6 v;
    for (int i = 0; i < 7; ++i) {
      q(i) = home(i) + 0.3 * unit(rng);
      dq(i) = 0.3 * unit(rng);
    }
    for (int i = 0; i < 6; ++i)
      v(i) = (i < 3 ? 0.1 : 0.3) * unit(rng);
    Eigen::VectorXd dq_next;
    ASSERT_EQ(command.compute(q, dq, v, dq_next), vpConstrainedJointMapping::unconstrained);
    check_model.update(q, dq);
    const Eigen::MatrixXd Jp = Eigen::MatrixXd(check_model.get_cJc()).completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_LE((dq_next - Jp * v).cwiseAbs().maxCoeff(), 1e-9) << "state " << k;
  }
}

TEST_F(ConstrainedVelocityCommandGen3, EveryRowHoldsOverRandomStatesTwistsAndMarkerPoses)
{
  vpConstrainedVelocityCommand command(model, dt);
  const Eigen::VectorXd q_min = model.getJointLowerLimits(), q_max = model.getJointUpperLimits();
  const Eigen::VectorXd dq_max = sovs::asEigen(arm.velocityLimits("hard"));
  // The Gen3's file has no acceleration limits; 5 rad/s² on every joint stands for a drive's.
  const Eigen::VectorXd ddq_max = Eigen::VectorXd::Constant(7, 5.0);
  command.setJointLimits(q_min, q_max, dq_max);
  command.setAccelerationLimits(ddq_max);
  command.setVisibility(cam, width, height, margin, k0, k1);
  command.setObjectPoints(corners());
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int held = 0, barrier_tight = 0, range_states = 0;
  for (int k = 0; k < 300; ++k) {
    Eigen::VectorXd q(7), dq(7);
    for (int i = 0; i < 7; ++i) {
      q(i) = home(i) + 0.5 * unit(rng);
      dq(i) = 0.3 * unit(rng);
    }
    // One state in four with a joint 0.02 rad from its stop, moving towards it.
    if (k % 4 == 0) {
      const int i = 1 + (k / 4) % 3 * 2; // joints 2, 4, 6 have a range
      ASSERT_TRUE(std::isfinite(q_max(i)));
      q(i) = q_max(i) - 0.02;
      dq(i) = 0.4;
      ++range_states;
    }
    Vector6 v;
    for (int i = 0; i < 6; ++i)
      v(i) = (i < 3 ? 0.3 : 1.0) * unit(rng);
    // The marker 0.3 to 0.6 m ahead, anywhere from the image centre to 40 px beyond the margin.
    check_model.update(q, dq);
    const double Z = 0.45 + 0.15 * unit(rng);
    const double u = 640.0 + 640.0 * unit(rng), w = 360.0 + 360.0 * unit(rng);
    const double x = std::max(-600.0, std::min(600.0, u - 640.0)) / 910.0 * Z;
    const double y = std::max(-320.0, std::min(320.0, w - 360.0)) / 910.0 * Z;
    const vpHomogeneousMatrix fMo = check_model.get_fMc() * vpHomogeneousMatrix(x, y, Z, 0.0, 0.0, 0.0);
    command.setObjectPose(fMo);
    Eigen::VectorXd dq_next;
    const vpConstrainedVelocityCommand::Status status = command.compute(q, dq, v, dq_next);
    ASSERT_TRUE(dq_next.allFinite()) << "state " << k;
    if (status == vpConstrainedJointMapping::fallback || status == vpConstrainedJointMapping::relaxed)
      continue; // the rows are not all held: the relaxation test below
    ++held;
    const Eigen::VectorXd ddq = (dq_next - dq) / dt;
    for (int i = 0; i < 7; ++i) {
      EXPECT_LE(std::abs(dq_next(i)), dq_max(i) + 1e-9) << "state " << k << " joint " << i;
      EXPECT_LE(std::abs(ddq(i)), ddq_max(i) + 1e-9) << "state " << k << " joint " << i;
      const double q_end = q(i) + 0.5 * dt * (dq(i) + dq_next(i));
      EXPECT_LE(q_end, q_max(i) + 1e-9) << "state " << k << " joint " << i;
      EXPECT_GE(q_end, q_min(i) - 1e-9) << "state " << k << " joint " << i;
    }
    std::vector<double> h;
    const std::vector<double> b = barriers(check_model, q, dq, ddq, fMo, h);
    const double smallest = *std::min_element(b.begin(), b.end());
    // The finite differences (step 2e-4 s) are good to a few 1e-3 px/s² beside values of up to 1e5 px/s².
    EXPECT_GE(smallest, -1e-2) << "state " << k;
    barrier_tight += smallest < 1e-2;
  }
  EXPECT_GT(held, 200);
  EXPECT_GT(barrier_tight, 10); // the barrier did act
  EXPECT_EQ(range_states, 75);
}

TEST_F(ConstrainedVelocityCommandGen3, RelaxesTheVisibilityRowsWhenTheMarkerCannotBeStoppedInTime)
{
  // The marker 0.5 m ahead, a corner 10 px inside the margin of the left border, the camera moving along x at
  // 0.55 m/s (the corner at 1000 px/s towards the border); 0.5 rad/s² per joint cannot stop it in time.
  vpConstrainedVelocityCommand command(model, dt);
  command.setAccelerationLimits(Eigen::VectorXd::Constant(7, 0.5));
  command.setVisibility(cam, width, height, margin, k0, k1);
  command.setObjectPoints(corners());
  const Eigen::VectorXd q = home;
  check_model.update(q, Eigen::VectorXd::Zero(7));
  const double Z = 0.5, u_corner = margin + 10.0;
  const double x = (u_corner - 640.0) / 910.0 * Z + half_side;
  command.setObjectPose(check_model.get_fMc() * vpHomogeneousMatrix(x, 0.0, Z, 0.0, 0.0, 0.0));
  Vector6 v_out = Vector6::Zero();
  v_out(0) = 0.55;
  const Eigen::MatrixXd Jp = Eigen::MatrixXd(check_model.get_cJc()).completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::VectorXd dq = Jp * v_out;
  Eigen::VectorXd dq_next;
  EXPECT_EQ(command.compute(q, dq, v_out, dq_next), vpConstrainedJointMapping::relaxed);
  EXPECT_EQ(command.getRelaxedSteps(), 1u);
  EXPECT_EQ(command.getFallbackSteps(), 0u);
  EXPECT_GT(command.getMapping().getVisibilitySlack(), 0.0);
  ASSERT_TRUE(dq_next.allFinite());
  // The hard rows hold, and the camera brakes: its speed along x decreases.
  EXPECT_LE((dq_next - dq).cwiseAbs().maxCoeff(), 0.5 * dt + 1e-9);
  EXPECT_LT((check_model.get_cJc() * dq_next)(0), 0.55);
  EXPECT_NEAR(command.getMapping().getBorderDistance(), u_corner, 1e-6);
}
