// SPDX-License-Identifier: GPL-3.0-or-later
// The first-order baselines FO (27) and FOFF (28) of vpServoFirstOrderAcceleration, driving ViSP's vpServo velocity
// law (26) through a free-flying camera.
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoFirstOrderAcceleration.h>
#include <visp3/visual_features/vpFeatureThetaU.h>
#include <visp3/visual_features/vpFeatureTranslation.h>
#include <visp3/vs/vpServo.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double dt = 1e-3;        // control period (s)
const double paperGain = 2.35; // lambda = mu of the FO-PBVS (section III)
const TableIScene scene;

// FO-PBVS as the paper sets it up in ViSP: eye-in-hand, current L, lambda = mu = 2.35, a translation then a rotation.
void setUpPaperTask(vpServo &task, vpBasicFeature &translation, vpBasicFeature &rotation)
{
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::CURRENT);
  task.setLambda(paperGain);
  task.setMu(paperGain);
  task.addFeature(translation);
  task.addFeature(rotation);
}

// FO-PBVS with L_s^1.
struct FirstOrderTask {
  FirstOrderTask() : t(vpFeatureTranslationSecondOrder::cdMc), q(vpFeatureQuaternion::cdRc)
  {
    setUpPaperTask(task, t, q);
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
  int outOfRange = 7; // not a constant: the cast of a constant out of the enumeration is a warning
  EXPECT_TRUE(throwsWith<vpException>(
      [&] { fo.setDecayForm(static_cast<vpServoFirstOrderAcceleration::vpDecayForm>(outOfRange), 1.); },
      vpException::badValue, {"unknown form 7"}));
}

namespace
{
// FO-PBVS on ViSP's own features, which take a NaN or infinite pose as it is.
struct VispFeatureTask {
  VispFeatureTask() : t(vpFeatureTranslation::cdMc), tu(vpFeatureThetaU::cdRc) { setUpPaperTask(task, t, tu); }
  void update(const vpHomogeneousMatrix &cdMc)
  {
    t.buildFrom(cdMc);
    tu.buildFrom(cdMc);
  }
  vpFeatureTranslation t;
  vpFeatureThetaU tu;
  vpServo task;
};

enum Law { FO_25, FOFF_25, FO_VISP_26, FOFF_PAPER_26 };

void configure(vpServoFirstOrderAcceleration &fo, Law law)
{
  if (law == FOFF_25 || law == FOFF_PAPER_26)
    fo.setFeedForward(true, dt);
  if (law == FOFF_PAPER_26)
    fo.setDecayForm(vpServoFirstOrderAcceleration::PAPER_DECAY, paperGain);
}

vpColVector call(vpServoFirstOrderAcceleration &fo, Law law, const vpColVector &v_c, double t)
{
  return law == FO_25 || law == FOFF_25 ? fo.computeControlLaw(v_c) : fo.computeControlLaw(v_c, t);
}
} // namespace

// A NaN or infinite pose reaches the task through ViSP's features as a non-finite error: refused (badValue naming the
// error component), and the object unchanged. Before, the NaN became the velocity, FOFF's previous velocity, and the
// paper's e(0) for ever. Each law is checked against an untouched twin on the calls that follow.
TEST(ServoFirstOrderAcceleration, NonFinitePoseIsRefusedAndLeavesTheObjectUnchanged)
{
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Random rng(32);
  const vpHomogeneousMatrix cdMc_1 = rng.pose(0.3, 0.8), cdMc_2 = rng.pose(0.3, 0.8);
  const vpColVector v_c = toVisp(rng.twist(0.1, 0.2));
  for (Law law : {FO_25, FOFF_25, FO_VISP_26, FOFF_PAPER_26}) {
    for (double bad : {nan, inf}) {
      for (bool first : {true, false}) {
        VispFeatureTask T, T_twin;
        vpServoFirstOrderAcceleration fo(T.task), twin(T_twin.task);
        configure(fo, law);
        configure(twin, law);
        vpHomogeneousMatrix cdMc_bad = cdMc_1;
        cdMc_bad[1][3] = bad;
        // The refused call comes first (it would have set the paper's e(0)) or between two valid calls (it would
        // have become FOFF's previous velocity).
        if (!first) {
          T.update(cdMc_1);
          T_twin.update(cdMc_1);
          EXPECT_EQ((call(fo, law, v_c, 0.) - call(twin, law, v_c, 0.)).frobeniusNorm(), 0.);
        }
        const vpColVector v_before = fo.getVelocity(), a_ff_before = fo.getFeedForward();
        T.update(cdMc_bad);
        EXPECT_TRUE(throwsWith<vpException>([&] { call(fo, law, v_c, 0.5 * dt); }, vpException::badValue,
                                            {"vpServoFirstOrderAcceleration::computeControlLaw", "error e[1]"}))
            << "law " << law << ", bad value " << bad;
        EXPECT_EQ((fo.getVelocity() - v_before).frobeniusNorm(), 0.);
        EXPECT_EQ((fo.getFeedForward() - a_ff_before).frobeniusNorm(), 0.);
        const double t0 = first ? 0. : dt;
        for (const vpHomogeneousMatrix &cdMc : {cdMc_1, cdMc_2}) {
          T.update(cdMc);
          T_twin.update(cdMc);
          const double t = cdMc == cdMc_1 ? t0 : t0 + dt;
          const vpColVector a = call(fo, law, v_c, t), a_twin = call(twin, law, v_c, t);
          EXPECT_TRUE(allFinite(a));
          EXPECT_EQ((a - a_twin).frobeniusNorm(), 0.) << "law " << law << ", bad value " << bad;
        }
      }
    }
  }
}

// A finite but enormous twist overflows the Coriolis term: fatalError naming the component, the object unchanged.
TEST(ServoFirstOrderAcceleration, OverflowingOutputIsRefusedAndLeavesTheObjectUnchanged)
{
  Random rng(33);
  const vpHomogeneousMatrix cdMc = rng.pose(0.3, 0.8);
  const vpColVector v_c = toVisp(rng.twist(0.1, 0.2));
  VispFeatureTask T, T_twin;
  vpServoFirstOrderAcceleration fo(T.task), twin(T_twin.task);
  fo.setFeedForward(true, dt);
  twin.setFeedForward(true, dt);
  T.update(cdMc);
  T_twin.update(cdMc);
  EXPECT_EQ((fo.computeControlLaw(v_c) - twin.computeControlLaw(v_c)).frobeniusNorm(), 0.);
  const vpColVector v_huge(6, 1e200);
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.computeControlLaw(v_huge); }, vpException::fatalError,
                                      {"vpServoFirstOrderAcceleration::computeControlLaw", "a[0]", "not finite"}));
  vpColVector v_short(5, 0.), v_nan = v_c;
  v_nan[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.computeControlLaw(v_short); }, vpException::dimensionError,
                                      {"vpServoFirstOrderAcceleration::computeControlLaw", "got 5"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { fo.computeControlLaw(v_nan, 0.); }, vpException::badValue, {"v_c[3]", "nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { fo.computeControlLaw(v_c, -1.); }, vpException::badValue,
                                      {"vpServoFirstOrderAcceleration::computeControlLaw", "t = -1 s"}));
  const vpHomogeneousMatrix cdMc_next = rng.pose(0.3, 0.8);
  T.update(cdMc_next);
  T_twin.update(cdMc_next);
  EXPECT_EQ((fo.computeControlLaw(v_c) - twin.computeControlLaw(v_c)).frobeniusNorm(), 0.);
}
