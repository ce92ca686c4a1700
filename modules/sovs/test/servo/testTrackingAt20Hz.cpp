// SPDX-License-Identifier: GPL-3.0-or-later
// Tracking the paper's desired trajectory (30)-(31) with a free-flying camera and the study's rates: the law at 20 Hz,
// the acceleration held between two laws, the error sampled at 1 kHz over 10 s, noise-free and with the paper's pose
// noise (5 seeds). The SO e-dot estimators of the paper against the two of the issue "Tracking beyond the paper":
// the desired motion given (ERROR_DERIVATIVE_FROM_MOTION), and told nothing (vpPoseFilter + ERROR_DERIVATIVE_OBSERVER).
// Also the observer's error dynamics on a motion that its model holds exactly.
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPoseFilter.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const TableIScene scene;
const double T = 0.05;       // period of the law and of the measurements (s)
const double duration = 10.; // the study's run length (s)
const double sigma_t = 0.005, sigma_r = vpMath::rad(0.5);

// (30)-(31) about the Table I desired pose, as sovs-experiments builds them (vpPaperScene).
vpHomogeneousMatrix bMcd(double t)
{
  return vpPaperScene::trackingPose(scene.bMcd, t);
}

// The twist of c* in c* and its classical acceleration.
void desiredMotion(double t, Vector6 &v, Vector6 &a)
{
  vpColVector v_star, a_star;
  vpPaperScene::trackingMotion(scene.bMcd, t, v_star, a_star);
  v = toEigen(v_star);
  a = toEigen(a_star);
}

// c* t_o and its two derivatives by five-point differences, as the study gives them to L v - s*_dot.
void desiredObjectTranslation(double t, Eigen::Vector3d &s_dot, Eigen::Vector3d &s_ddot)
{
  const double h = 1e-3;
  auto at = [&](double ti) { return translationOf(bMcd(ti).inverse() * scene.bMo); };
  const Eigen::Vector3d m2 = at(t - 2 * h), m1 = at(t - h), s = at(t), p1 = at(t + h), p2 = at(t + 2 * h);
  s_dot = (m2 - 8. * m1 + 8. * p1 - p2) / (12. * h);
  s_ddot = (-m2 + 16. * m1 - 30. * s + 16. * p1 - p2) / (12. * h * h);
}

enum class Edot { FD, LV, LV_SD, OBSERVER, MOTION };

struct Variant {
  std::string name;
  Edot edot;
  bool filter;             // the measured pose goes through vpPoseFilter
  double twist_scale = 1.; // error of the twist that the pose filter predicts with
};

struct Figures {
  double rms_t = 0.; // m
  double rms_r = 0.; // deg
  double tv = 0.;    // total variation of the commanded acceleration per second (sum over the 6 components)
};

Figures runOnce(bool use_cMo, const Variant &var, bool noise, unsigned int seed)
{
  std::mt19937 rng(seed);
  vpFeatureTranslationSecondOrder t(use_cMo ? vpFeatureTranslationSecondOrder::cMo
                                            : vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureTranslationSecondOrder t_star(t.getFeatureTranslationType());
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  t_star.buildFrom(vpHomogeneousMatrix());
  vpServoSecondOrder task;
  task.addFeature(t, t_star);
  task.addFeature(q);
  task.setGains(paperKp, paperKd);
  const vpServoSecondOrder::vpErrorDerivativeType types[] = {
      vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, vpServoSecondOrder::ERROR_DERIVATIVE_LV,
      vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT, vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER,
      vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION};
  task.setErrorDerivative(types[static_cast<int>(var.edot)], T);
  vpPoseFilter filter;

  FreeFlyingCamera camera(bMcd(0.)); // on the trajectory, at rest
  Figures f;
  Vector6 a_prev = Vector6::Zero();
  double sum_t2 = 0., sum_r2 = 0.;
  unsigned int n = 0;
  const unsigned int periods = static_cast<unsigned int>(duration / T + 0.5), substeps = 50;
  for (unsigned int k = 0; k < periods; ++k) {
    const double time = k * T;
    const vpHomogeneousMatrix bMc_meas = noise ? vpPaperScene::noisyPose(camera.wMc, sigma_t, sigma_r, rng) : camera.wMc;
    vpHomogeneousMatrix cMo = bMc_meas.inverse() * scene.bMo;
    if (var.filter)
      cMo = filter.correct(cMo);
    const vpHomogeneousMatrix cdMo = bMcd(time).inverse() * scene.bMo;
    const vpHomogeneousMatrix cdMc = cdMo * cMo.inverse();
    if (use_cMo) {
      t.buildFrom(cMo);
      t_star.buildFrom(cdMo);
    } else {
      t.buildFrom(cdMc);
    }
    q.buildFrom(cdMc);
    if (var.edot == Edot::LV_SD && use_cMo) {
      Eigen::Vector3d sd_dot, sd_ddot;
      desiredObjectTranslation(time, sd_dot, sd_ddot);
      Vector6 rate = Vector6::Zero(), acc = Vector6::Zero();
      rate.head<3>() = sd_dot;
      acc.head<3>() = sd_ddot;
      task.setDesiredFeatureRate(toVisp(rate));
      task.setDesiredFeatureAcceleration(toVisp(acc));
    }
    if (var.edot == Edot::MOTION) {
      Vector6 v_star, a_star;
      desiredMotion(time, v_star, a_star);
      task.setDesiredCameraMotion(toVisp(v_star), toVisp(a_star));
    }
    const Vector6 a = toEigen(task.computeControlLaw(toVisp(camera.v)));
    if (var.filter)
      filter.predict(toVisp(Vector6(var.twist_scale * camera.v)), toVisp(a), T);
    if (k > 0)
      f.tv += (a - a_prev).cwiseAbs().sum();
    a_prev = a;
    for (unsigned int i = 1; i <= substeps; ++i) {
      camera.step(a, T / substeps, 2);
      const vpHomogeneousMatrix e = bMcd(time + i * T / substeps).inverse() * camera.wMc;
      const double et = translationOf(e).norm(), er = vpMath::deg(vpThetaUVector(e.getRotationMatrix()).getTheta());
      sum_t2 += et * et;
      sum_r2 += er * er;
      ++n;
    }
  }
  f.rms_t = std::sqrt(sum_t2 / n);
  f.rms_r = std::sqrt(sum_r2 / n);
  f.tv /= duration;
  return f;
}

// Noise-free once; noisy as the mean over seeds 1 to 5, as the study's claims are.
struct Row {
  Figures clean, noisy;
};

Row measure(bool use_cMo, const Variant &var)
{
  Row r;
  r.clean = runOnce(use_cMo, var, false, 1);
  for (unsigned int seed = 1; seed <= 5; ++seed) {
    const Figures f = runOnce(use_cMo, var, true, seed);
    r.noisy.rms_t += f.rms_t / 5.;
    r.noisy.rms_r += f.rms_r / 5.;
    r.noisy.tv += f.tv / 5.;
  }
  std::printf("%s %-22s noise-free %6.2f mm %5.2f deg TV %6.1f | noisy %6.2f mm %5.2f deg TV %6.1f\n",
              use_cMo ? "L_s^2" : "L_s^1", var.name.c_str(), 1e3 * r.clean.rms_t, r.clean.rms_r, r.clean.tv,
              1e3 * r.noisy.rms_t, r.noisy.rms_r, r.noisy.tv);
  return r;
}
} // namespace

// The table on this free-flying camera (the paper's gains, the defaults of the pose filter and the observer).
// Told nothing about the trajectory, the pose filter with the observer tracks better than the finite difference,
// noise-free and noisy, with a commanded acceleration smoother than L v - s*_dot's (which is given s*_dot); with the
// desired motion given, the error drops to the study's targets of 2 mm / 0.2 deg noise-free, 4 mm / 0.4 deg noisy.
TEST(TrackingAt20Hz, ObserverAndDesiredMotion)
{
  const Row fd = measure(true, {"finite difference", Edot::FD, false});
  const Row lv = measure(true, {"L v", Edot::LV, false});
  const Row lv_sd = measure(true, {"L v - s*_dot", Edot::LV_SD, false});
  const Row obs = measure(true, {"observer", Edot::OBSERVER, false});
  const Row filt_obs = measure(true, {"pose filter + observer", Edot::OBSERVER, true});
  const Row motion = measure(true, {"desired motion", Edot::MOTION, false});
  const Row filt_motion = measure(true, {"pose filter + motion", Edot::MOTION, true});

  EXPECT_LT(filt_obs.clean.rms_t, fd.clean.rms_t);
  EXPECT_LT(filt_obs.noisy.rms_t, fd.noisy.rms_t);
  EXPECT_LT(filt_obs.noisy.rms_r, fd.noisy.rms_r);
  EXPECT_LT(filt_obs.noisy.tv, lv_sd.noisy.tv);
  EXPECT_LT(filt_obs.noisy.rms_t, lv.noisy.rms_t);
  // Without the pose filter the observer passes the pose noise to the command.
  EXPECT_GT(obs.noisy.tv, 10. * filt_obs.noisy.tv);

  EXPECT_LT(motion.clean.rms_t, 2e-3);
  EXPECT_LT(motion.clean.rms_r, 0.2);
  EXPECT_LT(motion.noisy.rms_t, 4e-3);
  EXPECT_LT(motion.noisy.rms_r, 0.4);
  EXPECT_LT(motion.noisy.tv, 1.2 * lv_sd.noisy.tv);
  EXPECT_LT(filt_motion.noisy.rms_t, motion.noisy.rms_t);
}

// L_s^1, whose s* = 0 tells nothing about the trajectory, tracks with the desired motion or the observer as well.
TEST(TrackingAt20Hz, DesiredFrameTranslationFeature)
{
  const Row lv = measure(false, {"L v", Edot::LV, false});
  const Row motion = measure(false, {"desired motion", Edot::MOTION, false});
  const Row filt_obs = measure(false, {"pose filter + observer", Edot::OBSERVER, true});
  EXPECT_LT(motion.clean.rms_t, 2e-3);
  EXPECT_LT(motion.noisy.rms_t, 4e-3);
  EXPECT_LT(filt_obs.noisy.rms_t, 0.25 * lv.noisy.rms_t);
}

// The pose filter predicts with a twist 5 % too large or too small (a calibration error): the tracking stays better
// than the finite difference's.
TEST(TrackingAt20Hz, TwistErrorInThePoseFilter)
{
  const Row fd = measure(true, {"finite difference", Edot::FD, false});
  for (double scale : {0.95, 1.05}) {
    const Row r = measure(
        true, {"filter (twist x" + std::to_string(scale).substr(0, 4) + ") + obs", Edot::OBSERVER, true, scale});
    EXPECT_LT(r.noisy.rms_t, fd.noisy.rms_t) << scale;
  }
}
