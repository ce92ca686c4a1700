// SPDX-License-Identifier: GPL-3.0-or-later
// The videos of the study's runs: a run's time series read back (RunLog) and its scenario (makeScene()) given to the
// frame composer and the encoder of the arm_render module.
#include "video.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <visp3/arm_render/vpArmVideoComposer.h>
#include <visp3/arm_render/vpVideoEncoder.h>
#include <visp3/core/vpException.h>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpIoTools.h>
#include <visp3/core/vpMath.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <visp3/study/scenarios.h>

namespace sovs::study
{
namespace
{
// Columns of the recorder's CSV: camera and desired camera poses, pixel coordinates of the marker's corners, the
// plotted series.
const char *const camera_columns[6] = {"x", "y", "z", "tx", "ty", "tz"};
const char *const desired_columns[6] = {"xd", "yd", "zd", "txd", "tyd", "tzd"};
const char *const corner_u[4] = {"px_u0", "px_u1", "px_u2", "px_u3"};
const char *const corner_v[4] = {"px_v0", "px_v1", "px_v2", "px_v3"};
const char *const plot_columns[3] = {"err_t", "err_r", "tau_norm"};

bool endsWith(const std::string &s, const std::string &end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

std::string lowercase(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Writes bytes to a file, checking the open, every write and the close.
void writeFile(const std::string &path, const std::vector<unsigned char> &bytes)
{
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw vpException(vpException::ioError, "cannot write '%s' (%s)", path.c_str(), std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      close(fd);
      throw vpException(vpException::ioError, "cannot write '%s' (%s)", path.c_str(), std::strerror(e));
    }
    done += static_cast<size_t>(n);
  }
  if (close(fd) != 0)
    throw vpException(vpException::ioError, "cannot write '%s' (%s)", path.c_str(), std::strerror(errno));
}

vpHomogeneousMatrix poseAt(const RunLog &log, const char *const names[6], size_t row)
{
  double p[6];
  for (int i = 0; i < 6; ++i)
    p[i] = log.column(names[i])[row];
  return vpPaperScene::pose(p[0], p[1], p[2], p[3], p[4], p[5]);
}

bool sectionIV(const std::string &scenario)
{
  return scenario.rfind("real-", 0) == 0;
}

vpArmVideoScene videoScene(const std::string &scenario, const RunLog &log, const VideoOptions &options)
{
  const vpArmDescription arm = vpArmDescription::fromFile(options.model_file, options.camera_site);
  Options placement;
  placement.scene_placement.assign(arm.scene_placement.data, arm.scene_placement.data + arm.scene_placement.size());
  placement.scene_placement_section_iii.assign(arm.scene_placement_section_iii.data,
                                               arm.scene_placement_section_iii.data +
                                                   arm.scene_placement_section_iii.size());
  const Scene scene = placedScene(scenario, placement);
  const bool section_iv = sectionIV(scenario);
  vpArmVideoScene s;
  s.title = vpIoTools::getNameWE(log.path());
  s.arm = arm.display_name;
  s.description = section_iv ? "section IV: rendered tag, detection and pose by ViSP, " + s.arm + " velocity control"
                             : "section III: " + s.arm + " under computed torque, the paper's camera and object";
  s.bMo = scene.bMo;
  s.o_P = scene.corners();
  s.marker_side = scene.marker_side;
  s.cam = scene.cam;
  s.rendered_tag = section_iv;
  // Behind the robot for the Table I motion (-0.4 to 0.1 m in x), beside the marker for Table II.
  s.view_azimuth = vpMath::rad(section_iv ? 200. : 300.);
  return s;
}

// The section IV camera's view: the tag rendered at half size from the camera pose.
struct TagView {
  TagView(const vpCameraParameters &cam, double marker_side)
      : camera(cam, vpArmVideoComposer::cameraViewWidth(), vpArmVideoComposer::cameraViewHeight(), marker_side),
        oMtag(renderedTagInMarker())
  {
  }
  bool operator()(const vpHomogeneousMatrix &cMo, vpImage<vpRGBa> &view)
  {
    try {
      camera.acquire(image, cMo * oMtag);
    } catch (const vpException &) {
      return false; // the marker behind the camera
    }
    vpImageConvert::convert(image, view);
    return true;
  }
  vpSimulatedTagCamera camera;
  const vpHomogeneousMatrix oMtag;
  vpImage<unsigned char> image;
};
} // namespace

class FrameComposer::Impl
{
public:
  Impl(const std::string &scenario, const RunLog &log_, const VideoOptions &options)
      : log(log_), fps(options.fps), composer(options.model_file, videoScene(scenario, log_, options))
  {
    const unsigned int n = videoFrameCount(log, fps);
    std::vector<const std::vector<double> *> q_columns;
    for (unsigned int j = 0; j < composer.nq(); ++j) {
      const std::string name = "q" + std::to_string(j);
      if (!log.has(name))
        throw vpException(vpException::badValue,
                          "'%s' has no column '%s': the video draws the arm from its %u joint positions (a "
                          "--free-camera run has none)",
                          log.path().c_str(), name.c_str(), composer.nq());
      q_columns.push_back(&log.column(name));
    }
    // Every other column the frames read: a missing one is named here rather than found in the middle of a video.
    for (const char *name : plot_columns)
      log.column(name);
    for (int i = 0; i < 6; ++i) {
      log.column(camera_columns[i]);
      log.column(desired_columns[i]);
    }
    for (int i = 0; i < 4; ++i) {
      log.column(corner_u[i]);
      log.column(corner_v[i]);
    }

    vpArmVideoTrack track;
    track.time = log.column("time");
    track.position_error = log.column(plot_columns[0]);
    track.rotation_error = log.column(plot_columns[1]);
    track.torque_norm = log.column(plot_columns[2]);
    const double t0 = track.time.front();
    for (unsigned int k = 0; k < n; ++k) {
      const size_t row = log.rowAt(t0 + k / fps);
      track.frame_rows.push_back(row);
      vpColVector q(composer.nq());
      for (unsigned int j = 0; j < q.size(); ++j)
        q[j] = (*q_columns[j])[row];
      track.q.push_back(q);
      track.bMc.push_back(poseAt(log, camera_columns, row));
      track.bMcd.push_back(poseAt(log, desired_columns, row));
      std::array<vpImagePoint, 4> points;
      for (size_t i = 0; i < 4; ++i)
        points[i].set_uv(log.column(corner_u[i])[row], log.column(corner_v[i])[row]);
      track.points.push_back(points);
    }
    if (sectionIV(scenario)) {
      const std::shared_ptr<TagView> tag(new TagView(composer.cameraViewParameters(), makeScene(scenario).marker_side));
      composer.setCameraView(
          [tag](const vpHomogeneousMatrix &cMo, vpImage<vpRGBa> &view) { return (*tag)(cMo, view); });
    }
    composer.setTrack(track);
  }

  //! The frame nearest to time t (s).
  unsigned int frameAt(double t) const
  {
    const double k = std::round((t - log.column("time").front()) * fps);
    return static_cast<unsigned int>(std::min(std::max(k, 0.), composer.frames() - 1.));
  }

  const RunLog &log;
  const double fps;
  vpArmVideoComposer composer;
};

FrameComposer::FrameComposer(const std::string &scenario, const RunLog &log, const VideoOptions &options)
    : impl(new Impl(scenario, log, options))
{
}

FrameComposer::~FrameComposer() = default;

unsigned int FrameComposer::frames() const
{
  return impl->composer.frames();
}

unsigned int FrameComposer::frameAt(double t) const
{
  return impl->frameAt(t);
}

void FrameComposer::compose(unsigned int k, vpImage<vpRGBa> &frame)
{
  impl->composer.compose(k, frame);
}

void checkVideoSupport()
{
  if (!vpVideoEncoder::isAvailable())
    throw vpException(vpException::fatalError,
                      "videos need the ffmpeg program, which is not in the PATH (Debian: apt-get install ffmpeg)");
}

unsigned int writeVideo(const std::string &scenario, const std::string &csv_path, const std::string &mp4_path,
                        const VideoOptions &options, const std::atomic<bool> &stop)
{
  if (!endsWith(lowercase(mp4_path), ".mp4"))
    throw vpException(vpException::badValue, "writeVideo: '%s' is not a .mp4 file", mp4_path.c_str());
  const RunLog log(csv_path);
  FrameComposer composer(scenario, log, options);
  vpVideoEncoder encoder(mp4_path, vpArmVideoComposer::getWidth(), vpArmVideoComposer::getHeight(), options.fps,
                         options.timeout);
  vpImage<vpRGBa> F;
  unsigned int k = 0;
  for (; k < composer.frames() && (k == 0 || !stop); ++k) { // at least one frame: a valid file
    composer.compose(k, F);
    encoder.write(F);
  }
  encoder.finish();
  return k;
}

void writeVideoFrame(const std::string &scenario, const std::string &csv_path, double t, const std::string &image_path,
                     const VideoOptions &options)
{
  const std::string name = lowercase(image_path);
  const bool png = endsWith(name, ".png");
  if (!png && !endsWith(name, ".jpg") && !endsWith(name, ".jpeg"))
    throw vpException(vpException::badValue, "writeVideoFrame: '%s' is not a .png, .jpg or .jpeg file",
                      image_path.c_str());
  const RunLog log(csv_path);
  FrameComposer composer(scenario, log, options);
  const std::vector<double> &time = log.column("time");
  const double half_frame = 0.5 / options.fps;
  if (!(t >= time.front() - half_frame && t <= time.back() + half_frame))
    throw vpException(vpException::badValue, "writeVideoFrame: time %g s is outside the run '%s' (%g to %g s)", t,
                      csv_path.c_str(), time.front(), time.back());
  vpImage<vpRGBa> F;
  composer.compose(composer.frameAt(t), F);
  cv::Mat image;
  vpImageConvert::convert(F, image);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(png ? ".png" : ".jpg", image, bytes))
    throw vpException(vpException::ioError, "cannot encode the frame for '%s'", image_path.c_str());
  writeFile(image_path, bytes);
}

void writeRunVideo(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop)
{
  const std::string stem = options.out_dir + "/" + spec.id();
  VideoOptions video;
  video.model_file = options.model_file;
  video.camera_site = options.camera_site;
  const auto start = std::chrono::steady_clock::now();
  const unsigned int n = writeVideo(spec.scenario, stem + ".csv", stem + ".mp4", video, stop);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet) {
    std::ostringstream seconds;
    seconds << std::fixed << std::setprecision(1) << wall;
    std::cout << "      video " << stem << ".mp4: " << n << " frames in " << seconds.str() << " s"
              << (stop ? " (interrupted)" : "") << std::endl;
  }
}
} // namespace sovs::study
