// SPDX-License-Identifier: GPL-3.0-or-later
/*
  Cost of one 1280x720 video frame of a run, composed from its CSV: the arm rendered by vpMujocoArmRenderer with its
  decorations, the camera's view (the rendered tag for section IV) and the strip of plots. The runs are made once by
  sovs-experiments (10 s, SO-PBVS, Table I and Table II). The encoding, by ffmpeg in its own process, overlaps with
  the composition and is not included.

  Run: ./benchmarkVideoFrame --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
*/
#include <string>

#include <benchmark/benchmark.h>

#include <visp3/core/vpIoTools.h>
#include <visp3/robot_mujoco/vpArmDescription.h>

#include "childProcess.h"
#include "video.h"

namespace
{
std::string makeRun(const std::string &scenario, const std::string &id)
{
  const std::string dir = std::string(SOVS_BENCHMARK_DIR) + "/" + scenario, csv = dir + "/" + id + ".csv";
  if (!vpIoTools::checkFilename(csv)) {
    sovs::ChildOptions limits;
    limits.time_limit = limits.idle_limit = 600.;
    const sovs::ChildResult r =
        sovs::runChild({SOVS_EXPERIMENTS_EXE, "--scenario", scenario, "--controller", "SO", "--edot", "fd,Lv",
                        "--noise", "0", "--duration", "10", "--no-plots", "--quiet", "--out", dir},
                       "", limits);
    if (!r.ok() || !vpIoTools::checkFilename(csv))
      return "";
  }
  return csv;
}

void composeFrames(benchmark::State &state, const std::string &scenario, const std::string &id)
{
  const std::string csv = makeRun(scenario, id);
  if (csv.empty()) {
    state.SkipWithError("sovs-experiments could not make the run");
    return;
  }
  const sovs::study::RunLog log(csv);
  sovs::study::VideoOptions options;
  options.model_file = vpArmDescription::gen3().model_file;
  sovs::study::FrameComposer composer(scenario, log, options);
  vpImage<vpRGBa> F;
  unsigned int k = 0;
  for (auto _ : state) {
    composer.compose(k, F);
    benchmark::DoNotOptimize(F.bitmap);
    k = (k + 1) % composer.frames();
  }
}

void BM_VideoFrameSectionIII(benchmark::State &state)
{
  composeFrames(state, "fixed-L1", "fixed-L1_SO_L1_Lv_noise0_seed1");
}

void BM_VideoFrameSectionIV(benchmark::State &state)
{
  composeFrames(state, "real-L1", "real-L1_SO_L1_fd_noise0_seed1");
}
} // namespace

// The renderer works in llvmpipe's threads: wall time is what a video costs.
BENCHMARK(BM_VideoFrameSectionIII)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VideoFrameSectionIV)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
