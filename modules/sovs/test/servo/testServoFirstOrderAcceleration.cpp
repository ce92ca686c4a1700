// SPDX-License-Identifier: GPL-3.0-or-later
// The first-order baselines FO (27) and FOFF (28) of vpServoFirstOrderAcceleration, driving ViSP's vpServo velocity
// law (26) through a free-flying camera.
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoFirstOrderAcceleration.h>
#include <visp3/vs/vpServo.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double dt = 1e-3;        // control period (s)
const double paperGain = 2.35; // lambda = mu of the FO-PBVS (section III)
const TableIScene scene;

// FO-PBVS with L_s^1 as the paper sets it up in ViSP: eye-in-hand, current L, lambda = mu = 2.35.
struct FirstOrderTask {
  FirstOrderTask() : t(vpFeatureTranslationSecondOrder::cdMc), q(vpFeatureQuaternion::cdRc)
  {
    task.setServo(vpServo::EYEINHAND_CAMERA);
    task.setInteractionMatrixType(vpServo::CURRENT);
    task.setLambda(paperGain);
    task.setMu(paperGain);
    task.addFeature(t);
    task.addFeature(q);
  }
  void update(const vpHomogeneousMatrix &bMc)
  {
    const vpHomogeneousMatrix cdMc = scene.bMcd.inverse() * bMc;
    t.buildFrom(cdMc);
    q.buildFrom(cdMc);
  }
  vpFeatureTranslationSecondOrder t;
  vpFeatureQuaternion q;
  vpServo task;
};

struct Outcome {
  double final_error = 0.;
  double v0 = -1.;           // |v| of the velocity law at t = 0
  double tracking = 0.;      // max |v_c - v_law| over the run, relative to max |v_law|
  double converged_at = -1.; // first time |e| < 1e-3
};

Outcome run(double gamma, bool feedforward, double duration)
{
  FirstOrderTask T;
  vpServoFirstOrderAcceleration fo(T.task, gamma);
  if (feedforward)
    fo.setFeedForward(true, dt);
  FreeFlyingCamera camera(scene.bMc0);
  Outcome r;
  double max_law = 0., max_gap = 0.;
  const unsigned int steps = static_cast<unsigned int>(duration / dt + 0.5);
  for (unsigned int k = 0; k <= steps; ++k) {
    T.update(camera.wMc);
    // The law at t is compared with the twist the camera has when it is computed.
    const vpColVector a = fo.computeControlLaw(toVisp(camera.v), k * dt);
    const Vector6 v_law = toEigen(fo.getVelocity());
    if (k == 0)
      r.v0 = v_law.norm();
    max_law = std::max(max_law, v_law.norm());
    max_gap = std::max(max_gap, (camera.v - v_law).norm());
    r.final_error = T.task.getError().frobeniusNorm();
    if (r.converged_at < 0. && r.final_error < 1e-3)
      r.converged_at = k * dt;
    camera.step(toEigen(a), dt);
  }
  r.tracking = max_gap / max_law;
  return r;
}
} // namespace

// FO with gamma = 8 (the paper's value): the error decays like (26), exp(-2.35 t) slowed by the 1/8 s velocity
// filter; after 8 s it is below 1e-5.
TEST(ServoFirstOrderAcceleration, FoConverges)
{
  const Outcome r = run(8., false, 8.);
  std::printf("FO   (gamma 8): |e| < 1e-3 after %.3f s, |e(8 s)| = %.2e, v(0) = %.1e\n", r.converged_at, r.final_error,
              r.v0);
  EXPECT_LT(r.final_error, 1e-5);
  // ViSP's computeControlLaw(t) puts the gain on the e(0) term: v(0) = -lambda L^+ (e(0) - e(0)) = 0.
  EXPECT_LT(r.v0, 1e-12);
}

TEST(ServoFirstOrderAcceleration, FoffConverges)
{
  const Outcome r = run(8., true, 8.);
  std::printf("FOFF (gamma 8): |e| < 1e-3 after %.3f s, |e(8 s)| = %.2e\n", r.converged_at, r.final_error);
  EXPECT_LT(r.final_error, 1e-5);
  EXPECT_LT(r.v0, 1e-12);
}

// With gamma large the twist follows the FO velocity: the lag is about |v_dot| / gamma. (26) starts from 0 at the rate
// lambda mu |L^+ e(0)|, about 6 1/s times its peak, so gamma = 500 1/s lags by about 1.2 % of the peak; the paper's
// gamma = 8 lags by tens of percent.
TEST(ServoFirstOrderAcceleration, LargeGammaFollowsTheVelocityLaw)
{
  const Outcome fast = run(500., false, 3.);
  const Outcome slow = run(8., false, 3.);
  std::printf("max |v_c - v_FO| / max |v_FO|: gamma 500 %.2f %%, gamma 8 %.1f %%\n", 100. * fast.tracking,
              100. * slow.tracking);
  EXPECT_LT(fast.tracking, 0.02);
  EXPECT_GT(slow.tracking, 0.1);
}

// The returned value is a classical acceleration: adding [v_c x w_c; 0] must give the twist rate of (27)/(28) exactly.
TEST(ServoFirstOrderAcceleration, AccelerationRealisesTheTwistRate)
{
  Random rng(31);
  for (bool feedforward : {false, true}) {
    FirstOrderTask T;
    const double gamma = 8.;
    vpServoFirstOrderAcceleration fo(T.task, gamma);
    if (feedforward)
      fo.setFeedForward(true, dt);
    Vector6 v_prev = Vector6::Zero();
    for (unsigned int k = 0; k < 20; ++k) {
      T.update(scene.bMc0 * rng.pose(0.1, 0.2));
      const Vector6 v_c = rng.twist(0.5, 1.);
      const Vector6 a = toEigen(fo.computeControlLaw(toVisp(v_c), 0.1 * k));
      const Vector6 v = toEigen(fo.getVelocity());
      Vector6 a_ff = Vector6::Zero();
      if (feedforward && k > 0)
        a_ff = (v - v_prev) / dt;
      v_prev = v;
      const Vector6 expected_rate = a_ff + gamma * (v - v_c);
      const double scale = 1. + expected_rate.norm();
      EXPECT_LT((twistRate(v_c, a) - expected_rate).norm(), 1e-12 * scale) << "call " << k;
      EXPECT_LT((toEigen(fo.getFeedForward()) - a_ff).norm(), 1e-9 * (1. + a_ff.norm())) << "call " << k;

      // The free-flying camera given a for a short time acquires that twist rate (to O(h) = 1e-7 relative).
      FreeFlyingCamera camera(scene.bMc0, v_c);
      const double h = 1e-7;
      camera.step(a, h, 1);
      EXPECT_LT(((camera.v - v_c) / h - expected_rate).norm(), 1e-5 * scale) << "call " << k;
    }
  }
}

namespace
{
// Largest distance of e(t) from the line through e(0), relative to |e(0)|, over a velocity-level run of (26) with
// L_s^2 (s = (c t_o, q of c*Rc)) from Table I. The camera realises the law's twist exactly; each step uses the twist
// of the law at the middle of the step (midpoint rule, second order), so that the integration itself leaves the line
// by O(dt^2) only.
double worstDistanceFromTheLine(vpServoFirstOrderAcceleration::vpDecayForm form)
{
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo), t_star(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::CURRENT);
  task.setLambda(paperGain);
  task.setMu(paperGain);
  t_star.buildFrom(scene.bMcd.inverse() * scene.bMo);
  task.addFeature(t, t_star);
  task.addFeature(q);
  vpServoFirstOrderAcceleration fo(task, 8.);
  fo.setDecayForm(form, paperGain);
  auto law = [&](const vpHomogeneousMatrix &bMc, double time) {
    t.buildFrom(bMc.inverse() * scene.bMo);
    q.buildFrom(scene.bMcd.inverse() * bMc);
    fo.computeControlLaw(vpColVector(6, 0.), time);
    return fo.getVelocity();
  };
  const double h = 1e-3;
  vpHomogeneousMatrix bMc = scene.bMc0;
  law(bMc, 0.);
  const vpColVector e0 = task.getError();
  const vpColVector u0 = e0 / e0.frobeniusNorm();
  double worst = 0.;
  for (unsigned int k = 0; k < 3000; ++k) {
    const double time = k * h;
    const vpHomogeneousMatrix mid = bMc * vpExponentialMap::direct(law(bMc, time), 0.5 * h);
    bMc = bMc * vpExponentialMap::direct(law(mid, time + 0.5 * h), h);
    law(bMc, time + h);
    const vpColVector e = task.getError();
    const vpColVector off = e - (e.t() * u0) * u0;
    worst = std::max(worst, off.frobeniusNorm() / e0.frobeniusNorm());
  }
  return worst;
}
} // namespace

// The paper's (26) keeps the error on the straight line from e(0) in feature space; ViSP's form, whose e(0) term is
// frozen at the initial pseudo-inverse, leaves it when L_s^2 changes along the motion. Measured over 3 s at 1 ms:
// 8e-8 (the midpoint rule's O(dt^2)) against 8e-2.
TEST(ServoFirstOrderAcceleration, PaperDecayKeepsTheErrorOnTheLine)
{
  const double paper = worstDistanceFromTheLine(vpServoFirstOrderAcceleration::PAPER_DECAY);
  const double visp = worstDistanceFromTheLine(vpServoFirstOrderAcceleration::VISP_DECAY);
  std::printf("largest distance of e(t) from the line through e(0), relative to |e(0)|: paper %.2e, ViSP %.2e\n", paper,
              visp);
  EXPECT_LT(paper, 1e-6);
  EXPECT_GT(visp, 1e-2);
}

TEST(ServoFirstOrderAcceleration, DecayFormRejectsBadValues)
{
  FirstOrderTask T;
  vpServoFirstOrderAcceleration fo(T.task, 8.);
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.setDecayForm(vpServoFirstOrderAcceleration::PAPER_DECAY, -1.); },
                                      vpException::badValue, {"mu = -1"}));
  EXPECT_TRUE(throwsWith<vpException>(
      [&] { fo.setDecayForm(static_cast<vpServoFirstOrderAcceleration::vpDecayForm>(7), 1.); }, vpException::badValue,
      {"unknown form 7"}));
}
