// SPDX-License-Identifier: GPL-3.0-or-later
// The closed loop of the paper's section IV on the simulated Gen3, as one program would run it: per 20 Hz frame,
// render the tag, detect it, estimate its pose, run vpPBVSVelocityController and step the arm's velocity loop 50
// times at 1 kHz. Reports the real-time factor (simulated seconds per wall second; above 1 the simulation keeps up
// with the robot it stands for) and the per-frame median, 99th percentile and worst case in ms. ViSP's first-order
// law runs beside the second-order ones.
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpPBVSVelocityController.h>
#include <visp3/tag_pose/vpTagPoseEstimator.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <visp3/core/vpMath.h>
#include <visp3/sovs/vpPaperScene.h>

namespace
{
const double servoPeriod = 0.05;         // in [s]
const unsigned int physicsPerFrame = 50; // 1 ms MuJoCo steps
const double tagSize = 0.025;            // in [m]: the Table II start keeps this tag fully in view
const double runLength = 6.;             // in [s]: the SO laws converge to 2 mm in under 4 s

// Arguments: 0 FO (kp 0.4), 1 SO with finite-difference e-dot (kp 6), 2 SO with e-dot = L v (kp 4.5); real-L1.
void BM_VisionLoopGen3(benchmark::State &state)
{
  const long law = state.range(0);
  const vpHomogeneousMatrix bMo = vpPaperScene::tableII_bMo();
  const vpHomogeneousMatrix bMc0 = vpPaperScene::tableII_bMc0();
  const vpHomogeneousMatrix bMcd = vpPaperScene::tableII_bMcd();
  const vpHomogeneousMatrix oMtag(0., 0., 0., M_PI, 0., 0.); // paper marker z out of the face, rendered tag z in

  vpSimulatorMujocoArm arm(vpArmDescription::gen3());
  arm.setTimeStep(servoPeriod / physicsPerFrame);
  arm.setVelocityLimits(arm.getModel().getNumeric(vpArmDescription::gen3().hard_velocity_limits));
  const vpColVector q_guess = arm.getModel().getKeyframe(vpArmDescription::gen3().home_keyframe);
  vpSimulatedTagCamera camera(vpSimulatedTagCamera::getGen3ColorCamera720p(), vpSimulatedTagCamera::gen3Width,
                              vpSimulatedTagCamera::gen3Height, tagSize);
  vpImage<unsigned char> I;

  std::vector<double> ms;
  double simulated = 0., wall = 0.;
  bool lost = false;
  for (auto _ : state) {
    state.PauseTiming();
    arm.setCameraPose(bMc0, q_guess);
    arm.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(6, 0.));
    vpTagPoseEstimator estimator(tagSize, camera.getTagId(), camera.getCameraParameters());
    vpPBVSVelocityController servo(law == 0 ? vpPBVSVelocityController::FIRST_ORDER
                                            : vpPBVSVelocityController::SECOND_ORDER,
                                   vpPBVSVelocityController::TRANSLATION_CDMC, bMcd.inverse() * bMo);
    if (law == 0) {
      servo.setGains(0.4);
    } else {
      const double kp = law == 1 ? 6. : 4.5;
      servo.setGains(kp, 2. * std::sqrt(kp));
      servo.setErrorDerivative(law == 1 ? vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE
                                        : vpServoSecondOrder::ERROR_DERIVATIVE_LV,
                               servoPeriod);
    }
    state.ResumeTiming();

    const auto run_start = std::chrono::steady_clock::now();
    const long frames = std::lround(runLength / servoPeriod);
    for (long k = 0; k < frames; ++k) {
      const auto start = std::chrono::steady_clock::now();
      camera.acquire(I, arm.get_fMc().inverse() * bMo * oMtag);
      const bool detected = estimator.track(I) == vpTagPoseEstimator::TAG_DETECTED;
      lost = lost || !detected;
      const vpColVector &v =
          detected ? servo.update(estimator.get_cMo() * oMtag.inverse(), arm.getCameraVelocity(), servoPeriod)
                   : servo.updateWithoutMeasurement(servoPeriod);
      arm.setVelocity(vpRobot::CAMERA_FRAME, v);
      arm.step(physicsPerFrame);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    simulated += frames * servoPeriod;
  }
  if (lost)
    state.SkipWithError("the tag was lost: the figure would not be that of the servoed scenario");
  std::sort(ms.begin(), ms.end());
  state.counters["realtime_factor"] = simulated / wall;
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
  state.counters["worst_ms"] = ms.back();
}
} // namespace

BENCHMARK(BM_VisionLoopGen3)->ArgName("law")->Arg(0)->Arg(1)->Arg(2)->Iterations(3)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
