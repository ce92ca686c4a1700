// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/arm_render/vpVideoEncoder.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "childProcess.h"

namespace
{
bool endsWithMp4(const std::string &path)
{
  std::string end = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(end.begin(), end.end(), end.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return end == ".mp4";
}

// Before ffmpeg writes there: the folder exists and the file can be opened for writing (the reason otherwise). The
// file is emptied, so that what was there before cannot pass for ffmpeg's output.
void checkWritable(const std::string &path)
{
  const std::string dir = vpIoTools::getParent(path);
  struct stat st;
  if (!dir.empty() && !(stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode)))
    throw vpException(vpException::ioError, "cannot write '%s': no folder '%s'", path.c_str(), dir.c_str());
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw vpException(vpException::ioError, "cannot write '%s' (%s)", path.c_str(), std::strerror(errno));
  close(fd);
}
} // namespace

class vpVideoEncoder::Impl
{
public:
  Impl(const std::string &mp4_path, unsigned int width, unsigned int height, double fps, double timeout)
      : mp4(mp4_path), frame_width(width), frame_height(height)
  {
    if (!endsWithMp4(mp4))
      throw vpException(vpException::badValue, "vpVideoEncoder::vpVideoEncoder: '%s' is not a .mp4 file", mp4.c_str());
    if (width < 2 || height < 2 || width % 2 != 0 || height % 2 != 0)
      throw vpException(vpException::dimensionError,
                        "vpVideoEncoder::vpVideoEncoder: frames of %ux%u, expected even sizes of at least 2", width,
                        height);
    if (!(fps >= 0.1 && fps <= 1000.))
      throw vpException(vpException::badValue,
                        "vpVideoEncoder::vpVideoEncoder: %g frames per second is out of bounds: 0.1 <= F <= 1000", fps);
    if (!(timeout > 0.))
      throw vpException(vpException::badValue, "vpVideoEncoder::vpVideoEncoder: a time limit of %g s, expected > 0",
                        timeout);
    const std::string ffmpeg = sovs::findProgram("ffmpeg");
    if (ffmpeg.empty())
      throw vpException(vpException::ioError,
                        "cannot write '%s': the ffmpeg program is not in the PATH (Debian: apt-get install ffmpeg)",
                        mp4.c_str());
    checkWritable(mp4);
    std::ostringstream size, rate;
    size << width << "x" << height;
    rate << std::setprecision(10) << fps;
    sovs::ChildOptions limits;
    limits.time_limit = std::numeric_limits<double>::infinity(); // a long run makes a long video
    limits.idle_limit = timeout;
    limits.interrupt_grace = 10.; // time enough to finish the file
    limits.capture_stdout = false;
    child.reset(new sovs::ChildProcess(
        {ffmpeg,     "-hide_banner", "-loglevel",   "error",      "-y",         "-f",       "rawvideo",
         "-pix_fmt", "rgba",         "-video_size", size.str(),   "-framerate", rate.str(), "-i",
         "pipe:0",   "-c:v",         "libx264",     "-preset",    "veryfast",   "-crf",     "20",
         "-pix_fmt", "yuv420p",      "-movflags",   "+faststart", "-f",         "mp4",      mp4},
        limits));
  }

  void write(const vpImage<vpRGBa> &frame)
  {
    if (!child)
      throw vpException(vpException::notInitialized, "vpVideoEncoder::write: the video '%s' is finished", mp4.c_str());
    if (frame.getWidth() != frame_width || frame.getHeight() != frame_height)
      throw vpException(vpException::dimensionError, "vpVideoEncoder::write: a frame of %ux%u for a video of %ux%u",
                        frame.getWidth(), frame.getHeight(), frame_width, frame_height);
    if (!child->write(reinterpret_cast<const char *>(frame.bitmap), 4 * static_cast<size_t>(frame.getSize()))) {
      const sovs::ChildResult r = child->finish();
      child.reset();
      throw vpException(vpException::ioError, "ffmpeg stopped taking the frames of '%s' (%s): %s", mp4.c_str(),
                        r.timed_out ? "it took none for the time limit" : r.describe().c_str(),
                        r.lastErrorLines().c_str());
    }
  }

  void finish()
  {
    if (!child)
      throw vpException(vpException::notInitialized, "vpVideoEncoder::finish: the video '%s' is finished", mp4.c_str());
    const sovs::ChildResult r = child->finish();
    child.reset();
    if (!r.ok())
      throw vpException(vpException::ioError, "ffmpeg failed on '%s' (%s): %s", mp4.c_str(), r.describe().c_str(),
                        r.lastErrorLines().c_str());
    if (!isCompleteMp4(mp4))
      throw vpException(vpException::ioError, "ffmpeg ended with exit status 0 but wrote no complete video to '%s'",
                        mp4.c_str());
  }

private:
  const std::string mp4;
  const unsigned int frame_width, frame_height;
  std::unique_ptr<sovs::ChildProcess> child;
};

vpVideoEncoder::vpVideoEncoder(const std::string &mp4_path, unsigned int width, unsigned int height, double fps,
                               double timeout)
    : impl(new Impl(mp4_path, width, height, fps, timeout))
{
}

vpVideoEncoder::~vpVideoEncoder() = default;

void vpVideoEncoder::write(const vpImage<vpRGBa> &frame)
{
  impl->write(frame);
}

void vpVideoEncoder::finish()
{
  impl->finish();
}

bool vpVideoEncoder::isAvailable()
{
  return !sovs::findProgram("ffmpeg").empty();
}

bool vpVideoEncoder::isCompleteMp4(const std::string &path)
{
  std::ifstream f(path, std::ios::binary);
  if (!f.seekg(0, std::ios::end))
    return false;
  const std::streamoff size = f.tellg();
  f.seekg(0);
  std::streamoff at = 0;
  bool ftyp = false, moov = false, mdat = false;
  while (at < size) {
    unsigned char h[16];
    if (size - at < 8 || !f.seekg(at) || !f.read(reinterpret_cast<char *>(h), 8))
      return false;
    std::uint64_t box = (std::uint64_t(h[0]) << 24) | (std::uint64_t(h[1]) << 16) | (std::uint64_t(h[2]) << 8) | h[3];
    const std::string type(reinterpret_cast<char *>(h) + 4, 4);
    if (box == 1) {
      if (size - at < 16 || !f.read(reinterpret_cast<char *>(h) + 8, 8))
        return false;
      box = 0;
      for (int i = 8; i < 16; ++i)
        box = (box << 8) | h[i];
    } else if (box == 0) {
      box = static_cast<std::uint64_t>(size - at);
    }
    if (box < 8 || box > static_cast<std::uint64_t>(size - at))
      return false;
    if (at == 0 && type != "ftyp")
      return false;
    ftyp |= type == "ftyp";
    moov |= type == "moov";
    mdat |= type == "mdat";
    at += static_cast<std::streamoff>(box);
  }
  return ftyp && moov && mdat;
}
