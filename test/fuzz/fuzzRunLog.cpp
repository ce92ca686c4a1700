// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the CSV reader of sovs-video (sovs::study::RunLog) on arbitrary bytes, then the frame count of its
// video. A vpException is an accepted outcome. A crash, a sanitizer report, another exception, or a time series
// accepted with no row, a column of another length, a value that is not finite returned, times that do not increase, a
// row index out of range or a frame count out of its bounds, is a defect.
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <visp3/core/vpException.h>

#include <visp3/study/runLog.h>
#include "fuzzInput.h"

namespace
{
void checkFrames(const sovs::study::RunLog &log, double fps)
{
  try {
    const unsigned int n = sovs::study::videoFrameCount(log, fps);
    const std::vector<double> &time = log.column("time");
    const double expected = std::floor((time.back() - time.front()) * fps + 1e-6) + 1.;
    if (n < 1 || n > sovs::study::max_video_frames || static_cast<double>(n) != expected)
      fuzzDefect("a frame count of " + std::to_string(n) + " accepted for " + std::to_string(expected));
  } catch (const vpException &) {
  }
}

void checkLog(const sovs::study::RunLog &log)
{
  if (log.rows() == 0)
    fuzzDefect("a time series without rows accepted");
  const std::vector<double> &time = log.column("time");
  if (time.size() != log.rows())
    fuzzDefect("a time column of another length than the rows");
  for (size_t i = 0; i < time.size(); ++i)
    if (!std::isfinite(time[i]) || (i > 0 && !(time[i] > time[i - 1])))
      fuzzDefect("times that are not finite or do not increase accepted");
  for (const std::string &name : log.columnNames()) {
    if (!log.has(name))
      fuzzDefect("a listed column '" + name + "' that has() denies");
    try {
      const std::vector<double> &c = log.column(name);
      if (c.size() != log.rows())
        fuzzDefect("column '" + name + "' of another length than the rows");
      for (double x : c)
        if (!std::isfinite(x))
          fuzzDefect("a value that is not finite returned in column '" + name + "'");
    } catch (const vpException &) {
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double t : {-inf, time.front() - 1., time.front(), 0.5 * (time.front() + time.back()), time.back(), inf,
                   std::numeric_limits<double>::quiet_NaN()})
    if (log.rowAt(t) >= log.rows())
      fuzzDefect("rowAt() out of the rows");
  for (double fps : {sovs::study::min_video_fps, 25., sovs::study::max_video_fps})
    checkFrames(log, fps);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char *>(data), size));
  try {
    const sovs::study::RunLog log(in, "fuzz.csv");
    checkLog(log);
  } catch (const vpException &) {
  }
  return 0;
}
