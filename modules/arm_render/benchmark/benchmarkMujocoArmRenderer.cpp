// SPDX-License-Identifier: GPL-3.0-or-later
/*
  Cost of one picture of the Gen3 by vpMujocoArmRenderer at the size of the arm's half of a video frame (640x540):
  the arm alone, then with what a video draws over it (floor, desired and current camera frames, a camera path of
  250 lines). The time includes reading the pixels back into a vpImage; llvmpipe renders in its own threads, so the
  time is wall time.

  Run: ./benchmarkMujocoArmRenderer --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
*/
#include <string>

#include <benchmark/benchmark.h>

#include <visp3/core/vpMath.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/arm_render/vpMujocoArmRenderer.h>

namespace
{
const std::string arm_file = vpArmDescription::gen3().model_file;
// The model's "home" keyframe.
vpColVector homePosture()
{
  return vpMujocoArmModel(arm_file, vpArmDescription::gen3CameraSite())
      .getKeyframe(vpArmDescription::gen3().home_keyframe);
}

void renderFrames(benchmark::State &state, bool decorated)
{
  vpMujocoArmRenderer renderer(arm_file, 640, 540);
  vpColVector q = homePosture();
  renderer.fitViewpoint({q}, {}, vpMath::rad(135), vpMath::rad(-20));
  if (decorated) {
    renderer.addFloor(0., vpColor(140, 140, 140));
    renderer.addFrame(vpHomogeneousMatrix(0.1, 0.0, 1.0, 0., 0., 0.), 0.1);
    renderer.addFrame(vpHomogeneousMatrix(-0.4, 0.2, 0.7, 0., 0., 0.), 0.06);
    for (unsigned int k = 0; k < 250; ++k)
      renderer.addLine(vpTranslationVector(-0.4 + 0.002 * k, 0.2, 0.7),
                       vpTranslationVector(-0.398 + 0.002 * k, 0.2, 0.7), vpColor::yellow, 2.);
  }
  vpImage<vpRGBa> I;
  renderer.render(I); // the first picture compiles llvmpipe's shaders
  double t = 0.;
  for (auto _ : state) {
    q[0] = t; // a new posture each picture, as in a video
    t += 0.01;
    renderer.setJointPositions(q);
    renderer.render(I);
    benchmark::DoNotOptimize(I.bitmap);
  }
}

void BM_RenderArm(benchmark::State &state)
{
  renderFrames(state, false);
}

void BM_RenderArmDecorated(benchmark::State &state)
{
  renderFrames(state, true);
}
} // namespace

BENCHMARK(BM_RenderArm)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderArmDecorated)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
