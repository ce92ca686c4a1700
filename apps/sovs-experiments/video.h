// SPDX-License-Identifier: GPL-3.0-or-later
// Videos of the runs, made from a run's CSV time series: the arm rendered by MuJoCo, the camera's view and a strip
// with the error and the torque norm. Nothing here runs unless a video is asked for.
#ifndef sovs_video_h
#define sovs_video_h

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "study.h"

namespace study
{
//! A run's time series (DIR/<run>.csv), its columns found by their header names.
class RunLog
{
public:
  /*!
    Reads the file. A last line cut short (a run interrupted while writing it) is left out.
    \exception vpException::ioError : The file cannot be read.
    \exception vpException::badValue : No header, no row, a row with the wrong number of fields or a field that is
    not a number; the message gives the line and the column.
  */
  explicit RunLog(const std::string &csv_path);

  size_t rows() const { return n_rows; }
  bool has(const std::string &column) const { return index.count(column) > 0; }
  /*!
    The values of a column, one per row.
    \exception vpException::badValue : No such column; the message names it and the file.
  */
  const std::vector<double> &column(const std::string &name) const;
  //! The row whose time is nearest to \e t (s).
  size_t rowAt(double t) const;
  const std::string &path() const { return file; }

private:
  std::string file;
  std::map<std::string, size_t> index;
  std::vector<std::vector<double>> values;
  size_t n_rows;
};

//! How a video is made.
struct VideoOptions {
  double fps = 25.;       //!< in [1/s]: frames per second of simulated time
  std::string model_file; //!< MJCF of the arm
};

/*!
  The frames of a run's video: 1280x720, frame k showing the run at time t_first + k / fps, from its first row to
  its last, floor((t_last - t_first) fps) + 1 frames. Left, the arm rendered by vpMujocoArmRenderer from the joint
  positions q0.. with the desired and current camera frames (columns xd..tzd, x..tz), the camera's path and its
  lines of sight to the marker; right, the camera's view: the logged marker corners px_u0..px_v3 and their
  projections from the desired pose, over the rendered tag for the section IV scenarios; below, err_t, err_r and
  tau_norm up to the current time.
*/
class FrameComposer
{
public:
  /*!
    \param scenario [in] : The run's scenario (makeScene()).
    \param log [in] : The run's time series; it must outlive the composer.
    \exception vpException::badValue : A column the frames need is missing (the message names it), or fps <= 0.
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
  Writes the video of a run, the frames of FrameComposer in H.264 (by the ffmpeg program), at \e options.fps. When
  \e stop becomes true the frames written so far stay a valid, shorter video.
  \param scenario [in] : The run's scenario (makeScene()).
  \return The number of frames written.
  \exception vpException : Missing column, unreadable file, ffmpeg missing or failing; the message says which.
*/
unsigned int writeVideo(const std::string &scenario, const std::string &csv_path, const std::string &mp4_path,
                        const VideoOptions &options, const std::atomic<bool> &stop);

//! The frame of the video at time \e t (s), written as an image file (PNG by its extension).
void writeVideoFrame(const std::string &scenario, const std::string &csv_path, double t, const std::string &image_path,
                     const VideoOptions &options);

//! sovs-experiments --video: DIR/<run>.mp4 from the run's DIR/<run>.csv, with a line of progress unless quiet.
void writeRunVideo(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop);
} // namespace study

#endif
