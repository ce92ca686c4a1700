// SPDX-License-Identifier: GPL-3.0-or-later
//! \example sovs-video
//! The video of a run of sovs-experiments already on disk, made from its CSV time series: the arm, the camera's view
//! and the error strip, as sovs-experiments --video makes them after each run.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <new>
#include <set>
#include <string>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "childProcess.h"
#include "video.h"

namespace
{
std::atomic<bool> stop_requested{false};
std::atomic<int> stop_signal{0};

extern "C" void onSignal(int sig)
{
  stop_signal = sig;
  stop_requested = true;
  sovs::interruptChildren();
}

const char *usage = R"(sovs-video: the video of a run of sovs-experiments, made from its time series.

Usage: sovs-video [options] DIR/<run>.csv...

  --fps F            frames per second of simulated time (default 25, 0.1 <= F <= 1000); a video has at most
                     100000 frames
  --frame T FILE     instead of the video, write the frame at time T (s) as an image, PNG or JPEG by the extension
                     (.png, .jpg, .jpeg); T lies within the run
  --model FILE       the arm's MJCF (default the built-in Gen3)
  --timeout S        the longest ffmpeg may take to accept a frame or to finish the file (default 60,
                     0.1 <= S <= 3600)
  --help             this text

Writes DIR/<run>.mp4 beside each DIR/<run>.csv (1280x720, H.264, by the ffmpeg program). The scenario is the run's
name up to its first '_', as sovs-experiments names them. An interrupted video keeps the frames written.
)";

double toNumber(const std::string &option, const std::string &value)
{
  char *end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || end == value.c_str() || *end != '\0' || !std::isfinite(x))
    throw vpException(vpException::badValue, "%s expects a number, got '%s'", option.c_str(), value.c_str());
  return x;
}

double bounded(const std::string &option, const std::string &value, double low, double high, const char *name)
{
  const double x = toNumber(option, value);
  if (!(x >= low && x <= high))
    throw vpException(vpException::badValue, "%s %s is out of bounds: %g <= %s <= %g", option.c_str(), value.c_str(),
                      low, name, high);
  return x;
}

int run(int argc, char **argv)
{
  sovs::study::VideoOptions options;
  options.model_file = sovs::study::defaultModelFile(argv[0]);
  std::vector<std::string> runs;
  double frame_time = 0.;
  std::string frame_file;
  std::set<std::string> given;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
        throw vpException(vpException::badValue, "option %s needs a value (see --help)", a.c_str());
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << usage << std::flush;
      return std::cout ? EXIT_SUCCESS : EXIT_FAILURE;
    }
    const bool option = a.size() > 1 && a[0] == '-';
    if (option && !given.insert(a).second)
      throw vpException(vpException::badValue, "option %s is given twice", a.c_str());
    if (a == "--fps") {
      options.fps = bounded(a, value(), sovs::study::min_video_fps, sovs::study::max_video_fps, "F");
    } else if (a == "--frame") {
      frame_time = toNumber(a, value());
      frame_file = value();
      if (frame_file.empty())
        throw vpException(vpException::badValue, "--frame needs an image file name");
    } else if (a == "--model") {
      options.model_file = value();
      if (!vpIoTools::checkFilename(options.model_file))
        throw vpException(vpException::badValue, "--model '%s' is not a readable file", options.model_file.c_str());
    } else if (a == "--timeout") {
      options.timeout = bounded(a, value(), 0.1, 3600., "S");
    } else if (option) {
      throw vpException(vpException::badValue, "unknown option '%s' (see --help)", a.c_str());
    } else {
      runs.push_back(a);
    }
  }
  if (runs.empty())
    throw vpException(vpException::badValue, "no run given (see --help)");
  if (!frame_file.empty() && runs.size() != 1)
    throw vpException(vpException::badValue, "--frame writes one image: give one run, not %zu", runs.size());
  if (frame_file.empty())
    sovs::study::checkVideoSupport();

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  for (const std::string &csv : runs) {
    const std::string name = vpIoTools::getNameWE(csv);
    const std::string scenario = name.substr(0, name.find('_'));
    if (!frame_file.empty()) {
      sovs::study::writeVideoFrame(scenario, csv, frame_time, frame_file, options);
      std::cout << "wrote " << frame_file << std::endl;
      continue;
    }
    const bool has_csv = csv.size() > 4 && csv.compare(csv.size() - 4, 4, ".csv") == 0;
    const std::string mp4 = (has_csv ? csv.substr(0, csv.size() - 4) : csv) + ".mp4";
    const unsigned int n = sovs::study::writeVideo(scenario, csv, mp4, options, stop_requested);
    std::cout << (stop_requested ? "interrupted: " : "") << "wrote " << mp4 << " (" << n << " frames)" << std::endl;
    if (stop_requested)
      return 128 + stop_signal;
  }
  return std::cout.flush() ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace

int main(int argc, char **argv)
{
  return sovs::study::runProgram("sovs-video", [&]() { return run(argc, argv); });
}
