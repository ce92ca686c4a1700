// SPDX-License-Identifier: GPL-3.0-or-later
// vpPBVSVelocityController with its pose filter, on a camera that realises the velocity commands, at 20 Hz with the
// paper's pose noise: the filtered law holds the goal closer and commands a smoother velocity, for both laws, and a
// lost measurement resets the filter without a jump.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <visp3/sovs/vpConstrainedVelocityCommand.h>
#include <visp3/sovs/vpPBVSVelocityController.h>

#include "../sovsTestArms.h"
#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
using sovs_test::StoredArm;
double inf()
{
  return std::numeric_limits<double>::infinity();
}
const double T = 0.05;
const vpHomogeneousMatrix cdMo(0., 0., 0.5, 0., 0., 0.);

struct Result {
  double rms_t = 0.;  // camera position error over the last 5 s (m)
  double v_tv = 0.;   // total variation of the velocity command per second
  double v_jump = 0.; // largest change of the command at the return of the measurement
};

Result run(vpPBVSVelocityController::vpLawType law, bool filtered, unsigned int seed, bool lose = false)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0., 1.);
  vpPBVSVelocityController servo(law, vpPBVSVelocityController::TRANSLATION_CMO, cdMo);
  servo.setGains(law == vpPBVSVelocityController::FIRST_ORDER ? 2.35 : paperKp, paperKd);
  servo.setPoseFilter(filtered);
  // The camera starts 5 cm and 5 deg from the goal; the object is the world frame.
  vpHomogeneousMatrix wMc = cdMo.inverse() * vpHomogeneousMatrix(0.03, -0.04, 0.02, 0.05, -0.05, 0.06);
  vpColVector v(6, 0.), v_prev(6, 0.);
  Result r;
  double sum = 0.;
  unsigned int samples = 0;
  for (unsigned int k = 0; k < 200; ++k) {
    const double t = k * T;
    Vector6 dr = Vector6::Zero();
    for (int i = 3; i < 6; ++i)
      dr[i] = vpMath::rad(0.5) * n(rng);
    vpHomogeneousMatrix wMc_meas = wMc * expTwist(dr, 1.);
    for (unsigned int i = 0; i < 3; ++i)
      wMc_meas[i][3] += 0.005 * n(rng);
    const bool lost = lose && t >= 4. && t < 5.;
    v = lost ? servo.updateWithoutMeasurement(T) : servo.update(wMc_meas.inverse(), v, T);
    if (k > 0)
      r.v_tv += (toEigen(v) - toEigen(v_prev)).cwiseAbs().sum() / 10.;
    if (lose && std::fabs(t - 5.) < 1e-9)
      r.v_jump = (toEigen(v) - toEigen(v_prev)).cwiseAbs().maxCoeff();
    v_prev = v;
    wMc = wMc * expTwist(toEigen(v), T);
    if (t >= 5.) {
      sum += translationOf(cdMo * wMc).squaredNorm();
      ++samples;
    }
  }
  r.rms_t = std::sqrt(sum / samples);
  return r;
}
} // namespace

TEST(PBVSVelocityController, PoseFilterReducesTheNoiseOfBothLaws)
{
  for (vpPBVSVelocityController::vpLawType law :
       {vpPBVSVelocityController::FIRST_ORDER, vpPBVSVelocityController::SECOND_ORDER}) {
    Result raw, filt;
    for (unsigned int seed = 1; seed <= 5; ++seed) {
      const Result a = run(law, false, seed), b = run(law, true, seed);
      raw.rms_t += a.rms_t / 5.;
      raw.v_tv += a.v_tv / 5.;
      filt.rms_t += b.rms_t / 5.;
      filt.v_tv += b.v_tv / 5.;
    }
    const char *name = law == vpPBVSVelocityController::FIRST_ORDER ? "FO" : "SO";
    std::printf("%s at the goal, 20 Hz, paper's noise: RMS %.2f mm, command TV %.3f without the pose filter; %.2f mm, "
                "%.3f with it\n",
                name, 1e3 * raw.rms_t, raw.v_tv, 1e3 * filt.rms_t, filt.v_tv);
    EXPECT_LT(filt.rms_t, 0.5 * raw.rms_t) << name;
    EXPECT_LT(filt.v_tv, 0.5 * raw.v_tv) << name;
  }
}

TEST(PBVSVelocityController, LostMeasurementResetsThePoseFilter)
{
  // 1 s without measurement: the command brakes, the filter restarts from the first pose after the gap, and the law
  // resumes from the braked command without a spike (the observer and finite difference restart too).
  const Result r = run(vpPBVSVelocityController::SECOND_ORDER, true, 7, true);
  std::printf("SO with the pose filter after a 1 s loss: RMS %.2f mm over [5, 10] s, largest command change at the "
              "return %.3f\n",
              1e3 * r.rms_t, r.v_jump);
  EXPECT_TRUE(std::isfinite(r.rms_t));
  // A step of the noise through the damping alone would move the command by about kd sigma_t = 0.03 m/s.
  EXPECT_LT(r.v_jump, 0.01);
}

// A failed update() keeps the command, error and acceleration of the last successful one and restarts the pose filter
// and the SO law's e-dot estimator (the documented reset): the next update then gives exactly what a twin gives after
// the same restart.
TEST(PBVSVelocityController, FailedUpdateKeepsTheCommandAndRestartsTheEstimators)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const vpHomogeneousMatrix wMc_0 = cdMo.inverse() * vpHomogeneousMatrix(0.03, -0.04, 0.02, 0.05, -0.05, 0.06);
  vpColVector v_meas(6, 0.);
  v_meas[0] = 0.01;
  v_meas[4] = -0.02;
  vpHomogeneousMatrix not_rotation = wMc_0.inverse();
  not_rotation[0][0] *= 1.5;
  for (vpPBVSVelocityController::vpLawType law :
       {vpPBVSVelocityController::FIRST_ORDER, vpPBVSVelocityController::SECOND_ORDER}) {
    for (int failing = 0; failing < 3; ++failing) {
      if (failing == 2 && law == vpPBVSVelocityController::FIRST_ORDER)
        continue; // the FO law does not read the measured twist
      vpPBVSVelocityController A(law, vpPBVSVelocityController::TRANSLATION_CMO, cdMo),
          B(law, vpPBVSVelocityController::TRANSLATION_CMO, cdMo);
      for (vpPBVSVelocityController *c : {&A, &B}) {
        c->setGains(law == vpPBVSVelocityController::FIRST_ORDER ? 2.35 : paperKp, paperKd);
        c->setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, T);
        c->setPoseFilter(true);
      }
      vpHomogeneousMatrix wMc = wMc_0;
      for (int k = 0; k < 3; ++k) {
        A.update(wMc.inverse(), v_meas, T);
        B.update(wMc.inverse(), v_meas, T);
        wMc = wMc * vpExponentialMap::direct(A.getVelocity(), T);
      }
      vpColVector v_nan = v_meas;
      v_nan[2] = nan;
      if (failing == 0)
        EXPECT_TRUE(throwsWith<vpException>([&] { A.update(not_rotation, v_meas, T); }, vpException::badValue,
                                            {"not a rotation"}));
      else if (failing == 1)
        EXPECT_TRUE(throwsWith<vpException>([&] { A.update(wMc.inverse(), v_meas, -T); }, vpException::badValue,
                                            {"vpPBVSVelocityController::update", "dt = -0.05"}));
      else
        EXPECT_TRUE(throwsWith<vpException>([&] { A.update(wMc.inverse(), v_nan, T); }, vpException::badValue,
                                            {"v[2]", "nan"}));
      EXPECT_EQ((A.getVelocity() - B.getVelocity()).frobeniusNorm(), 0.) << "law " << law << ", case " << failing;
      EXPECT_EQ((A.getError() - B.getError()).frobeniusNorm(), 0.);
      EXPECT_EQ((A.getAcceleration() - B.getAcceleration()).frobeniusNorm(), 0.);
      EXPECT_EQ(A.isBraking(), B.isBraking());
      if (failing != 1) { // a refused dt is checked first and restarts nothing
        B.setPoseFilter(true);
        B.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, T);
      }
      for (int k = 0; k < 2; ++k) {
        const vpColVector &v_A = A.update(wMc.inverse(), v_meas, T);
        const vpColVector &v_B = B.update(wMc.inverse(), v_meas, T);
        EXPECT_TRUE(allFinite(v_A));
        EXPECT_EQ((v_A - v_B).frobeniusNorm(), 0.) << "law " << law << ", case " << failing;
        wMc = wMc * vpExponentialMap::direct(v_A, T);
      }
    }
  }
}

// With no row active, the joint velocity output is J^+ v and the camera-velocity outputs are bit for bit those of a
// controller without it.
TEST(PBVSVelocityController, JointVelocityOutputIsThePseudoInverseWhenNoRowActs)
{
  for (vpPBVSVelocityController::vpLawType law :
       {vpPBVSVelocityController::FIRST_ORDER, vpPBVSVelocityController::SECOND_ORDER}) {
    FreeCameraArm arm;
    vpConstrainedVelocityCommand command(arm, T);
    vpPBVSVelocityController A(law, vpPBVSVelocityController::TRANSLATION_CMO, cdMo),
        B(law, vpPBVSVelocityController::TRANSLATION_CMO, cdMo);
    for (vpPBVSVelocityController *c : {&A, &B})
      c->setGains(law == vpPBVSVelocityController::FIRST_ORDER ? 2.35 : paperKp, paperKd);
    A.setConstrainedCommand(&command);
    vpHomogeneousMatrix wMc = cdMo.inverse() * vpHomogeneousMatrix(0.03, -0.04, 0.02, 0.05, -0.05, 0.06);
    vpColVector v_meas(6, 0.);
    const vpColVector q(6, 0.);
    for (int k = 0; k < 60; ++k) {
      arm.fMc = wMc;
      const vpColVector v_A = A.update(wMc.inverse(), v_meas, T), v_B = B.update(wMc.inverse(), v_meas, T);
      ASSERT_EQ((v_A - v_B).frobeniusNorm(), 0.) << "law " << law << " step " << k;
      const vpColVector dq = A.computeJointVelocity(q);
      EXPECT_EQ(command.getStatus(), vpConstrainedJointMapping::unconstrained);
      EXPECT_LE((toEigen(dq) - toEigen(v_A)).cwiseAbs().maxCoeff(), 1e-9) << "law " << law << " step " << k;
      EXPECT_EQ(A.getJointVelocity(), dq);
      wMc = wMc * expTwist(toEigen(dq), T);
      v_meas = dq;
    }
    EXPECT_LT(translationOf(cdMo * wMc).norm(), 5e-3) << "law " << law; // the servo converges
  }
}

// A joint speed limit far below the law's demand: every joint command within it, and the SO law integrates on from
// the twist the command realises, so that its own command stays near the limit instead of running away from it, and
// the servo still converges.
TEST(PBVSVelocityController, ConstrainedJointVelocityKeepsTheLimitsAndTheSOLawFromWindingUp)
{
  const double limit = 0.02; // m/s and rad/s
  FreeCameraArm arm;
  vpConstrainedVelocityCommand command(arm, T);
  command.setJointLimits(Eigen::VectorXd::Constant(6, -inf()), Eigen::VectorXd::Constant(6, inf()),
                         Eigen::VectorXd::Constant(6, limit));
  vpPBVSVelocityController servo(vpPBVSVelocityController::SECOND_ORDER, vpPBVSVelocityController::TRANSLATION_CMO,
                                 cdMo);
  servo.setGains(4.5, 2. * std::sqrt(4.5));
  servo.setConstrainedCommand(&command);
  vpHomogeneousMatrix wMc = cdMo.inverse() * vpHomogeneousMatrix(0.1, -0.05, 0.05, 0.05, -0.05, 0.1);
  vpColVector v_meas(6, 0.);
  const vpColVector q(6, 0.);
  double law_peak = 0.;
  for (int k = 0; k < 600; ++k) { // 30 s
    arm.fMc = wMc;
    servo.update(wMc.inverse(), v_meas, T);
    law_peak = std::max(law_peak, toEigen(servo.getVelocity()).cwiseAbs().maxCoeff());
    const vpColVector dq = servo.computeJointVelocity(q);
    ASSERT_LE(toEigen(dq).cwiseAbs().maxCoeff(), limit + 1e-9) << "step " << k;
    wMc = wMc * expTwist(toEigen(dq), T);
    v_meas = dq;
  }
  EXPECT_GT(command.getConstrainedSteps(), 50u);
  // One period of the law's acceleration beyond the limit at most (about kp e T = 4.5 * 0.12 * 0.05 = 0.03 m/s).
  EXPECT_LT(law_peak, limit + 0.05);
  EXPECT_LT(translationOf(cdMo * wMc).norm(), 1e-3);
}

TEST(PBVSVelocityController, JointVelocityOutputRefusesBadInputsUnchanged)
{
  vpPBVSVelocityController servo(vpPBVSVelocityController::FIRST_ORDER, vpPBVSVelocityController::TRANSLATION_CMO,
                                 cdMo);
  servo.setGains(1.);
  const vpColVector q(6, 0.);
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.computeJointVelocity(q); }, vpException::notInitialized,
                                      {"vpPBVSVelocityController::computeJointVelocity", "setConstrainedCommand"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.setJointVelocity(q); }, vpException::notInitialized,
                                      {"vpPBVSVelocityController::setJointVelocity", "setConstrainedCommand"}));
  FreeCameraArm arm;
  vpConstrainedVelocityCommand command(arm, T);
  servo.setConstrainedCommand(&command);
  EXPECT_EQ(servo.getConstrainedCommand(), &command);
  EXPECT_EQ(servo.getJointVelocity().size(), 6u);
  servo.update(vpHomogeneousMatrix(0.01, 0., 0.5, 0., 0., 0.), vpColVector(6, 0.), T);
  const vpColVector good = servo.computeJointVelocity(q);
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.computeJointVelocity(vpColVector(7, 0.)); },
                                      vpException::dimensionError,
                                      {"vpPBVSVelocityController::computeJointVelocity", "q has size 7"}));
  vpColVector q_nan = q;
  q_nan[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.computeJointVelocity(q_nan); }, vpException::badValue,
                                      {"vpPBVSVelocityController::computeJointVelocity", "q[1] = nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.computeJointVelocity(q, vpColVector(5, 0.)); },
                                      vpException::dimensionError,
                                      {"vpPBVSVelocityController::computeJointVelocity", "v has 5 values"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.setJointVelocity(vpColVector(5, 0.)); }, vpException::dimensionError,
                                      {"dq has 5 values", "6 joints"}));
  vpColVector dq_inf(6, 0.);
  dq_inf[4] = inf();
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.setJointVelocity(dq_inf); }, vpException::badValue,
                                      {"vpPBVSVelocityController::setJointVelocity", "dq[4] = inf"}));
  EXPECT_EQ(servo.getJointVelocity(), good);
  // The previous joint command is as it was: the same inputs give the same command.
  servo.setJointVelocity(vpColVector(6, 0.));
  EXPECT_EQ(servo.computeJointVelocity(q), good);
  // A null pointer disables the output.
  servo.setConstrainedCommand(nullptr);
  EXPECT_TRUE(throwsWith<vpException>([&] { servo.computeJointVelocity(q); }, vpException::notInitialized,
                                      {"setConstrainedCommand"}));
}

// A twist sent other than the law's (saturated by the caller): the SO law integrates on from the sent one.
TEST(PBVSVelocityController, SOLawIntegratesOnFromTheTwistSent)
{
  FreeCameraArm arm_A, arm_B;
  vpConstrainedVelocityCommand command_A(arm_A, T), command_B(arm_B, T);
  vpPBVSVelocityController A(vpPBVSVelocityController::SECOND_ORDER, vpPBVSVelocityController::TRANSLATION_CMO, cdMo),
      B(vpPBVSVelocityController::SECOND_ORDER, vpPBVSVelocityController::TRANSLATION_CMO, cdMo);
  A.setConstrainedCommand(&command_A);
  B.setConstrainedCommand(&command_B);
  const vpHomogeneousMatrix cMo = (cdMo.inverse() * vpHomogeneousMatrix(0.1, -0.05, 0.05, 0.05, -0.05, 0.1)).inverse();
  const vpColVector q(6, 0.), v_meas(6, 0.);
  for (vpPBVSVelocityController *c : {&A, &B}) {
    c->setGains(4.5, 2. * std::sqrt(4.5));
    for (int k = 0; k < 3; ++k)
      c->update(cMo, v_meas, T);
  }
  const vpColVector v_law = A.getVelocity();
  ASSERT_GT(v_law.frobeniusNorm(), 0.05);
  const vpColVector half = 0.5 * v_law;
  const vpColVector dq_A = A.computeJointVelocity(q, half), dq_B = B.computeJointVelocity(q);
  EXPECT_LE((toEigen(dq_A) - toEigen(half)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((toEigen(dq_B) - toEigen(v_law)).cwiseAbs().maxCoeff(), 1e-9);
  A.update(cMo, v_meas, T);
  B.update(cMo, v_meas, T);
  // The same acceleration integrated from half the twist: the commands differ by about that half.
  EXPECT_LT((toEigen(A.getVelocity()) - toEigen(B.getVelocity()) + toEigen(half)).norm(), 0.1 * half.frobeniusNorm());
}
