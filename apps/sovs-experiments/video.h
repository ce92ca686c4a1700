// SPDX-License-Identifier: GPL-3.0-or-later
// Videos of the runs, made from a run's CSV time series: the arm rendered by MuJoCo, the camera's view and a strip
// with the error and the torque norm. Nothing here runs unless a video is asked for.
#ifndef sovs_video_h
#define sovs_video_h

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <visp3/study/runLog.h>
#include <visp3/study/study.h>

namespace sovs::study
{
//! How a video is made.
struct VideoOptions {
  double fps = 25.;       //!< in [1/s]: frames per second of simulated time, min_video_fps to max_video_fps
  std::string model_file; //!< MJCF of the arm
  //! The arm's camera site, for its description (vpArmDescription::fromFile()), whose display name titles the video
  //! and whose scene placement puts the object where the run had it; empty: the one the file names
  std::string camera_site;
  double timeout = 60.; //!< in [s]: the longest ffmpeg may take to accept a frame or to finish the file
};

/*!
  The frames of a run's video, composed by vpArmVideoComposer from the run's time series: 1280x720, frame k showing
  the run at time t_first + k / fps, from its first row to its last, floor((t_last - t_first) fps) + 1 frames. The
  arm is drawn from the joint positions q0.. with the desired and current camera frames (columns xd..tzd, x..tz);
  the camera's view shows the logged marker corners px_u0..px_v3 and their projections from the desired pose, over
  the tag rendered by vpSimulatedTagCamera for the section IV scenarios; the plots are err_t, err_r and tau_norm.
*/
class FrameComposer
{
public:
  /*!
    \param scenario [in] : The run's scenario (makeScene()).
    \param log [in] : The run's time series; it must outlive the composer.
    \exception vpException::badValue : A column the frames need is missing or holds a value that is not finite (the
    message names it), the frames per second are out of bounds or the run would make more than max_video_frames
    frames (videoFrameCount()).
    \exception vpException : The arm renderer cannot start (no EGL display, unreadable model).
  */
  FrameComposer(const std::string &scenario, const RunLog &log, const VideoOptions &options);
  ~FrameComposer();
  FrameComposer(const FrameComposer &) = delete;
  FrameComposer &operator=(const FrameComposer &) = delete;

  unsigned int frames() const;
  //! The frame nearest to time \e t (s), clamped to the video.
  unsigned int frameAt(double t) const;
  //! Frame \e k, 0 <= k < frames(). \exception vpException::badValue : \e k out of range.
  void compose(unsigned int k, vpImage<vpRGBa> &frame);

private:
  class Impl;
  std::unique_ptr<Impl> impl;
};

/*!
  Checks that videos can be made: this build has the arm renderer and the ffmpeg program is in the PATH.
  \exception vpException::fatalError : What is missing, and how to get it.
*/
void checkVideoSupport();

/*!
  Writes the video of a run, the frames of FrameComposer encoded by vpVideoEncoder, at \e options.fps. When \e stop
  becomes true the frames written so far stay a valid, shorter video. The file written is checked: an MP4 whose boxes do
  not cover it exactly, or no file, is an error. \param scenario [in] : The run's scenario (makeScene()). \param
  mp4_path [in] : The video, a .mp4 file. \return The number of frames written. \exception vpException::badValue : A
  path that does not end in .mp4; as FrameComposer. \exception vpException::ioError : An unreadable CSV, a folder that
  is missing or cannot be written, ffmpeg missing, failing, taking no frame or not ending within \e options.timeout, or
  stopped after an interruption (sovs::interruptChildren()), or a video not written; the message names the file and
  gives ffmpeg's own words.
*/
unsigned int writeVideo(const std::string &scenario, const std::string &csv_path, const std::string &mp4_path,
                        const VideoOptions &options, const std::atomic<bool> &stop);

/*!
  The frame of the video at time \e t (s), written as an image file, PNG or JPEG by its extension (.png, .jpg,
  .jpeg). The write and the close of the file are checked.
  \exception vpException::badValue : \e t outside the run (from its first time to its last, within half a frame), or
  another extension; as FrameComposer.
  \exception vpException::ioError : The image cannot be written (a missing or read-only folder, a full disk); the
  message names the file and the reason.
*/
void writeVideoFrame(const std::string &scenario, const std::string &csv_path, double t, const std::string &image_path,
                     const VideoOptions &options);

//! sovs-experiments --video: DIR/<run>.mp4 from the run's DIR/<run>.csv, with a line of progress unless quiet.
void writeRunVideo(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop);
} // namespace sovs::study

#endif
