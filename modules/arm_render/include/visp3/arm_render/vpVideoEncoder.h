// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpVideoEncoder.h
  \brief An H.264 MP4 video written frame by frame by the ffmpeg program.
*/
#ifndef vpVideoEncoder_h
#define vpVideoEncoder_h

#include <memory>
#include <string>

#include <visp3/core/vpConfig.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

/*!
  \class vpVideoEncoder
  \ingroup group_arm_render

  \brief Writes an MP4 video (H.264, yuv420p) from RGBa frames, which go as raw video to the standard input of the
  ffmpeg program found in the PATH.

  ffmpeg is started without a shell, in its own process group, with a time limit on each frame it takes
  (sovs::ChildProcess): a Ctrl-C in the terminal reaches the program that writes the video, which then closes
  ffmpeg's input, and ffmpeg finishes a valid file with the frames it had. The file is checked when ffmpeg is done
  (isCompleteMp4()), as an exit status of 0 does not prove that a video was written.
*/
class VISP_EXPORT vpVideoEncoder
{
public:
  /*!
    Empties the file and starts ffmpeg.
    \param mp4_path [in] : The video, a .mp4 file.
    \param width, height [in] : The size of the frames, even numbers (yuv420p), at least 2.
    \param fps [in] : in [1/s]: frames per second, from 0.1 to 1000.
    \param timeout [in] : in [s]: the longest ffmpeg may take to take a frame or to finish the file, > 0.
    \exception vpException::badValue : A path that does not end in .mp4 (any case), \e fps or \e timeout out of
    bounds (the message names the value).
    \exception vpException::dimensionError : \e width or \e height odd or below 2.
    \exception vpException::ioError : ffmpeg not in the PATH (the file is then left as it was), a folder that is
    missing or a file that cannot be written (the reason).
  */
  vpVideoEncoder(const std::string &mp4_path, unsigned int width, unsigned int height, double fps, double timeout);
  //! Stops ffmpeg if finish() was not called.
  ~vpVideoEncoder();
  vpVideoEncoder(const vpVideoEncoder &) = delete;
  vpVideoEncoder &operator=(const vpVideoEncoder &) = delete;

  /*!
    Gives ffmpeg the next frame.
    \exception vpException::dimensionError : A frame of another size than the encoder's.
    \exception vpException::notInitialized : After finish().
    \exception vpException::ioError : ffmpeg stopped taking the frames, or took none for the time limit; the message
    gives its own last words. ffmpeg is then finished.
  */
  void write(const vpImage<vpRGBa> &frame);

  /*!
    Closes ffmpeg's input and waits for it to finish the file.
    \exception vpException::notInitialized : Called twice.
    \exception vpException::ioError : ffmpeg failed (its exit status and its own words) or wrote no complete video.
  */
  void finish();

  /*!
    Whether \e path holds a complete MP4 file: a sequence of boxes, each starting with its size (32 bits, big-endian;
    1 for a 64-bit size that follows the type, 0 for "to the end of the file") and its type, an ftyp box first, a moov
    box (the index) and an mdat box (the frames), that cover the file exactly. A file cut short by a full disk or a
    killed encoder is not complete.
  */
  static bool isCompleteMp4(const std::string &path);

  //! Whether the ffmpeg program is in the PATH.
  static bool isAvailable();

private:
  class Impl;
  std::unique_ptr<Impl> impl;
};

#endif
