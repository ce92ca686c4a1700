// SPDX-License-Identifier: GPL-3.0-or-later
//! \example sovs-video
//! The video of a run of sovs-experiments already on disk, made from its CSV time series: the arm, the camera's view
//! and the error strip, as sovs-experiments --video makes them after each run.
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "video.h"

namespace
{
std::atomic<bool> stop_requested{false};

extern "C" void onSignal(int)
{
  stop_requested = true;
}

const char *usage = R"(sovs-video: the video of a run of sovs-experiments, made from its time series.

Usage: sovs-video [options] DIR/<run>.csv...

  --fps F            frames per second of simulated time (default 25)
  --frame T FILE     instead of the video, write the frame at time T (s) as an image (PNG by the extension)
  --model FILE       the arm's MJCF (default the built-in Gen3)
  --help             this text

Writes DIR/<run>.mp4 beside each DIR/<run>.csv (1280x720, H.264, by the ffmpeg program). The scenario is the run's
name up to its first '_', as sovs-experiments names them. An interrupted video keeps the frames written.
)";

double toNumber(const std::string &option, const std::string &value)
{
  char *end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(x))
    throw vpException(vpException::badValue, "%s expects a number, got '%s'", option.c_str(), value.c_str());
  return x;
}
} // namespace

int main(int argc, char **argv)
{
  try {
    study::VideoOptions options;
    options.model_file = study::defaultModelFile(argv[0]);
    std::vector<std::string> runs;
    double frame_time = -1.;
    std::string frame_file;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc)
          throw vpException(vpException::badValue, "option %s needs a value (see --help)", a.c_str());
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::cout << usage;
        return EXIT_SUCCESS;
      } else if (a == "--fps") {
        options.fps = toNumber(a, value());
        if (options.fps <= 0.)
          throw vpException(vpException::badValue, "--fps expects a positive number, got %g", options.fps);
      } else if (a == "--frame") {
        frame_time = toNumber(a, value());
        frame_file = value();
      } else if (a == "--model")
        options.model_file = value();
      else if (!a.empty() && a[0] == '-')
        throw vpException(vpException::badValue, "unknown option '%s' (see --help)", a.c_str());
      else
        runs.push_back(a);
    }
    if (runs.empty())
      throw vpException(vpException::badValue, "no run given (see --help)");
    if (!frame_file.empty() && runs.size() != 1)
      throw vpException(vpException::badValue, "--frame writes one image: give one run, not %zu", runs.size());
    if (frame_file.empty())
      study::checkVideoSupport();

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    for (const std::string &csv : runs) {
      const std::string name = vpIoTools::getNameWE(csv);
      const std::string scenario = name.substr(0, name.find('_'));
      if (!frame_file.empty()) {
        study::writeVideoFrame(scenario, csv, frame_time, frame_file, options);
        std::cout << "wrote " << frame_file << std::endl;
        continue;
      }
      const bool has_csv = csv.size() > 4 && csv.compare(csv.size() - 4, 4, ".csv") == 0;
      const std::string mp4 = (has_csv ? csv.substr(0, csv.size() - 4) : csv) + ".mp4";
      const unsigned int n = study::writeVideo(scenario, csv, mp4, options, stop_requested);
      std::cout << (stop_requested ? "interrupted: " : "") << "wrote " << mp4 << " (" << n << " frames)" << std::endl;
      if (stop_requested)
        return 130;
    }
    return EXIT_SUCCESS;
  } catch (const vpException &e) {
    std::cerr << "sovs-video: " << e.getMessage() << std::endl;
    return EXIT_FAILURE;
  }
}
