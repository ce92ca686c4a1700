// SPDX-License-Identifier: GPL-3.0-or-later
// vpConstrainedJointMapping: the unconstrained mapping when no row is active; every row checked independently over
// random states and commands (the visibility rows through vpFeaturePointSecondOrder's ViSP interface); the
// relaxation of the visibility rows and the fallback of conflicting hard rows; a free camera kept from pushing the
// target out of the image and bringing back a point that starts outside; a joint stopped before its range end; the
// bad inputs with the object unchanged. The arms are small models, no simulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpException.h>
#include <visp3/core/vpPoint.h>
#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>

#include "../sovsTestSupport.h"

using sovs_test::throwsWith;
using sovs_test::Vector6;

namespace
{
const double inf = std::numeric_limits<double>::infinity();
const double dt = 1e-3;
const unsigned int width = 640, height = 480;

vpCameraParameters camera()
{
  return vpCameraParameters(600.0, 600.0, 320.0, 240.0);
}

using sovs_test::AffineArm;
using sovs_test::FreeCameraArm;
using sovs_test::randomVector;
using sovs_test::square;

// One joint carrying the camera along its x axis, of inertia 2.
class SliderArm : public sovs_test::StoredArm
{
public:
  SliderArm() : StoredArm(1) { M(0, 0) = 2.0; }
};

// The barrier values h_dd + k1 h_d + k0 h of the four borders of each point, recomputed through the ViSP interface
// of vpFeaturePointSecondOrder (interaction(), interactionDerivative()) from the camera's state and acceleration.
std::vector<double> barriers(const vpHomogeneousMatrix &cMo, const std::vector<vpPoint> &points, const Vector6 &v,
                             const Vector6 &a, double margin, double k0, double k1,
                             std::vector<double> *h_out = nullptr)
{
  const vpCameraParameters cam = camera();
  std::vector<double> out;
  Vector6 vdot = a;
  vdot.head<3>() += v.head<3>().cross(v.tail<3>());
  for (vpPoint p : points) {
    p.changeFrame(cMo);
    const double Z = p.get_Z(), x = p.get_X() / Z, y = p.get_Y() / Z;
    vpFeaturePointSecondOrder f;
    f.buildFrom(x, y, Z);
    const Eigen::MatrixXd L = sovs_test::toEigen(f.interaction());
    const Eigen::MatrixXd L_dot = sovs_test::toEigen(f.interactionDerivative(sovs_test::toVisp(v)));
    const Eigen::Vector2d s_dot = L * v, s_ddot = L * vdot + L_dot * v;
    const double u = cam.get_u0() + cam.get_px() * x, w = cam.get_v0() + cam.get_py() * y;
    const double h[4] = {u - margin, width - 1.0 - margin - u, w - margin, height - 1.0 - margin - w};
    const double sign[4] = {1, -1, 1, -1}, f_px[4] = {cam.get_px(), cam.get_px(), cam.get_py(), cam.get_py()};
    const int axis[4] = {0, 0, 1, 1};
    for (int k = 0; k < 4; ++k) {
      out.push_back(sign[k] * f_px[k] * (s_ddot(axis[k]) + k1 * s_dot(axis[k])) + k0 * h[k]);
      if (h_out)
        h_out->push_back(h[k]);
    }
  }
  return out;
}

} // namespace

TEST(ConstrainedJointMapping, WithNoRowActiveTheOutputIsTheUnconstrainedMapping)
{
  AffineArm arm;
  vpComputedTorque ct(arm);
  const Eigen::VectorXd q_lo = Eigen::VectorXd::Constant(7, -3.0), q_hi = Eigen::VectorXd::Constant(7, 3.0);
  ct.setJointCentring(q_lo, q_hi, 2.0);
  ct.setRestPosture(Eigen::VectorXd::Constant(7, 0.2), 1.0);
  vpConstrainedJointMapping map(arm, dt);
  map.setTorqueLimits(Eigen::VectorXd::Constant(7, 1e3));
  map.setTorqueRateLimits(Eigen::VectorXd::Constant(7, 1e7));
  map.setJointLimits(q_lo, q_hi, Eigen::VectorXd::Constant(7, 5.0));
  map.setAccelerationLimits(Eigen::VectorXd::Constant(7, 100.0));
  map.setVisibility(camera(), width, height, 20.0);
  map.setMinimumDepth(0.2);
  map.setObjectPoints(square(0.05));
  std::mt19937 rng(17);
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = randomVector(rng, 7, -1.0, 1.0), dq = randomVector(rng, 7, -0.3, 0.3);
    const Vector6 a = randomVector(rng, 6, -1.0, 1.0);
    arm.fMc = vpHomogeneousMatrix(0.01 * k, 0.0, 0.0, 0.0, 0.0, 0.0);
    map.setObjectPose(arm.fMc * vpHomogeneousMatrix(0.0, 0.0, 1.0, 0.0, 0.0, 0.0));
    Eigen::VectorXd tau_ct(7), ddq(7), tau(7);
    ct.compute(q, dq, a, tau_ct);
    ASSERT_EQ(map.compute(q, dq, ct.getJointAcceleration(), ddq, tau), vpConstrainedJointMapping::unconstrained)
        << "step " << k << ": " << map.getActiveRows() << " rows active";
    EXPECT_LE((ddq - ct.getJointAcceleration()).cwiseAbs().maxCoeff(), 1e-9) << "step " << k;
    EXPECT_LE((tau - tau_ct).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + tau_ct.cwiseAbs().maxCoeff())) << "step " << k;
  }
  EXPECT_EQ(map.getConstrainedSteps(), 0u);
  // The points were in view, 60 px or more from every border.
  EXPECT_GT(map.getSmallestBorderDistance(), 100.0);
}

TEST(ConstrainedJointMapping, EveryRowHoldsOverRandomStatesAndCommands)
{
  AffineArm arm;
  vpComputedTorque ct(arm);
  vpConstrainedJointMapping map(arm, dt);
  const double margin = 20.0, k0 = 100.0, k1 = 20.0;
  const Eigen::VectorXd tau_max = Eigen::VectorXd::Constant(7, 12.0), dtau_max = Eigen::VectorXd::Constant(7, 5e3);
  const Eigen::VectorXd q_min = Eigen::VectorXd::Constant(7, -2.0), q_max = Eigen::VectorXd::Constant(7, 2.0);
  const Eigen::VectorXd dq_max = Eigen::VectorXd::Constant(7, 1.5), ddq_max = Eigen::VectorXd::Constant(7, 8.0);
  map.setTorqueLimits(tau_max);
  map.setTorqueRateLimits(dtau_max);
  map.setJointLimits(q_min, q_max, dq_max);
  map.setAccelerationLimits(ddq_max);
  map.setVisibility(camera(), width, height, margin, k0, k1);
  const std::vector<vpPoint> points = square(0.1);
  map.setObjectPoints(points);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int feasible = 0, constrained = 0, visibility_active = 0, relaxed = 0;
  for (int k = 0; k < 2000; ++k) {
    // A viable state: each joint inside its range, no faster than it can stop.
    Eigen::VectorXd q(7), dq(7);
    for (int i = 0; i < 7; ++i) {
      q(i) = 1.95 * u(rng);
      const double room = std::min(q_max(i) - q(i), q(i) - q_min(i));
      const double v_stop = std::min(dq_max(i), std::sqrt(2.0 * ddq_max(i) * room));
      dq(i) = 0.9 * v_stop * u(rng);
    }
    const Vector6 a = randomVector(rng, 6, -20.0, 20.0);
    // The target somewhere in front, up to the image border.
    arm.fMc.buildFrom(0.1 * u(rng), 0.1 * u(rng), 0.0, 0.1 * u(rng), 0.1 * u(rng), 0.3 * u(rng));
    const vpHomogeneousMatrix cMo(0.35 * u(rng), 0.25 * u(rng), 0.8 + 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng), 0.0);
    map.setObjectPose(arm.fMc * cMo);
    const Eigen::VectorXd tau_last = randomVector(rng, 7, -6.0, 6.0);
    map.setLastTorque(tau_last);
    Eigen::VectorXd tau_ct(7), ddq(7), tau(7);
    ct.compute(q, dq, a, tau_ct);
    const vpConstrainedJointMapping::Status st = map.compute(q, dq, ct.getJointAcceleration(), ddq, tau);
    ASSERT_TRUE(ddq.allFinite() && tau.allFinite());
    EXPECT_LE((tau - (arm.M * ddq + arm.h + arm.friction)).cwiseAbs().maxCoeff(), 1e-9);
    if (st == vpConstrainedJointMapping::fallback)
      continue;
    ++feasible;
    constrained += st != vpConstrainedJointMapping::unconstrained ? 1 : 0;
    relaxed += st == vpConstrainedJointMapping::relaxed ? 1 : 0;
    for (int i = 0; i < 7; ++i) {
      const double tol = 1e-9;
      EXPECT_LE(std::abs(tau(i)), tau_max(i) + tol) << "step " << k << ", joint " << i;
      EXPECT_LE(std::abs(tau(i) - tau_last(i)), dt * dtau_max(i) + tol) << "step " << k << ", joint " << i;
      EXPECT_LE(std::abs(ddq(i)), ddq_max(i) + tol) << "step " << k << ", joint " << i;
      // In acceleration units (the rows' own), each to 1e-9.
      const double dq_next = dq(i) + dt * ddq(i), q_next = q(i) + dt * dq(i) + 0.5 * dt * dt * ddq(i);
      EXPECT_LE(std::abs(dq_next) - dq_max(i), tol * dt) << "step " << k << ", joint " << i;
      EXPECT_LE(q_next - q_max(i), tol * dt * dt) << "step " << k << ", joint " << i;
      EXPECT_GE(q_next - q_min(i), -tol * dt * dt) << "step " << k << ", joint " << i;
      // Viability: the joint can still stop before its range end with ddq_max.
      const double stop = dq_next * dq_next / (2.0 * ddq_max(i));
      if (dq_next > 0.0)
        EXPECT_LE(stop - (q_max(i) - q_next), 1e-9 * dt) << "step " << k << ", joint " << i;
      else
        EXPECT_LE(stop - (q_next - q_min(i)), 1e-9 * dt) << "step " << k << ", joint " << i;
    }
    if (st != vpConstrainedJointMapping::relaxed) {
      const Vector6 v = arm.cJc * dq, a_real = arm.cJc * ddq + arm.c_a_drift;
      const std::vector<double> b = barriers(cMo, points, v, a_real, margin, k0, k1);
      bool active = false;
      for (size_t j = 0; j < b.size(); ++j) {
        EXPECT_GE(b[j], -1e-9 * 1e4) << "step " << k << ", row " << j; // rows of order 1e4 px/s²
        active = active || std::abs(b[j]) < 1e-6;
      }
      visibility_active += active ? 1 : 0;
    }
  }
  // The draws make the rows bind often, the visibility rows among them, and leave most problems feasible.
  EXPECT_GT(feasible, 1800);
  EXPECT_GT(constrained, feasible / 2);
  EXPECT_GT(visibility_active, 50);
  EXPECT_EQ(map.getRelaxedSteps(), static_cast<unsigned long>(relaxed));
}

TEST(ConstrainedJointMapping, VisibilityRowsRelaxWhenTheArmCannotStopInTime)
{
  // The camera moves at 1 m/s along x towards a point it cannot keep in view: the barrier is relaxed, the hard rows
  // hold.
  FreeCameraArm arm;
  vpConstrainedJointMapping map(arm, dt);
  sovs_test::setUnstoppableApproach(map);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), dq = Eigen::VectorXd::Zero(6), ddq(6), tau(6);
  dq(0) = 1.0;
  arm.update(q, dq);
  const Eigen::VectorXd ddq_ref = Eigen::VectorXd::Zero(6);
  EXPECT_EQ(map.compute(q, dq, ddq_ref, ddq, tau), vpConstrainedJointMapping::relaxed);
  EXPECT_GT(map.getVisibilitySlack(), 0.0);
  EXPECT_EQ(map.getRelaxedSteps(), 1u);
  EXPECT_EQ(map.getFallbackSteps(), 0u);
  // The least violation brakes as hard as allowed, and the hard rows hold.
  EXPECT_NEAR(ddq(0), -0.5, 1e-9);
  EXPECT_LE(ddq.cwiseAbs().maxCoeff(), 0.5 + 1e-9);
  EXPECT_NEAR(map.getBorderDistance(), 40.0, 1e-9);
}

TEST(ConstrainedJointMapping, ConflictingHardRowsFallBackToTheLeastViolation)
{
  // Joint 1 at 5 rad/s with a 1 rad/s limit and 1 rad/s² available: the speed row asks ddq <= -4000 rad/s², the
  // acceleration row ddq >= -1. The least largest violation is the middle, -2000.5 rad/s².
  SliderArm arm;
  vpConstrainedJointMapping map(arm, dt);
  map.setJointLimits(Eigen::VectorXd::Constant(1, -inf), Eigen::VectorXd::Constant(1, inf),
                     Eigen::VectorXd::Constant(1, 1.0));
  map.setAccelerationLimits(Eigen::VectorXd::Constant(1, 1.0));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1), dq = Eigen::VectorXd::Constant(1, 5.0);
  Eigen::VectorXd ddq(1), tau(1);
  EXPECT_EQ(map.compute(q, dq, Eigen::VectorXd::Constant(1, 0.3), ddq, tau), vpConstrainedJointMapping::fallback);
  EXPECT_NEAR(ddq(0), -2000.5, 1e-6);
  EXPECT_NEAR(tau(0), 2.0 * ddq(0), 1e-9);
  EXPECT_EQ(map.getFallbackSteps(), 1u);
  // A torque limit below what the speed row needs: 1 N·m on the 2 kg·m² joint gives 0.5 rad/s².
  vpConstrainedJointMapping tight(arm, dt);
  tight.setTorqueLimits(Eigen::VectorXd::Constant(1, 1.0));
  tight.setJointLimits(Eigen::VectorXd::Constant(1, -inf), Eigen::VectorXd::Constant(1, inf),
                       Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(tight.compute(q, dq, Eigen::VectorXd::Constant(1, 0.3), ddq, tau), vpConstrainedJointMapping::fallback);
  EXPECT_TRUE(ddq.allFinite() && tau.allFinite());
  // Normalised rows: torque -2 ddq >= -1 - s over its norm 2, speed -ddq >= 4000 - s: the middle of [-4000, -0.5]
  // in those units, ddq = -(4000 + 0.5) / 2 ... weighted by the norms: s equal on both, -ddq - 4000 = ddq / 1 + 0.5.
  EXPECT_NEAR(ddq(0), -(4000.0 + 0.5) / 2.0, 1e-6);
  // Back to a feasible state, the same object solves without the fallback.
  EXPECT_EQ(map.compute(q, Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 0.3), ddq, tau),
            vpConstrainedJointMapping::unconstrained);
  EXPECT_EQ(ddq(0), 0.3);
}

TEST(ConstrainedJointMapping, KeepsTheTargetInViewOfAFreeCamera)
{
  // A square target 1 m ahead, 60 px around the image centre; the law asks a constant 1 m/s² along x, which would
  // push the left corners out of the image within 1.1 s. With the barrier the camera stops: every point stays at
  // least the margin from each border over the whole horizon.
  const double margin = 20.0, k0 = 100.0, k1 = 20.0;
  const std::vector<vpPoint> points = square(0.1);
  const vpHomogeneousMatrix wMo(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
  Vector6 a_law = Vector6::Zero();
  a_law(0) = 1.0;
  a_law(5) = 0.3; // and a rotation about the optical axis
  for (int constrained = 0; constrained < 2; ++constrained) {
    FreeCameraArm arm;
    vpComputedTorque ct(arm);
    vpConstrainedJointMapping map(arm, dt);
    map.setVisibility(camera(), width, height, margin, k0, k1);
    map.setObjectPoints(points);
    map.setObjectPose(wMo);
    sovs_test::FreeFlyingCamera cam{vpHomogeneousMatrix()};
    double smallest_h = inf;
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
    for (int k = 0; k < 2000; ++k) {
      arm.fMc = cam.wMc;
      Eigen::VectorXd tau(6), ddq(6);
      const Eigen::VectorXd dq = cam.v;
      ct.compute(q, dq, a_law, tau);
      ddq = ct.getJointAcceleration();
      if (constrained)
        map.compute(q, dq, ct.getJointAcceleration(), ddq, tau);
      std::vector<double> h;
      barriers(cam.wMc.inverse() * wMo, points, cam.v, Vector6::Zero(), margin, k0, k1, &h);
      smallest_h = std::min(smallest_h, *std::min_element(h.begin(), h.end()));
      const Vector6 a = ddq + arm.c_a_drift; // a = J ddq + a_drift, J = I
      cam.step(a, dt);
    }
    if (constrained) {
      // The barrier holds in continuous time and acts on a zero-order hold at 1 kHz: the point approaches the
      // margin as exp(-10 t) and the hold's error, O(dt) of a step's motion, does not bring it below.
      EXPECT_GE(smallest_h, 0.0);
      EXPECT_GT(map.getConstrainedSteps(), 100u);
      EXPECT_EQ(map.getRelaxedSteps(), 0u);
      EXPECT_GE(map.getSmallestBorderDistance(), margin);
    } else {
      EXPECT_LT(smallest_h, -margin); // out of the image
    }
  }
}

TEST(ConstrainedJointMapping, BringsBackAPointThatStartsOutside)
{
  // A corner 81 px above the image at rest (h = -101 px with the margin) and a law that asks nothing: the barrier
  // brings it back, h never decreasing, into the image within 0.5 s (the critically damped bound at 10 1/s:
  // (1 + 10 t) exp(-10 t) = 0.04 at 0.5 s, 4 px).
  FreeCameraArm arm;
  vpComputedTorque ct(arm);
  vpConstrainedJointMapping map(arm, dt);
  const double margin = 20.0;
  map.setVisibility(camera(), width, height, margin);
  map.setObjectPoints({vpPoint(0.0, 0.0, 0.0)});
  const vpHomogeneousMatrix wMo(0.0, -321.0 / 600.0, 1.0, 0.0, 0.0, 0.0); // v = -81 px
  map.setObjectPose(wMo);
  sovs_test::FreeFlyingCamera cam{vpHomogeneousMatrix()};
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  double h_prev = -inf, v_px = 0.0;
  for (int k = 0; k < 1000; ++k) {
    arm.fMc = cam.wMc;
    vpPoint p(0.0, 0.0, 0.0);
    p.changeFrame(cam.wMc.inverse() * wMo);
    v_px = 240.0 + 600.0 * p.get_Y() / p.get_Z();
    const double h = v_px - margin;
    EXPECT_GE(h, h_prev - 1e-6) << "step " << k;
    h_prev = h;
    if (k == 500) {
      EXPECT_GE(v_px, 0.0);
    }
    Eigen::VectorXd tau(6), ddq(6);
    const Eigen::VectorXd dq = cam.v;
    ct.compute(q, dq, Vector6::Zero(), tau);
    map.compute(q, dq, ct.getJointAcceleration(), ddq, tau);
    cam.step(ddq + arm.c_a_drift, dt);
  }
  EXPECT_NEAR(map.getSmallestBorderDistance(), -81.0, 1e-6);
  EXPECT_GT(v_px, margin - 1.0);
}

TEST(ConstrainedJointMapping, AJointStopsBeforeItsRangeEnd)
{
  // One joint pushed at 50 rad/s² towards its upper end, 0.5 rad away, with a speed limit of 2 rad/s and 10 rad/s²
  // to brake: integrated as the rows predict it, it never passes its end nor its speed limit, and comes to rest at it.
  SliderArm arm;
  vpConstrainedJointMapping map(arm, dt);
  map.setJointLimits(Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 0.5),
                     Eigen::VectorXd::Constant(1, 2.0));
  map.setAccelerationLimits(Eigen::VectorXd::Constant(1, 10.0));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1), dq = Eigen::VectorXd::Zero(1), ddq(1), tau(1);
  double q_peak = 0.0, dq_peak = 0.0;
  for (int k = 0; k < 3000; ++k) {
    map.compute(q, dq, Eigen::VectorXd::Constant(1, 50.0), ddq, tau);
    ASSERT_NE(map.getStatus(), vpConstrainedJointMapping::fallback)
        << "step " << k << ": q " << q(0) << ", dq " << dq(0) << ", box [" << map.getAccelerationLowerBound()(0) << ", "
        << map.getAccelerationUpperBound()(0) << "]";
    q(0) += dt * dq(0) + 0.5 * dt * dt * ddq(0);
    dq(0) += dt * ddq(0);
    q_peak = std::max(q_peak, q(0));
    dq_peak = std::max(dq_peak, std::abs(dq(0)));
  }
  EXPECT_LE(q_peak, 0.5 + 1e-12);
  EXPECT_LE(dq_peak, 2.0 + 1e-12);
  EXPECT_NEAR(q(0), 0.5, 1e-3);
  EXPECT_NEAR(dq(0), 0.0, 1e-2);
}

TEST(ConstrainedJointMapping, BadInputsThrowAndLeaveTheObjectUnchanged)
{
  AffineArm arm;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(7), six = Eigen::VectorXd::Ones(6);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.1), dq = Eigen::VectorXd::Constant(7, 0.2);
  const Eigen::VectorXd ddq_ref = Eigen::VectorXd::Constant(7, 3.0);
  arm.update(q, dq);
  auto configure = [&](vpConstrainedJointMapping &m) {
    m.setTorqueLimits(Eigen::VectorXd::Constant(7, 5.0));
    m.setJointLimits(-ones, ones, 2.0 * ones);
    m.setAccelerationLimits(20.0 * ones);
    m.setVisibility(camera(), width, height, 20.0);
    m.setObjectPoints(square(0.1));
    m.setObjectPose(vpHomogeneousMatrix(0.0, 0.0, 1.0, 0.0, 0.0, 0.0));
  };
  vpConstrainedJointMapping map(arm, dt), twin(arm, dt);
  configure(map);
  configure(twin);
  Eigen::VectorXd ddq(7), tau(7), ddq_twin(7), tau_twin(7);
  map.compute(q, dq, ddq_ref, ddq, tau);
  twin.compute(q, dq, ddq_ref, ddq_twin, tau_twin);
  const Eigen::VectorXd ddq_before = ddq;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd bad = ones;
  bad(3) = nan;

  using vpM = vpConstrainedJointMapping;
  EXPECT_TRUE(throwsWith<vpException>([&]() { vpM m(arm, 0.0); }, vpException::badValue, {"dt = 0"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { vpM m(arm, nan); }, vpException::badValue, {"dt = nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setTorqueLimits(six); }, vpException::dimensionError,
                                      {"setTorqueLimits", "tau_max has size 6", "7 joints"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setTorqueLimits(bad); }, vpException::badValue,
                                      {"joint 4", "tau_max = nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setTorqueLimits(-ones); }, vpException::badValue,
                                      {"joint 1", "tau_max = -1", "> 0"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { map.setTorqueRateLimits(0.0 * ones); }, vpException::badValue, {"dtau_max = 0"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setJointLimits(ones, -ones, ones); }, vpException::badValue,
                                      {"q_min = 1", "q_max = -1", "empty"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setJointLimits(-ones, bad, ones); }, vpException::badValue,
                                      {"joint 4", "q_max = nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setJointLimits(-ones, ones, -ones); }, vpException::badValue,
                                      {"dq_max = -1"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setJointLimits(-six, ones, ones); }, vpException::dimensionError,
                                      {"q_min has size 6"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { map.setAccelerationLimits(bad); }, vpException::badValue, {"ddq_max = nan"}));
  EXPECT_TRUE(throwsWith<vpException>(
      [&]() { map.setVisibility(vpCameraParameters(-1.0, 600.0, 320.0, 240.0), width, height, 20.0); },
      vpException::badValue, {"setVisibility", "px = -1"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setVisibility(camera(), 0, height, 20.0); }, vpException::badValue,
                                      {"width (px) = 0"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setVisibility(camera(), width, height, 240.0); },
                                      vpException::badValue, {"margin", "= 240"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setVisibility(camera(), width, height, -1.0); },
                                      vpException::badValue, {"margin", "= -1"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setVisibility(camera(), width, height, 20.0, 0.0, 20.0); },
                                      vpException::badValue, {"k0 (1/s²) = 0"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setVisibility(camera(), width, height, 20.0, 100.0, nan); },
                                      vpException::badValue, {"k1 (1/s) = nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setObjectPoints({vpPoint(0.0, nan, 0.0)}); }, vpException::badValue,
                                      {"point 0", "not finite"}));
  vpHomogeneousMatrix fMo_bad;
  fMo_bad[1][3] = inf;
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { map.setObjectPose(fMo_bad); }, vpException::badValue, {"fMo[1][3] = inf"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { map.setMinimumDepth(-0.1); }, vpException::badValue, {"Z_min (m) = -0.1"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { map.setCostWeights(0.0, 1.0, 1.0); }, vpException::badValue, {"epsilon = 0"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setCostWeights(1.0, inf, 1.0); }, vpException::badValue,
                                      {"w_visibility = inf"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { map.setCostWeights(1.0, 1.0, -2.0); }, vpException::badValue, {"w_hard = -2"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.setLastTorque(bad); }, vpException::badValue, {"tau[3] = nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.compute(six, dq, ddq_ref, ddq, tau); }, vpException::dimensionError,
                                      {"q has size 6"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.compute(q, dq, six, ddq, tau); }, vpException::dimensionError,
                                      {"ddq_ref has size 6"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.compute(q, bad, ddq_ref, ddq, tau); }, vpException::badValue,
                                      {"dq[3] = nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.compute(q, dq, bad, ddq, tau); }, vpException::badValue,
                                      {"ddq_ref[3] = nan"}));
  arm.h(2) = nan;
  EXPECT_TRUE(throwsWith<vpException>([&]() { map.compute(q, dq, ddq_ref, ddq, tau); }, vpException::fatalError,
                                      {"model h[2] = nan"}));
  arm.update(q, dq);

  // Unchanged: the outputs, the results, the counters, and the next step equals the twin's.
  EXPECT_EQ(ddq, ddq_before);
  EXPECT_EQ(map.getJointAcceleration(), twin.getJointAcceleration());
  EXPECT_EQ(map.getConstrainedSteps(), twin.getConstrainedSteps());
  const Eigen::VectorXd ddq_ref2 = Eigen::VectorXd::Constant(7, -4.0);
  const vpM::Status s1 = map.compute(q, dq, ddq_ref2, ddq, tau);
  const vpM::Status s2 = twin.compute(q, dq, ddq_ref2, ddq_twin, tau_twin);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(ddq, ddq_twin);
  EXPECT_EQ(tau, tau_twin);
  EXPECT_EQ(map.getSmallestBorderDistance(), twin.getSmallestBorderDistance());
}

TEST(ConstrainedJointMapping, ComputedTorqueInItsQPModeUsesTheMapping)
{
  AffineArm arm, other;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(7);
  auto configure = [&](vpConstrainedJointMapping &m) {
    m.setTorqueLimits(6.0 * ones);
    m.setJointLimits(-2.0 * ones, 2.0 * ones, 1.5 * ones);
    m.setAccelerationLimits(8.0 * ones);
  };
  vpConstrainedJointMapping map(arm, dt), twin(arm, dt);
  configure(map);
  configure(twin);
  vpComputedTorque ct(arm), plain(arm);
  using vpCT = vpComputedTorque;
  EXPECT_EQ(ct.getLimitsMode(), vpCT::limitsNone);
  EXPECT_TRUE(throwsWith<vpException>([&]() { ct.setLimitsMode(vpCT::limitsQP); }, vpException::notInitialized,
                                      {"setLimitsMode", "setConstrainedMapping"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { ct.setLimitsMode(vpCT::limitsScale); }, vpException::notInitialized,
                                      {"setLimitsMode", "setLimits"}));
  // Not a constant (its cast would be a warning), and within the enumeration's bits, whose loads UBSan checks.
  int outOfRange = 3;
  EXPECT_TRUE(throwsWith<vpException>([&]() { ct.setLimitsMode(static_cast<vpCT::LimitsMode>(outOfRange)); },
                                      vpException::badValue, {"unknown mode 3"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { ct.setConstrainedMapping(nullptr); }, vpException::badValue, {"null pointer"}));
  vpConstrainedJointMapping foreign(other, dt);
  EXPECT_TRUE(throwsWith<vpException>([&]() { ct.setConstrainedMapping(&foreign); }, vpException::badValue,
                                      {"another arm model"}));
  EXPECT_EQ(ct.getLimitsMode(), vpCT::limitsNone);
  ct.setConstrainedMapping(&map);
  ct.setLimitsMode(vpCT::limitsQP);
  std::mt19937 rng(31);
  int constrained = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = randomVector(rng, 7, -1.8, 1.8), dq = randomVector(rng, 7, -0.5, 0.5);
    const Vector6 a = randomVector(rng, 6, -10.0, 10.0);
    Eigen::VectorXd tau(7), tau_plain(7), ddq_twin(7), tau_twin(7);
    ct.compute(q, dq, a, tau);
    plain.compute(q, dq, a, tau_plain);
    const vpConstrainedJointMapping::Status st = twin.compute(q, dq, plain.getJointAcceleration(), ddq_twin, tau_twin);
    constrained += st != vpConstrainedJointMapping::unconstrained ? 1 : 0;
    EXPECT_EQ(tau, tau_twin) << "step " << k;
    EXPECT_EQ(ct.getJointAcceleration(), ddq_twin) << "step " << k;
  }
  EXPECT_GT(constrained, 50);
  EXPECT_EQ(map.getConstrainedSteps(), twin.getConstrainedSteps());
  // Back to the plain mapping, then to the limits-aware scaling.
  ct.setLimitsMode(vpCT::limitsNone);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3), dq = Eigen::VectorXd::Constant(7, 0.1);
  const Vector6 a = Vector6::Constant(9.0);
  Eigen::VectorXd tau(7), tau_plain(7);
  ct.compute(q, dq, a, tau);
  plain.compute(q, dq, a, tau_plain);
  EXPECT_EQ(tau, tau_plain);
  ct.setLimits(1.5 * ones, 6.0 * ones, dt);
  EXPECT_EQ(ct.getLimitsMode(), vpCT::limitsScale);
  ct.compute(q, dq, a, tau);
  EXPECT_LT(ct.getLastScale(), 1.0);
  ct.clearLimits();
  EXPECT_EQ(ct.getLimitsMode(), vpCT::limitsNone);
  ct.setLimitsMode(vpCT::limitsScale);
  EXPECT_EQ(ct.getLimitsMode(), vpCT::limitsScale);
}
