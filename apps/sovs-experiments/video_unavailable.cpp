// SPDX-License-Identifier: GPL-3.0-or-later
// The video entry points of a build without the arm renderer: they say what is missing.
#include "video.h"

#include <visp3/core/vpException.h>

namespace sovs::study
{
void checkVideoSupport()
{
  throw vpException(vpException::fatalError, "this build cannot make videos: %s", SOVS_VIDEO_MISSING);
}

void writeRunVideo(const RunSpec &, const Options &, const std::atomic<bool> &)
{
  checkVideoSupport();
}
} // namespace sovs::study
