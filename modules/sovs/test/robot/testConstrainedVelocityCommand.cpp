// SPDX-License-Identifier: GPL-3.0-or-later
// vpConstrainedVelocityCommand: the unconstrained command J^+ v (against Eigen's own pseudo-inverse) when no row is
// active; the speed, acceleration and range rows on the command over random states and twists; a free camera at
// 20 Hz kept from pushing the target out of the image; the relaxation of the visibility rows when they cannot hold;
// the bad inputs, each named, with the object unchanged. Small arm models, no simulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpException.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpPoint.h>
#include <visp3/sovs/vpConstrainedVelocityCommand.h>

#include "../sovsTestArms.h"
#include "../sovsTestSupport.h"

using sovs_test::FreeCameraArm;
using sovs_test::randomVector;
using sovs_test::square;
using sovs_test::throwsWith;
using sovs_test::Vector6;

namespace
{
const double inf = std::numeric_limits<double>::infinity();
const double dt = 0.05; // a 20 Hz velocity interface
const unsigned int width = 640, height = 480;

vpCameraParameters camera()
{
  return vpCameraParameters(600.0, 600.0, 320.0, 240.0);
}

// A model whose Jacobian is NaN, to stand for a diverging model.
class NanArm : public sovs_test::StoredArm
{
public:
  NanArm() : StoredArm(6) {}
  void update(const ConstVectorRef &, const ConstVectorRef &) override
  {
    cJc(2, 3) = std::numeric_limits<double>::quiet_NaN();
  }
};

// A model whose Jacobian has one column fewer than its joints, to stand for a model of another arm.
class WrongSizeArm : public sovs_test::StoredArm
{
public:
  WrongSizeArm() : StoredArm(6) {}
  void update(const ConstVectorRef &, const ConstVectorRef &) override { cJc = Matrix6X::Identity(6, 5); }
};

// The smallest distance (px) of the points to the image border less the margin, seen from cMo.
double smallestMarginDistance(const vpHomogeneousMatrix &cMo, const std::vector<vpPoint> &points, double margin)
{
  const vpCameraParameters cam = camera();
  double smallest = inf;
  for (vpPoint p : points) {
    p.changeFrame(cMo);
    const double u = cam.get_u0() + cam.get_px() * p.get_X() / p.get_Z();
    const double v = cam.get_v0() + cam.get_py() * p.get_Y() / p.get_Z();
    smallest = std::min({smallest, u - margin, width - 1.0 - margin - u, v - margin, height - 1.0 - margin - v});
  }
  return smallest;
}
} // namespace

TEST(ConstrainedVelocityCommand, WithNoRowActiveTheCommandIsThePseudoInverseOfTheTwist)
{
  sovs_test::AffineArm arm;
  vpConstrainedVelocityCommand command(arm, dt);
  // Limits far from the states below, and a target well inside the image: no row acts.
  command.setJointLimits(Eigen::VectorXd::Constant(7, -10.0), Eigen::VectorXd::Constant(7, 10.0),
                         Eigen::VectorXd::Constant(7, 50.0));
  command.setAccelerationLimits(Eigen::VectorXd::Constant(7, 1e4));
  command.setVisibility(camera(), width, height, 20.0);
  command.setObjectPoints(square(0.05));
  std::mt19937 rng(5);
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = randomVector(rng, 7, -1.0, 1.0), dq = randomVector(rng, 7, -0.2, 0.2);
    const Vector6 v = randomVector(rng, 6, -0.1, 0.1);
    command.setObjectPose(arm.fMc * vpHomogeneousMatrix(0.0, 0.0, 1.0, 0.0, 0.0, 0.0));
    Eigen::VectorXd dq_next;
    ASSERT_EQ(command.compute(q, dq, v, dq_next), vpConstrainedJointMapping::unconstrained) << "step " << k;
    const Eigen::MatrixXd Jp = Eigen::MatrixXd(arm.cJc).completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::VectorXd expected = Jp * v;
    EXPECT_LE((dq_next - expected).cwiseAbs().maxCoeff(), 1e-9) << "step " << k;
    EXPECT_LE((command.getReferenceVelocity() - expected).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(command.getJointVelocity(), dq_next);
    // Realised by the arm, the command gives the twist.
    EXPECT_LE((arm.cJc * dq_next - v).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((command.getCameraVelocity() - v).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_EQ(command.getConstrainedSteps(), 0u);
  // The vpColVector front end gives the same command.
  const vpColVector q(7, 0.3), dq(7, 0.0), v(6, 0.05);
  const vpColVector out = command.compute(q, dq, v);
  const Eigen::VectorXd expected =
      Eigen::MatrixXd(arm.cJc).completeOrthogonalDecomposition().pseudoInverse() * Eigen::VectorXd::Constant(6, 0.05);
  for (unsigned int i = 0; i < 7; ++i)
    EXPECT_NEAR(out[i], expected(i), 1e-9);
}

TEST(ConstrainedVelocityCommand, SpeedAccelerationAndRangeRowsHoldOverRandomStates)
{
  sovs_test::AffineArm arm;
  vpConstrainedVelocityCommand command(arm, dt);
  const Eigen::VectorXd q_min = Eigen::VectorXd::Constant(7, -1.0), q_max = Eigen::VectorXd::Constant(7, 1.0),
                        dq_max = Eigen::VectorXd::Constant(7, 0.5), ddq_max = Eigen::VectorXd::Constant(7, 4.0);
  command.setJointLimits(q_min, q_max, dq_max);
  command.setAccelerationLimits(ddq_max);
  std::mt19937 rng(11);
  int constrained = 0;
  for (int k = 0; k < 500; ++k) {
    const Eigen::VectorXd q = randomVector(rng, 7, -0.95, 0.95), dq = randomVector(rng, 7, -0.1, 0.1);
    const Vector6 v = randomVector(rng, 6, -1.0, 1.0);
    Eigen::VectorXd dq_next;
    const vpConstrainedVelocityCommand::Status status = command.compute(q, dq, v, dq_next);
    ASSERT_NE(status, vpConstrainedJointMapping::fallback) << "step " << k;
    constrained += status != vpConstrainedJointMapping::unconstrained;
    ASSERT_TRUE(dq_next.allFinite());
    for (int i = 0; i < 7; ++i) {
      EXPECT_LE(std::abs(dq_next(i)), dq_max(i) + 1e-9) << "step " << k << " joint " << i;
      EXPECT_LE(std::abs(dq_next(i) - dq(i)), dt * ddq_max(i) + 1e-9) << "step " << k << " joint " << i;
      const double q_end = q(i) + 0.5 * dt * (dq(i) + dq_next(i)); // the ramp from dq to dq_next
      EXPECT_LE(q_end, q_max(i) + 1e-9) << "step " << k << " joint " << i;
      EXPECT_GE(q_end, q_min(i) - 1e-9) << "step " << k << " joint " << i;
    }
  }
  // Twists of up to 1 m/s, 1 rad/s ask more than 0.5 rad/s and 0.2 rad/s per period: most steps are constrained.
  EXPECT_GT(constrained, 400);
  EXPECT_EQ(command.getConstrainedSteps(), static_cast<unsigned long>(constrained));
}

TEST(ConstrainedVelocityCommand, KeepsTheTargetInViewOfAFreeCameraAt20Hz)
{
  // A square 1 m ahead, 60 px around the image centre; the law asks 0.3 m/s along x and a rotation about the optical
  // axis, which push the left corners out within 1 s. The camera realises each command over the period (a zero-order
  // hold, harsher than the ramp the rows assume). With the rows the corners stay in the image.
  const double margin = 20.0;
  const std::vector<vpPoint> points = square(0.1);
  const vpHomogeneousMatrix wMo(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
  Vector6 v_law = Vector6::Zero();
  v_law(0) = 0.3;
  v_law(5) = 0.3;
  for (int constrained = 0; constrained < 2; ++constrained) {
    FreeCameraArm arm;
    vpConstrainedVelocityCommand command(arm, dt);
    command.setVisibility(camera(), width, height, margin);
    command.setObjectPoints(points);
    command.setObjectPose(wMo);
    vpHomogeneousMatrix wMc;
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(6), dq_next(6);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
    double smallest = inf;
    for (int k = 0; k < 100; ++k) { // 5 s
      arm.fMc = wMc;
      smallest = std::min(smallest, smallestMarginDistance(wMc.inverse() * wMo, points, margin));
      if (constrained)
        command.compute(q, dq, v_law, dq_next);
      else
        dq_next = v_law;
      wMc = wMc * vpExponentialMap::direct(sovs_test::toVisp(Vector6(dq_next)), dt);
      dq = dq_next;
    }
    if (constrained) {
      // The barrier is written in continuous time and acts once per 50 ms period: the corners may cross into the
      // margin by the error of that hold, well under a pixel here, never out of the image.
      EXPECT_GE(smallest, -1.0);
      EXPECT_GT(command.getConstrainedSteps(), 10u);
      EXPECT_EQ(command.getRelaxedSteps(), 0u);
      EXPECT_GE(command.getSmallestBorderDistance(), margin - 1.0);
      // Still moving along x where the view allows: the camera is not simply stopped.
      EXPECT_GT(wMc.getTranslationVector()[0], 0.05);
    } else {
      EXPECT_LT(smallest, -margin); // out of the image
    }
  }
}

TEST(ConstrainedVelocityCommand, RelaxesTheVisibilityRowsWhenTheyCannotHold)
{
  // The camera moves at 1 m/s along x towards a point it cannot keep in view: the barrier is relaxed, the hard rows
  // hold.
  FreeCameraArm arm;
  vpConstrainedVelocityCommand command(arm, dt);
  sovs_test::setUnstoppableApproach(command);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), dq = Eigen::VectorXd::Zero(6), dq_next;
  dq(0) = 1.0;
  Vector6 v = Vector6::Zero();
  v(0) = 1.0; // the law asks to go on
  EXPECT_EQ(command.compute(q, dq, v, dq_next), vpConstrainedJointMapping::relaxed);
  EXPECT_EQ(command.getRelaxedSteps(), 1u);
  EXPECT_EQ(command.getFallbackSteps(), 0u);
  EXPECT_GT(command.getMapping().getVisibilitySlack(), 0.0);
  ASSERT_TRUE(dq_next.allFinite());
  // The least violation brakes as hard as allowed: 0.5 m/s² over the period.
  EXPECT_NEAR(dq_next(0), 1.0 - 0.5 * dt, 1e-9);
  EXPECT_LE((dq_next - dq).cwiseAbs().maxCoeff(), 0.5 * dt + 1e-9);
}

TEST(ConstrainedVelocityCommand, BadInputsThrowNamedAndLeaveTheObjectUnchanged)
{
  sovs_test::AffineArm arm;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using E = vpException;
  EXPECT_TRUE(throwsWith<E>([&]() { vpConstrainedVelocityCommand c(arm, 0.0); }, E::badValue,
                            {"vpConstrainedVelocityCommand::vpConstrainedVelocityCommand", "dt = 0"}));
  EXPECT_TRUE(throwsWith<E>([&]() { vpConstrainedVelocityCommand c(arm, -0.05); }, E::badValue, {"dt = -0.05"}));
  EXPECT_TRUE(throwsWith<E>([&]() { vpConstrainedVelocityCommand c(arm, nan); }, E::badValue, {"dt = nan"}));
  EXPECT_TRUE(throwsWith<E>([&]() { vpConstrainedVelocityCommand c(arm, inf); }, E::badValue, {"dt = inf"}));
  sovs_test::StoredArm empty(0);
  EXPECT_TRUE(throwsWith<E>([&]() { vpConstrainedVelocityCommand c(empty, dt); }, E::dimensionError,
                            {"vpConstrainedVelocityCommand::vpConstrainedVelocityCommand", "no joint"}));

  vpConstrainedVelocityCommand command(arm, dt);
  command.setJointLimits(Eigen::VectorXd::Constant(7, -1.0), Eigen::VectorXd::Constant(7, 1.0),
                         Eigen::VectorXd::Constant(7, 0.5));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.1), dq = Eigen::VectorXd::Zero(7);
  Vector6 v = Vector6::Zero();
  v(1) = 2.0; // beyond the speed limits: constrained
  Eigen::VectorXd dq_next;
  ASSERT_EQ(command.compute(q, dq, v, dq_next), vpConstrainedJointMapping::constrained);
  Eigen::VectorXd good = dq_next;
  unsigned long steps = command.getConstrainedSteps();
  // The last command and the counters as they were, and the same inputs give the same command again.
  auto unchanged = [&]() {
    bool ok = command.getJointVelocity() == good && command.getConstrainedSteps() == steps;
    Eigen::VectorXd again;
    ok = ok && command.compute(q, dq, v, again) == vpConstrainedJointMapping::constrained &&
         (again - good).cwiseAbs().maxCoeff() <= 1e-12;
    good = command.getJointVelocity();
    steps = command.getConstrainedSteps();
    return ok;
  };

  EXPECT_TRUE(throwsWith<E>([&]() { command.setDamping(-1.0); }, E::badValue,
                            {"vpConstrainedVelocityCommand::setDamping", "lambda = -1"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setDamping(nan); }, E::badValue, {"lambda = nan"}));
  EXPECT_TRUE(throwsWith<E>(
      [&]() {
        command.setJointLimits(Eigen::VectorXd::Constant(6, -1.0), Eigen::VectorXd::Constant(7, 1.0),
                               Eigen::VectorXd::Constant(7, 0.5));
      },
      E::dimensionError, {"vpConstrainedVelocityCommand::setJointLimits", "q_min has size 6"}));
  EXPECT_TRUE(throwsWith<E>(
      [&]() {
        command.setJointLimits(Eigen::VectorXd::Constant(7, 1.0), Eigen::VectorXd::Constant(7, -1.0),
                               Eigen::VectorXd::Constant(7, 0.5));
      },
      E::badValue, {"vpConstrainedVelocityCommand::setJointLimits", "q_min = 1", "q_max = -1"}));
  EXPECT_TRUE(throwsWith<E>(
      [&]() {
        command.setJointLimits(Eigen::VectorXd::Constant(7, -1.0), Eigen::VectorXd::Constant(7, 1.0),
                               Eigen::VectorXd::Constant(7, nan));
      },
      E::badValue, {"vpConstrainedVelocityCommand::setJointLimits", "dq_max = nan"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setAccelerationLimits(Eigen::VectorXd::Constant(7, -2.0)); }, E::badValue,
                            {"vpConstrainedVelocityCommand::setAccelerationLimits", "ddq_max = -2"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setAccelerationLimits(Eigen::VectorXd::Constant(3, 2.0)); },
                            E::dimensionError, {"ddq_max has size 3"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setVisibility(camera(), width, height, -1.0); }, E::badValue,
                            {"vpConstrainedVelocityCommand::setVisibility", "margin", "= -1"}));
  EXPECT_TRUE(
      throwsWith<E>([&]() { command.setVisibility(camera(), width, height, nan); }, E::badValue, {"margin", "= nan"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setVisibility(camera(), width, height, 300.0); }, E::badValue,
                            {"margin", "= 300"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setVisibility(camera(), width, height, 20.0, -5.0); }, E::badValue,
                            {"k0", "= -5"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setObjectPoints({vpPoint(nan, 0.0, 0.0)}); }, E::badValue,
                            {"vpConstrainedVelocityCommand::setObjectPoints", "point 0"}));
  vpHomogeneousMatrix bad;
  bad[0][3] = nan;
  EXPECT_TRUE(throwsWith<E>([&]() { command.setObjectPose(bad); }, E::badValue,
                            {"vpConstrainedVelocityCommand::setObjectPose", "fMo[0][3] = nan"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.setCostWeights(0.0, 1e3, 1e6); }, E::badValue,
                            {"vpConstrainedVelocityCommand::setCostWeights", "epsilon = 0"}));
  EXPECT_TRUE(unchanged());

  // compute(): sizes (a vector of another arm), non-finite values.
  Eigen::VectorXd out = Eigen::VectorXd::Constant(7, 42.0);
  const Eigen::VectorXd out_before = out;
  EXPECT_TRUE(throwsWith<E>([&]() { command.compute(Eigen::VectorXd::Zero(6), dq, v, out); }, E::dimensionError,
                            {"vpConstrainedVelocityCommand::compute", "q has size 6", "7 joints"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.compute(q, Eigen::VectorXd::Zero(8), v, out); }, E::dimensionError,
                            {"dq has size 8"}));
  Eigen::VectorXd q_nan = q;
  q_nan(3) = nan;
  EXPECT_TRUE(throwsWith<E>([&]() { command.compute(q_nan, dq, v, out); }, E::badValue, {"q[3] = nan"}));
  Eigen::VectorXd dq_inf = dq;
  dq_inf(2) = inf;
  EXPECT_TRUE(throwsWith<E>([&]() { command.compute(q, dq_inf, v, out); }, E::badValue, {"dq[2] = inf"}));
  Vector6 v_nan = v;
  v_nan(4) = nan;
  EXPECT_TRUE(throwsWith<E>([&]() { command.compute(q, dq, v_nan, out); }, E::badValue, {"v[4] = nan"}));
  Vector6 v_huge = v;
  v_huge(0) = 1e308;
  EXPECT_TRUE(throwsWith<E>([&]() { command.compute(q, dq, v_huge, out); }, E::badValue, {"not finite"}));
  EXPECT_TRUE(throwsWith<E>([&]() { command.compute(vpColVector(7, 0.0), vpColVector(7, 0.0), vpColVector(5, 0.0)); },
                            E::dimensionError, {"v has 5 values"}));
  EXPECT_EQ(out, out_before);
  EXPECT_TRUE(unchanged());

  // A model whose Jacobian is not finite.
  NanArm nan_arm;
  vpConstrainedVelocityCommand nan_command(nan_arm, dt);
  EXPECT_TRUE(throwsWith<E>([&]() { nan_command.compute(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), v, out); },
                            E::fatalError, {"vpConstrainedVelocityCommand::compute", "Jacobian", "not finite"}));
  EXPECT_EQ(nan_command.getJointVelocity(), Eigen::VectorXd::Zero(6));
  WrongSizeArm wrong_arm;
  vpConstrainedVelocityCommand wrong_command(wrong_arm, dt);
  EXPECT_TRUE(
      throwsWith<E>([&]() { wrong_command.compute(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), v, out); },
                    E::dimensionError, {"vpConstrainedVelocityCommand::compute", "Jacobian has 5 columns, not 6"}));
  EXPECT_EQ(wrong_command.getJointVelocity(), Eigen::VectorXd::Zero(6));
}
