// SPDX-License-Identifier: GPL-3.0-or-later
// One vision step of the simulated wrist camera at 1280x720: render, detect, estimate the pose.
// Reports the per-step median and worst case in ms, as a 20 Hz control loop would see them.
#include <visp3/tag_pose/vpTagPoseEstimator.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include <visp3/core/vpMath.h>

namespace
{
// Tag at depth z [m] near the Table II desired view, slightly tilted, swinging 0.5 deg per step about its normal
// so that no two consecutive frames are identical.
vpHomogeneousMatrix viewAt(double z, int k)
{
  const double rz = vpMath::rad(0.5 * std::abs(k % 40 - 20));
  return vpHomogeneousMatrix(-0.02, 0.04, z, vpMath::rad(12.0), vpMath::rad(-8.0), rz);
}

// Times step(cMo) once per iteration along the swinging view at depth z, until it returns false, and reports the
// per-step median and worst case.
template <typename Step> void timePerStep(benchmark::State &state, double z, Step step)
{
  std::vector<double> ms;
  int k = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const bool go_on = step(viewAt(z, k++));
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (!go_on)
      break;
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["worst_ms"] = ms.back();
}

// Arguments: depth in mm, quad decimate, threads.
void BM_VisionStep(benchmark::State &state)
{
  vpSimulatedTagCamera camera;
  vpTagPoseEstimator estimator(camera.getTagSize(), camera.getTagId(), camera.getCameraParameters());
  estimator.setQuadDecimate(static_cast<float>(state.range(1)));
  estimator.setNbThreads(static_cast<int>(state.range(2)));
  vpImage<unsigned char> I;
  timePerStep(state, 1e-3 * static_cast<double>(state.range(0)), [&](const vpHomogeneousMatrix &cMo) {
    camera.acquire(I, cMo);
    const vpTagPoseEstimator::vpTagStatus status = estimator.track(I);
    benchmark::DoNotOptimize(status);
    if (status == vpTagPoseEstimator::TAG_DETECTED)
      return true;
    state.SkipWithError("tag not detected");
    return false;
  });
}

void BM_RenderOnly(benchmark::State &state)
{
  vpSimulatedTagCamera camera;
  vpImage<unsigned char> I;
  timePerStep(state, 1e-3 * static_cast<double>(state.range(0)), [&](const vpHomogeneousMatrix &cMo) {
    camera.acquire(I, cMo);
    benchmark::DoNotOptimize(I.bitmap);
    return true;
  });
}
} // namespace

BENCHMARK(BM_VisionStep)
    ->ArgNames({"z_mm", "decimate", "threads"})
    ->Args({350, 2, 2})
    ->Args({350, 1, 2})
    ->Args({350, 3, 2})
    ->Args({350, 2, 1})
    ->Args({200, 2, 2})
    ->Args({800, 2, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderOnly)->ArgName("z_mm")->Arg(200)->Arg(350)->Arg(800)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
