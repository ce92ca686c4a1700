// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's section IV with the camera in the loop: at 20 Hz the tag is rendered from the true camera pose,
// detected, its pose estimated, and vpPBVSVelocityController turns it into a camera velocity for the robot (ViSP's
// free-flying vpSimulatorCamera, or the simulated Gen3 behind its own velocity controller). Checked: convergence from
// the Table II start with the tag kept in view, and a smooth stop and restart when the tag disappears for 1 s.
#include "addressSanitizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpPBVSVelocityController.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/tag_pose/vpTagPoseEstimator.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

namespace
{
#if defined(SOVS_ADDRESS_SANITIZER)
const bool underSanitizer = true;
#else
const bool underSanitizer = false;
#endif

const double servoPeriod = 0.05;   // in [s]: the paper's 20 Hz camera
const double physicsPeriod = 1e-3; // in [s]: 50 Gen3 steps per image
// in [m]: at the Table II start the tag centre is 63 px above the bottom edge; 0.025 m keeps it fully in view.
const double tagSize = 0.025;
const double maxPositionError = 2e-3;             // in [m]
const double maxRotationError = vpMath::rad(0.5); // in [rad]

enum class Robot { FreeCamera, Gen3 };
enum class Law { FO, SOfd, SOLv };
enum class Feature { L1, L2 };

const vpHomogeneousMatrix bMo = vpPaperScene::tableII_bMo();
const vpHomogeneousMatrix bMc0 = vpPaperScene::tableII_bMc0();
const vpHomogeneousMatrix bMcd = vpPaperScene::tableII_bMcd();
// The paper's marker has z out of its face, the rendered tag z into it: a half turn about x.
const vpHomogeneousMatrix oMtag(0., 0., 0., M_PI, 0., 0.);

std::string name(Robot r)
{
  return r == Robot::Gen3 ? "gen3" : "camera";
}
std::string name(Law l)
{
  return l == Law::FO ? "FO" : (l == Law::SOfd ? "SO-fd" : "SO-Lv");
}
std::string name(Feature f)
{
  return f == Feature::L1 ? "L1" : "L2";
}

// The camera pose in the robot's reference frame, through the vpRobot interface: (x, y, z) and vpRxyzVector angles.
vpHomogeneousMatrix get_fMc(vpRobot &robot)
{
  vpColVector p;
  robot.getPosition(vpRobot::REFERENCE_FRAME, p);
  return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]), vpRotationMatrix(vpRxyzVector(p[3], p[4], p[5])));
}

// The Gen3 behind its velocity controller at the Table II start, each setVelocity() advancing one servo period.
std::unique_ptr<vpSimulatorMujocoArm> makeGen3()
{
  std::unique_ptr<vpSimulatorMujocoArm> arm(new vpSimulatorMujocoArm(vpArmDescription::gen3()));
  arm->setTimeStep(physicsPeriod);
  arm->setVelocityLimits(arm->getModel().getNumeric(vpArmDescription::gen3().hard_velocity_limits));
  arm->setCameraPose(bMc0, arm->getModel().getKeyframe(vpArmDescription::gen3().home_keyframe));
  arm->setSamplingTime(servoPeriod);
  return arm;
}

// ViSP's free-flying camera: one call integrates the twist over the whole period by the exponential map, exact for a
// held command. Its default saturation (1 m/s, 90 deg/s) would act on the paper's start.
std::unique_ptr<vpSimulatorCamera> makeFreeCamera()
{
  std::unique_ptr<vpSimulatorCamera> camera(new vpSimulatorCamera);
  camera->setSamplingTime(servoPeriod);
  camera->setMaxTranslationVelocity(5.);
  camera->setMaxRotationVelocity(vpMath::rad(360.));
  camera->setPosition(bMc0);
  return camera;
}

struct Sample {
  double t; // in [s]
  vpTagPoseEstimator::vpTagStatus status;
  vpColVector v;         // command sent during [t, t + servoPeriod)
  double position_error; // in [m], true camera pose against the desired one
  double rotation_error; // in [rad]
};

struct RunResult {
  std::vector<Sample> log;
  double min_margin = 1e9;      // in [px]: closest approach of a tag corner to the image border, tag visible
  double min_margin_time = 0.;  // in [s]
  double convergence_time = -1; // in [s]: from then on within 2 mm and 0.5 deg; -1 if never
  double wall_ms_per_step = 0.;
};

// Gains of section IV: FO kp = 0.4; SO kp = 6 (fd) and 4.5 (Lv) with L1, 5 with L2. The printed kd = 0.5 gives a
// damping ratio of 0.1 and the tag leaves the image, so kd = 2 sqrt(kp), critically damped.
void setGains(vpPBVSVelocityController &servo, Law law, Feature feature)
{
  if (law == Law::FO) {
    servo.setGains(0.4);
    return;
  }
  const double kp = feature == Feature::L2 ? 5. : (law == Law::SOfd ? 6. : 4.5);
  servo.setGains(kp, 2. * std::sqrt(kp));
  servo.setErrorDerivative(law == Law::SOfd ? vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE
                                            : vpServoSecondOrder::ERROR_DERIVATIVE_LV,
                           servoPeriod);
}

double cornerMargin(const std::vector<vpImagePoint> &corners, unsigned int width, unsigned int height)
{
  double margin = 1e9;
  for (const vpImagePoint &p : corners)
    margin = std::min({margin, p.get_u(), p.get_v(), width - 1. - p.get_u(), height - 1. - p.get_v()});
  return margin;
}

// Runs the loop for `duration` s; the tag is replaced by a blank image over [hide_start, hide_start + hide_length).
// The robot is any vpRobot in camera-frame velocity control whose setVelocity() advances one servo period; the
// measured camera twist is that between its poses at two successive images.
RunResult runLoop(vpRobot &robot, Law law, Feature feature, double duration, double hide_start = -1.,
                  double hide_length = 0.)
{
  vpSimulatedTagCamera camera(vpSimulatedTagCamera::getGen3ColorCamera720p(), vpSimulatedTagCamera::gen3Width,
                              vpSimulatedTagCamera::gen3Height, tagSize);
  vpTagPoseEstimator estimator(tagSize, camera.getTagId(), camera.getCameraParameters());
  vpPBVSVelocityController servo(
      law == Law::FO ? vpPBVSVelocityController::FIRST_ORDER : vpPBVSVelocityController::SECOND_ORDER,
      feature == Feature::L1 ? vpPBVSVelocityController::TRANSLATION_CDMC : vpPBVSVelocityController::TRANSLATION_CMO,
      bMcd.inverse() * bMo);
  setGains(servo, law, feature);

  RunResult r;
  vpImage<unsigned char> I;
  const unsigned int width = camera.getWidth(), height = camera.getHeight();
  const unsigned long nSteps = static_cast<unsigned long>(std::lround(duration / servoPeriod));
  vpHomogeneousMatrix bMc_prev = get_fMc(robot);
  vpColVector v_measured(6, 0.);
  const auto start = std::chrono::steady_clock::now();
  for (unsigned long k = 0; k < nSteps; ++k) {
    const double t = static_cast<double>(k) * servoPeriod;
    const vpHomogeneousMatrix bMc = get_fMc(robot);
    if (k > 0)
      v_measured = vpExponentialMap::inverse(bMc_prev.inverse() * bMc, servoPeriod);
    bMc_prev = bMc;
    const vpHomogeneousMatrix cMtag = bMc.inverse() * bMo * oMtag;
    if (t >= hide_start && t < hide_start + hide_length) {
      I.resize(height, width, 128);
    } else {
      camera.acquire(I, cMtag);
      const double margin = cornerMargin(camera.projectTagCorners(cMtag), width, height);
      if (margin < r.min_margin) {
        r.min_margin = margin;
        r.min_margin_time = t;
      }
    }
    const vpTagPoseEstimator::vpTagStatus status = estimator.track(I);
    const vpColVector v = status == vpTagPoseEstimator::TAG_DETECTED
                              ? servo.update(estimator.get_cMo() * oMtag.inverse(), v_measured, servoPeriod)
                              : servo.updateWithoutMeasurement(servoPeriod);
    const vpHomogeneousMatrix cdMc = bMcd.inverse() * bMc;
    r.log.push_back({t, status, v, cdMc.getTranslationVector().frobeniusNorm(),
                     vpThetaUVector(cdMc.getRotationMatrix()).getTheta()});
    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  }
  r.wall_ms_per_step = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
                       static_cast<double>(nSteps);

  // The final pose, after the last command, closes the record of the error.
  const vpHomogeneousMatrix cdMc = bMcd.inverse() * get_fMc(robot);
  const double et = cdMc.getTranslationVector().frobeniusNorm();
  const double er = vpThetaUVector(cdMc.getRotationMatrix()).getTheta();
  if (et < maxPositionError && er < maxRotationError) {
    r.convergence_time = static_cast<double>(nSteps) * servoPeriod;
    for (auto s = r.log.rbegin();
         s != r.log.rend() && s->position_error < maxPositionError && s->rotation_error < maxRotationError; ++s)
      r.convergence_time = s->t;
  }
  return r;
}

// in [s]: FO's error decays as exp(-0.4 t); from 0.4 m, 2 mm needs 13 s. The critically damped SO needs about 3 s.
double runDuration(Law law)
{
  return law == Law::FO ? 15. : 6.;
}

// The tag's black border stays this far inside the 1280x720 image (px); the start has about 11 px.
const double minCornerMargin = 5.;

typedef std::tuple<Robot, Law, Feature> LoopCase;

class VisionInTheLoop : public ::testing::TestWithParam<LoopCase>
{
};

TEST_P(VisionInTheLoop, ConvergesFromTableIIStartWithTagInView)
{
  const Robot robot_type = std::get<0>(GetParam());
  const Law law = std::get<1>(GetParam());
  const Feature feature = std::get<2>(GetParam());
  std::unique_ptr<vpSimulatorMujocoArm> arm;
  std::unique_ptr<vpSimulatorCamera> free_camera;
  if (robot_type == Robot::Gen3)
    arm = makeGen3();
  else
    free_camera = makeFreeCamera();
  vpRobot &robot = arm ? static_cast<vpRobot &>(*arm) : *free_camera;
  RunResult r;
  ASSERT_NO_THROW(r = runLoop(robot, law, feature, runDuration(law)));

  int lost = 0;
  for (const Sample &s : r.log)
    lost += s.status != vpTagPoseEstimator::TAG_DETECTED;
  std::cout << std::fixed << std::setprecision(2) << "[vision loop] " << name(robot_type) << " " << name(law) << " "
            << name(feature) << ": min corner margin " << r.min_margin << " px at " << r.min_margin_time
            << " s, converged (2 mm, 0.5 deg) at " << r.convergence_time << " s, final "
            << 1e3 * r.log.back().position_error << " mm " << vpMath::deg(r.log.back().rotation_error) << " deg, "
            << lost << " frames without pose, " << r.wall_ms_per_step << " ms per step";
  if (arm)
    std::cout << ", " << arm->getLimitStatus().velocity_clamp_steps
              << " physics steps with the joint speed command scaled to the limits";
  std::cout << std::endl;
  EXPECT_EQ(lost, 0);
  EXPECT_GT(r.min_margin, minCornerMargin);
  EXPECT_GE(r.convergence_time, 0.) << "not within 2 mm and 0.5 deg after " << runDuration(law) << " s";
  if (arm) {
    const vpSimulatorMujocoArm::vpLimitStatus &limits = arm->getLimitStatus();
    EXPECT_EQ(limits.joint_limit_steps, 0u);
    EXPECT_EQ(limits.torque_clamp_steps, 0u);
  }
}

std::vector<LoopCase> convergenceCases()
{
  std::vector<LoopCase> cases;
  for (Robot robot : {Robot::Gen3, Robot::FreeCamera})
    for (Law law : {Law::FO, Law::SOfd, Law::SOLv})
      for (Feature feature : {Feature::L1, Feature::L2})
        // Under AddressSanitizer (about 3 times slower) the free camera keeps only the real-L1 SO run.
        if (!underSanitizer || robot == Robot::Gen3 || (law == Law::SOLv && feature == Feature::L1))
          cases.push_back(LoopCase(robot, law, feature));
  return cases;
}

std::string caseName(const ::testing::TestParamInfo<LoopCase> &info)
{
  std::string s =
      name(std::get<0>(info.param)) + "_" + name(std::get<1>(info.param)) + "_" + name(std::get<2>(info.param));
  s.erase(std::remove(s.begin(), s.end(), '-'), s.end());
  return s;
}

INSTANTIATE_TEST_SUITE_P(TableII, VisionInTheLoop, ::testing::ValuesIn(convergenceCases()), caseName);

class VisionInTheLoopLostTag : public ::testing::TestWithParam<Law>
{
};

TEST_P(VisionInTheLoopLostTag, BrakesSmoothlyThenResumesAndConverges)
{
  const Law law = GetParam();
  // Hidden for 1 s from t = 1 s, while every law still moves the camera at speed.
  const double hide_start = 1., hide_length = 1.;
  // The loss adds about its own length to the convergence time.
  const double duration = runDuration(law) + 1.5;
  std::unique_ptr<vpSimulatorMujocoArm> arm = makeGen3();
  RunResult r;
  ASSERT_NO_THROW(r = runLoop(*arm, law, Feature::L1, duration, hide_start, hide_length));

  // Every period is in the log, at its time, whatever the detector said.
  const size_t nSteps = static_cast<size_t>(std::lround(duration / servoPeriod));
  ASSERT_EQ(r.log.size(), nSteps);
  for (size_t k = 0; k < r.log.size(); ++k)
    ASSERT_NEAR(r.log[k].t, static_cast<double>(k) * servoPeriod, 1e-9) << "gap in the log at sample " << k;

  const size_t first = static_cast<size_t>(std::lround(hide_start / servoPeriod));
  const size_t last = static_cast<size_t>(std::lround((hide_start + hide_length) / servoPeriod)) - 1;
  ASSERT_EQ(r.log[first - 1].status, vpTagPoseEstimator::TAG_DETECTED);
  const double v_before = r.log[first - 1].v.frobeniusNorm();
  ASSERT_GT(v_before, 0.02) << "the loss must happen while the camera moves";
  double largest_step = 0.;
  for (size_t k = first; k <= last; ++k) {
    EXPECT_EQ(r.log[k].status, vpTagPoseEstimator::TAG_LOST) << "at t = " << r.log[k].t << " s";
    largest_step = std::max(largest_step, (r.log[k].v - r.log[k - 1].v).frobeniusNorm() / v_before);
  }
  const double v_end = r.log[last].v.frobeniusNorm() / v_before;
  // The stop is v <- v exp(-dt / tau), tau = 0.2 s: each period removes 1 - exp(-0.25) = 22 % of the command and
  // 1 s leaves exp(-5) = 0.7 % of it.
  EXPECT_LT(largest_step, 0.25);
  EXPECT_LT(v_end, 0.01);
  size_t resumed = last + 1;
  while (resumed < r.log.size() && r.log[resumed].status != vpTagPoseEstimator::TAG_DETECTED)
    ++resumed;
  ASSERT_LT(resumed, r.log.size()) << "the tag was never found again";
  EXPECT_LE(resumed, last + 2) << "pose back " << (resumed - last - 1) << " frames after the tag reappeared";

  std::cout << std::fixed << std::setprecision(3) << "[vision loop, tag hidden 1 s] gen3 " << name(law)
            << " L1: |v| before " << v_before << ", after 1 s " << v_end << " of it, largest step change "
            << largest_step << " of it, pose back " << r.log[resumed].t - (hide_start + hide_length)
            << " s after, first step after it " << (r.log[resumed].v - r.log[resumed - 1].v).frobeniusNorm() / v_before
            << " of it, min corner margin " << std::setprecision(2) << r.min_margin << " px, converged at "
            << r.convergence_time << " s" << std::endl;
  EXPECT_GT(r.min_margin, minCornerMargin);
  EXPECT_GE(r.convergence_time, 0.) << "not within 2 mm and 0.5 deg after " << duration << " s";
}

INSTANTIATE_TEST_SUITE_P(Gen3, VisionInTheLoopLostTag, ::testing::Values(Law::FO, Law::SOfd, Law::SOLv),
                         [](const ::testing::TestParamInfo<Law> &law) {
                           std::string s = name(law.param);
                           s.erase(std::remove(s.begin(), s.end(), '-'), s.end());
                           return s;
                         });
} // namespace
