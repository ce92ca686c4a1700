// SPDX-License-Identifier: GPL-3.0-or-later
// A video frame is 1280x720: on the left (640x540) the Gen3 rendered by vpMujocoArmRenderer from the logged joint
// positions, with the desired and current camera frames and the camera's path; on the right the run's name, the
// time and the camera's view (640x360, the 1280x720 camera at half size); below (1280x180) the position error, the
// rotation error and the torque norm up to the current time. Frames go to the ffmpeg program through
// sovs::ChildProcess.
#include "video.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <visp3/core/vpException.h>
#include <visp3/core/vpFont.h>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpImageDraw.h>
#include <visp3/core/vpIoTools.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/robot_mujoco/vpMujocoArmRenderer.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include "childProcess.h"
#include <visp3/study/scenarios.h>

namespace sovs::study
{
namespace
{
const unsigned int frame_width = 1280, frame_height = 720;
const unsigned int arm_width = 640, arm_height = 540; // left panel
const unsigned int view_left = 640, view_top = 90;    // the camera's view, right panel
const unsigned int view_width = 640, view_height = 360;
const unsigned int strip_top = 540; // the strip of plots
const double desired_axis = 0.15;   // in [m]: axis length of the desired camera frame in the arm's view

const vpColor text_color(230, 232, 236), dim_text(160, 165, 175), panel_color(28, 31, 38), strip_color(22, 24, 30);
const vpColor current_color(60, 220, 90), desired_color(255, 70, 70), path_color(255, 215, 60);
const vpColor sight_color(150, 230, 160), label_box(20, 22, 28);
const vpColor plot_colors[3] = {vpColor(255, 160, 40), vpColor(80, 200, 255), vpColor(220, 120, 255)};

bool endsWith(const std::string &s, const std::string &end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

std::string lowercase(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Before a program writes there: the folder exists and the file can be opened for writing (the reason otherwise).
// The file is emptied, so that what was there before cannot pass for the program's output.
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

/*
  An MP4 file is a sequence of boxes, each starting with its size (32 bits, big-endian; 1 for a 64-bit size that
  follows the type, 0 for "to the end of the file") and its type. A complete video has an ftyp box first, then moov
  (the index) and mdat (the frames), and the boxes cover the file exactly: a file cut short by a full disk or a
  killed encoder does not.
*/
bool completeMp4(const std::string &path)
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

/*
  The ffmpeg program, encoding raw RGBA frames from its standard input into H.264. sovs::ChildProcess starts it in its
  own process group: a Ctrl-C in the terminal stops the study, which then closes the input, and ffmpeg finishes a
  valid file with the frames it had (within the grace after the interruption; then it is stopped).
*/
class FfmpegEncoder
{
public:
  FfmpegEncoder(const std::string &mp4_path, unsigned int width, unsigned int height, double fps, double timeout)
      : mp4(mp4_path), frame_bytes(4 * static_cast<size_t>(width) * height)
  {
    checkWritable(mp4);
    const std::string ffmpeg = sovs::findProgram("ffmpeg");
    if (ffmpeg.empty())
      throw vpException(vpException::ioError,
                        "cannot write '%s': the ffmpeg program is not in the PATH (Debian: "
                        "apt-get install ffmpeg)",
                        mp4.c_str());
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
    assert(frame.getSize() * 4 == frame_bytes);
    if (!child->write(reinterpret_cast<const char *>(frame.bitmap), frame_bytes)) {
      const sovs::ChildResult r = child->finish();
      throw vpException(vpException::ioError, "ffmpeg stopped taking the frames of '%s' (%s): %s", mp4.c_str(),
                        r.timed_out ? "it took none for the time limit" : r.describe().c_str(),
                        r.lastErrorLines().c_str());
    }
  }

  //! Closes the input, waits for ffmpeg to finish the file; throws with ffmpeg's own words if it failed.
  void finish()
  {
    const sovs::ChildResult r = child->finish();
    if (!r.ok())
      throw vpException(vpException::ioError, "ffmpeg failed on '%s' (%s): %s", mp4.c_str(), r.describe().c_str(),
                        r.lastErrorLines().c_str());
    if (!completeMp4(mp4))
      throw vpException(vpException::ioError, "ffmpeg ended with exit status 0 but wrote no complete video to '%s'",
                        mp4.c_str());
  }

private:
  std::string mp4;
  size_t frame_bytes;
  std::unique_ptr<sovs::ChildProcess> child;
};

// Liang-Barsky: the part of the segment inside the rectangle; false when none is, or a point is not finite.
bool clip(double &u1, double &v1, double &u2, double &v2, double left, double top, double right, double bottom)
{
  if (!std::isfinite(u1) || !std::isfinite(v1) || !std::isfinite(u2) || !std::isfinite(v2))
    return false;
  const double du = u2 - u1, dv = v2 - v1;
  const double p[4] = {-du, du, -dv, dv}, q[4] = {u1 - left, right - u1, v1 - top, bottom - v1};
  double t0 = 0., t1 = 1.;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.) {
      if (q[i] < 0.)
        return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
  }
  if (t0 > t1)
    return false;
  u2 = u1 + t1 * du;
  v2 = v1 + t1 * dv;
  u1 += t0 * du;
  v1 += t0 * dv;
  return true;
}

struct Rect {
  double left, top, right, bottom;
  bool contains(double u, double v, double margin = 0.) const
  {
    return u >= left + margin && u <= right - margin && v >= top + margin && v <= bottom - margin;
  }
};

void drawClippedLine(vpImage<vpRGBa> &I, const Rect &r, double u1, double v1, double u2, double v2,
                     const vpColor &color, unsigned int thickness = 1)
{
  if (clip(u1, v1, u2, v2, r.left, r.top, r.right, r.bottom))
    vpImageDraw::drawLine(I, vpImagePoint(v1, u1), vpImagePoint(v2, u2), color, thickness);
}

void fillRect(vpImage<vpRGBa> &I, unsigned int left, unsigned int top, unsigned int width, unsigned int height,
              const vpColor &color)
{
  const vpRGBa c(color.R, color.G, color.B, 255);
  for (unsigned int v = top; v < top + height && v < I.getHeight(); ++v)
    std::fill(I[v] + left, I[v] + std::min(left + width, I.getWidth()), c);
}

void fillDisc(vpImage<vpRGBa> &I, const Rect &r, double u, double v, double radius, const vpColor &color)
{
  if (!r.contains(u, v, radius))
    return;
  const vpRGBa c(color.R, color.G, color.B, 255);
  for (int dv = -static_cast<int>(radius); dv <= static_cast<int>(radius); ++dv)
    for (int du = -static_cast<int>(radius); du <= static_cast<int>(radius); ++du)
      if (du * du + dv * dv <= radius * radius)
        I[static_cast<unsigned int>(std::lround(v) + dv)][static_cast<unsigned int>(std::lround(u) + du)] = c;
}

void drawRing(vpImage<vpRGBa> &I, const Rect &r, double u, double v, double radius, const vpColor &color)
{
  if (r.contains(u, v, radius + 1.))
    vpImageDraw::drawCircle(I, vpImagePoint(v, u), static_cast<unsigned int>(radius), color, 2);
}

// A tick step of 1, 2 or 5 times a power of ten, giving about four ticks over [0, range].
double tickStep(double range)
{
  const double raw = range / 4., p = std::pow(10., std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1. : (m < 3.5 ? 2. : (m < 7.5 ? 5. : 10.))) * p;
}

std::string format(double x, int decimals)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << x;
  return s.str();
}

// ViSP's fonts: its TrueType Rubik when installed, else its built-in monospace.
std::unique_ptr<vpFont> makeFont(unsigned int height)
{
  if (vpIoTools::checkFilename(VISP_RUBIK_REGULAR_FONT_RESOURCES))
    return std::unique_ptr<vpFont>(new vpFont(height));
  return std::unique_ptr<vpFont>(new vpFont(height, vpFont::GENERIC_MONOSPACE));
}

vpHomogeneousMatrix poseAt(const RunLog &log, const char *const names[6], size_t row)
{
  double p[6];
  for (int i = 0; i < 6; ++i)
    p[i] = log.column(names[i])[row];
  return vpPaperScene::pose(p[0], p[1], p[2], p[3], p[4], p[5]);
}

// Columns of the recorder's CSV: camera and desired camera poses, pixel coordinates of the marker's corners.
const char *const camera_columns[6] = {"x", "y", "z", "tx", "ty", "tz"};
const char *const desired_columns[6] = {"xd", "yd", "zd", "txd", "tyd", "tzd"};
const char *const corner_u[4] = {"px_u0", "px_u1", "px_u2", "px_u3"};
const char *const corner_v[4] = {"px_v0", "px_v1", "px_v2", "px_v3"};
const char *const plot_columns[3] = {"err_t", "err_r", "tau_norm"}; // the strip, left to right

} // namespace

// The arm's viewpoint is fixed for the whole video, fitted to every logged posture of the arm, to the desired camera
// poses and, in section IV, to the marker.
class FrameComposer::Impl
{
public:
  Impl(const std::string &scenario, const RunLog &log_, const VideoOptions &options)
      : log(log_), scene(makeScene(scenario)), run_name(vpIoTools::getNameWE(log_.path())),
        section_iv(scenario.rfind("real-", 0) == 0), fps(options.fps),
        renderer(options.model_file, arm_width, arm_height), title_font(makeFont(22)), font(makeFont(16)),
        small_font(makeFont(14))
  {
    const unsigned int n = videoFrameCount(log, fps);
    const std::vector<double> &time = log.column("time");
    for (unsigned int j = 0; j < renderer.nq(); ++j) {
      const std::string name = "q" + std::to_string(j);
      if (!log.has(name))
        throw vpException(vpException::badValue,
                          "'%s' has no column '%s': the video draws the arm from its %u joint positions (a "
                          "--free-camera run has none)",
                          log.path().c_str(), name.c_str(), renderer.nq());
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

    const double t0 = time.front();
    for (unsigned int k = 0; k < n; ++k)
      frame_rows.push_back(log.rowAt(t0 + k / fps));
    t_end = time.back();

    half_cam = vpCameraParameters(0.5 * scene.cam.get_px(), 0.5 * scene.cam.get_py(),
                                  0.5 * (scene.cam.get_u0() + 0.5) - 0.5, 0.5 * (scene.cam.get_v0() + 0.5) - 0.5);
    if (section_iv)
      tag_camera.reset(new vpSimulatedTagCamera(half_cam, view_width, view_height, scene.marker_side));
    fitView();
    drawBackground();
  }

  unsigned int frames() const { return static_cast<unsigned int>(frame_rows.size()); }

  //! The frame nearest to time t (s).
  unsigned int frameAt(double t) const
  {
    const double k = std::round((t - log.column("time").front()) * fps);
    return static_cast<unsigned int>(std::min(std::max(k, 0.), frames() - 1.));
  }

  void compose(unsigned int k, vpImage<vpRGBa> &F)
  {
    F = background;
    const size_t row = frame_rows[k];
    drawArm(k, row, F);
    drawHeader(row, F);
    drawCameraView(k, row, F);
    for (unsigned int p = 0; p < 3; ++p)
      drawPlot(p, row, F);
  }

private:
  vpColVector jointsAt(size_t row) const
  {
    vpColVector q(renderer.nq());
    for (unsigned int j = 0; j < q.size(); ++j)
      q[j] = (*q_columns[j])[row];
    return q;
  }

  //! The marker's corners in the base frame (m).
  std::array<vpTranslationVector, 4> markerCorners() const
  {
    std::array<vpTranslationVector, 4> b_P;
    const std::array<vpColVector, 4> o_P = scene.corners();
    for (size_t i = 0; i < 4; ++i) {
      const vpColVector p = scene.bMo * o_P[i];
      b_P[i] = vpTranslationVector(p[0], p[1], p[2]);
    }
    return b_P;
  }

  void fitView()
  {
    std::vector<vpColVector> postures;
    std::vector<vpTranslationVector> points;
    for (size_t row : frame_rows) {
      postures.push_back(jointsAt(row));
      const vpHomogeneousMatrix bMcd = poseAt(log, desired_columns, row);
      for (unsigned int a = 0; a < 3; ++a) // the tips of the desired frame's axes
        points.push_back(bMcd * vpTranslationVector(a == 0 ? desired_axis : 0., a == 1 ? desired_axis : 0.,
                                                    a == 2 ? desired_axis : 0.));
    }
    // The section IV marker lies beside the arm; the section III object is 2.5 m up, where the lines of sight go.
    if (section_iv)
      for (const vpTranslationVector &b_P : markerCorners())
        points.push_back(b_P);
    points.emplace_back(0., 0., 0.);
    // A little above the arm, from the side that sees the camera's path across: behind the robot for the Table I
    // motion (-0.4 to 0.1 m in x), beside the marker for Table II.
    renderer.fitViewpoint(postures, points, vpMath::rad(section_iv ? 200. : 300.), vpMath::rad(-18.));
  }

  // What does not change from frame to frame: panels, titles, legends, plot axes.
  void drawBackground()
  {
    background.resize(frame_height, frame_width);
    fillRect(background, arm_width, 0, frame_width - arm_width, strip_top, panel_color);
    fillRect(background, 0, strip_top, frame_width, frame_height - strip_top, strip_color);
    fillRect(background, view_left, view_top, view_width, view_height, vpColor(70, 74, 84));

    const std::string view_title = section_iv
                                       ? "camera view: the rendered tag36h11 marker (1280x720 shown at half size)"
                                       : "camera view: the four object points (1280x720 shown at half size)";
    small_font->drawText(background, view_title, vpImagePoint(view_top + view_height + 8, view_left + 14), dim_text);
    const unsigned int legend_v = view_top + view_height + 34;
    const Rect legend_rect = {0., 0., frame_width - 1., frame_height - 1.};
    fillDisc(background, legend_rect, view_left + 22, legend_v + 8, 5, current_color);
    small_font->drawText(background, section_iv ? "marker corners, true pose" : "points now",
                         vpImagePoint(legend_v, view_left + 34), text_color);
    drawRing(background, legend_rect, view_left + 230, legend_v + 8, 7, desired_color);
    small_font->drawText(background, "desired (seen from the desired pose)", vpImagePoint(legend_v, view_left + 244),
                         text_color);
    drawClippedLine(background, legend_rect, view_left + 16, legend_v + 34, view_left + 30, legend_v + 34, sight_color,
                    1);
    small_font->drawText(background, "their paths in the image", vpImagePoint(legend_v + 26, view_left + 34),
                         text_color);

    for (unsigned int p = 0; p < 3; ++p) {
      setPlotRange(p);
      drawAxes(p);
    }
  }

  Rect plotArea(unsigned int p) const
  {
    const double x0 = p * frame_width / 3.;
    return {x0 + 58., strip_top + 36., x0 + frame_width / 3. - 16., frame_height - 26.};
  }

  // The vertical range of plot p: 0 to the run's largest value (finite ones), rounded up to a tick.
  void setPlotRange(unsigned int p)
  {
    plot_scale[p] = p == 0 ? 1000. : 1.; // position error in mm
    double y_max = 0.;
    for (double y : log.column(plot_columns[p]))
      if (std::isfinite(y))
        y_max = std::max(y_max, plot_scale[p] * y);
    if (!(y_max > 0.))
      y_max = 1.;
    const double step = tickStep(1.05 * y_max);
    plot_max[p] = step * std::ceil(1.05 * y_max / step);
  }

  void drawAxes(unsigned int p)
  {
    const Rect a = plotArea(p);
    const Rect all = {0., 0., frame_width - 1., frame_height - 1.};
    const double y_max = plot_max[p];
    const double y_step = tickStep(y_max);
    for (double y = 0.; y <= y_max * (1. + 1e-9); y += y_step) {
      const double v = a.bottom - (a.bottom - a.top) * y / y_max;
      drawClippedLine(background, all, a.left, v, a.right, v, vpColor(48, 52, 62));
      const std::string label = format(y, y_step < 1. ? (y_step < 0.1 ? 2 : 1) : 0);
      const double w = small_font->getMeasure(label).get_j();
      small_font->drawText(background, label, vpImagePoint(v - 8, a.left - 8 - w), dim_text);
    }
    const double t0 = log.column("time").front(), duration = std::max(t_end - t0, 1e-9);
    const double t_step = tickStep(duration);
    for (double t = 0.; t <= duration * (1. + 1e-9); t += t_step) {
      const double u = a.left + (a.right - a.left) * t / duration;
      drawClippedLine(background, all, u, a.bottom, u, a.bottom + 4, dim_text);
      const bool last = t + t_step > duration * (1. + 1e-9);
      const std::string label = format(t, t_step < 1. ? 1 : 0) + (last ? " s" : "");
      const double w = small_font->getMeasure(label).get_j();
      small_font->drawText(background, label, vpImagePoint(a.bottom + 6, std::min(u - 0.5 * w, a.right + 12 - w)),
                           dim_text);
    }
    drawClippedLine(background, all, a.left, a.top, a.left, a.bottom, dim_text);
    drawClippedLine(background, all, a.left, a.bottom, a.right, a.bottom, dim_text);
  }

  void drawPlot(unsigned int p, size_t row, vpImage<vpRGBa> &F) const
  {
    static const char *const titles[3] = {"position error |c*t_c| (mm)", "rotation error, angle of c*R_c (deg)",
                                          "torque norm |tau| (N m)"};
    const std::vector<double> &time = log.column("time"), &y = log.column(plot_columns[p]);
    const Rect a = plotArea(p);
    const double y_max = plot_max[p], scale = plot_scale[p];
    const double t0 = time.front(), duration = std::max(t_end - t0, 1e-9);
    auto u_of = [&](size_t i) { return a.left + (a.right - a.left) * (time[i] - t0) / duration; };
    auto v_of = [&](size_t i) { return a.bottom - (a.bottom - a.top) * scale * y[i] / y_max; };
    double u_prev = u_of(0), v_prev = v_of(0);
    for (size_t i = 1; i <= row; ++i) {
      const double u = u_of(i), v = v_of(i);
      if (std::fabs(u - u_prev) < 1. && std::fabs(v - v_prev) < 1. && i < row)
        continue; // less than a pixel from the last point drawn
      drawClippedLine(F, a, u_prev, v_prev, u, v, plot_colors[p], 2);
      u_prev = u;
      v_prev = v;
    }
    fillDisc(F, {a.left - 4, a.top - 4, a.right + 4, a.bottom + 4}, u_of(row), v_of(row), 4, plot_colors[p]);
    const double x0 = p * frame_width / 3.;
    font->drawText(F, titles[p], vpImagePoint(strip_top + 8, x0 + 16), plot_colors[p]);
    const std::string value = std::isfinite(y[row]) ? format(scale * y[row], p == 0 ? 1 : 2) : "not finite";
    const double w = font->getMeasure(value).get_j();
    font->drawText(F, value, vpImagePoint(strip_top + 8, x0 + frame_width / 3. - 16 - w), text_color);
  }

  void drawHeader(size_t row, vpImage<vpRGBa> &F) const
  {
    title_font->drawText(F, run_name, vpImagePoint(14, view_left + 14), text_color);
    const double t = log.column("time")[row];
    const std::string what = section_iv ? "section IV: rendered tag, detection and pose by ViSP, Gen3 velocity control"
                                        : "section III: Gen3 under computed torque, the paper's camera and object";
    small_font->drawText(F, what, vpImagePoint(46, view_left + 14), dim_text);
    font->drawText(F, "t = " + format(t, 2) + " s of " + format(t_end, 2) + " s", vpImagePoint(64, view_left + 14),
                   text_color);
  }

  void drawArm(unsigned int k, size_t row, vpImage<vpRGBa> &F)
  {
    const vpHomogeneousMatrix bMc = poseAt(log, camera_columns, row), bMcd = poseAt(log, desired_columns, row);
    renderer.setJointPositions(jointsAt(row));
    renderer.clearDecorations();
    const double floor_z = std::min(0., scene.bMo[2][3]) - 0.003;
    renderer.addFloor(floor_z, vpColor(118, 120, 124));
    for (int i = -8; i <= 8; ++i) { // a 0.25 m grid, for depth
      const double c = 0.25 * i, z = floor_z + 0.001;
      renderer.addLine(vpTranslationVector(c, -2., z), vpTranslationVector(c, 2., z), vpColor(70, 72, 76), 1.5);
      renderer.addLine(vpTranslationVector(-2., c, z), vpTranslationVector(2., c, z), vpColor(70, 72, 76), 1.5);
    }
    // The marker, and the lines of sight from the camera to its corners.
    if (section_iv)
      renderer.addSquare(scene.bMo * vpHomogeneousMatrix(0., 0., 0.0005, 0., 0., 0.), 1.6 * scene.marker_side,
                         vpColor::white);
    renderer.addSquare(scene.bMo * vpHomogeneousMatrix(0., 0., 0.001, 0., 0., 0.), scene.marker_side,
                       vpColor(25, 25, 25));
    const vpTranslationVector b_c = bMc.getTranslationVector();
    for (const vpTranslationVector &b_P : markerCorners())
      renderer.addLine(b_c, b_P, sight_color, 1.);
    // The camera's path so far, sampled at the frames.
    for (unsigned int i = 1; i <= k; ++i)
      renderer.addLine(poseAt(log, camera_columns, frame_rows[i - 1]).getTranslationVector(),
                       poseAt(log, camera_columns, frame_rows[i]).getTranslationVector(), path_color, 2.);
    renderer.addFrame(bMcd, desired_axis);
    renderer.addFrame(bMc, 0.1);
    renderer.render(arm_image);
    for (unsigned int v = 0; v < arm_height; ++v)
      std::copy(arm_image[v], arm_image[v] + arm_width, F[v]);

    const Rect arm_rect = {0., 0., arm_width - 1., arm_height - 1.};
    label(F, arm_rect, bMcd.getTranslationVector(), "desired camera pose c*", desired_color, -1);
    label(F, arm_rect, b_c, "camera c", current_color, 1);
    fillRect(F, 0, 0, 250, 44, label_box);
    title_font->drawText(F, "Kinova Gen3 (MuJoCo)", vpImagePoint(11, 12), text_color);
    fillRect(F, 0, arm_height - 58, 400, 58, label_box);
    small_font->drawText(F, "frames: x red, y green, z blue (the optical axis)", vpImagePoint(arm_height - 52, 12),
                         text_color);
    drawClippedLine(F, arm_rect, 12, arm_height - 18, 32, arm_height - 18, path_color, 2);
    small_font->drawText(F, "camera path", vpImagePoint(arm_height - 26, 40), text_color);
    drawClippedLine(F, arm_rect, 140, arm_height - 18, 160, arm_height - 18, sight_color, 1);
    small_font->drawText(F, section_iv ? "lines of sight to the marker" : "lines of sight to the object points",
                         vpImagePoint(arm_height - 26, 168), text_color);
  }

  // A label beside a point of the base frame: side -1 above it, +1 below it.
  void label(vpImage<vpRGBa> &F, const Rect &r, const vpTranslationVector &b_p, const std::string &text,
             const vpColor &color, int side) const
  {
    vpImagePoint ip;
    if (!renderer.project(b_p, ip) || !std::isfinite(ip.get_u()) || !std::isfinite(ip.get_v()))
      return;
    const vpImagePoint size = font->getMeasure(text);
    const double u = std::min(std::max(ip.get_u() + 14, r.left + 4), r.right - size.get_j() - 4);
    const double v = std::min(std::max(ip.get_v() + (side < 0 ? -34 : 18), r.top + 4), r.bottom - size.get_i() - 4);
    font->drawText(F, text, vpImagePoint(v, u), color, label_box);
  }

  void project(const vpColVector &cP, double &u, double &v) const
  {
    if (cP[2] <= 0.) {
      u = v = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    vpMeterPixelConversion::convertPoint(half_cam, cP[0] / cP[2], cP[1] / cP[2], u, v);
  }

  void drawCameraView(unsigned int k, size_t row, vpImage<vpRGBa> &F)
  {
    const Rect view = {double(view_left), double(view_top), view_left + view_width - 1., view_top + view_height - 1.};
    const vpHomogeneousMatrix bMc = poseAt(log, camera_columns, row), bMcd = poseAt(log, desired_columns, row);
    if (tag_camera) {
      const vpHomogeneousMatrix cMtag = bMc.inverse() * scene.bMo * renderedTagInMarker();
      try {
        tag_camera->acquire(tag_image, cMtag);
        vpImageConvert::convert(tag_image, tag_rgba);
        for (unsigned int v = 0; v < view_height; ++v)
          std::copy(tag_rgba[v], tag_rgba[v] + view_width, F[view_top + v] + view_left);
      } catch (const vpException &) {
        // The marker behind the camera: nothing to render.
        small_font->drawText(F, "the marker is behind the camera", vpImagePoint(view_top + 170, view_left + 220),
                             text_color);
      }
    }
    // Pixel coordinates of the logged corners (full-size image) at half size.
    auto half = [](double x) { return 0.5 * (x + 0.5) - 0.5; };
    for (int i = 0; i < 4; ++i) {
      const std::vector<double> &pu = log.column(corner_u[i]), &pv = log.column(corner_v[i]);
      for (unsigned int j = 1; j <= k; ++j)
        drawClippedLine(F, view, view_left + half(pu[frame_rows[j - 1]]), view_top + half(pv[frame_rows[j - 1]]),
                        view_left + half(pu[frame_rows[j]]), view_top + half(pv[frame_rows[j]]), sight_color);
    }
    const vpHomogeneousMatrix cdMo = bMcd.inverse() * scene.bMo;
    const std::array<vpColVector, 4> P = scene.corners();
    double u_now[4], v_now[4];
    for (int i = 0; i < 4; ++i) {
      u_now[i] = view_left + half(log.column(corner_u[i])[row]);
      v_now[i] = view_top + half(log.column(corner_v[i])[row]);
    }
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      drawClippedLine(F, view, u_now[i], v_now[i], u_now[j], v_now[j], current_color, 2);
    }
    for (int i = 0; i < 4; ++i) {
      double u = 0., v = 0.;
      project(cdMo * P[static_cast<size_t>(i)], u, v);
      drawRing(F, view, view_left + u, view_top + v, 9, desired_color);
      fillDisc(F, view, u_now[i], v_now[i], 5, current_color);
    }
  }

  const RunLog &log;
  const Scene scene;
  const std::string run_name;
  const bool section_iv;
  const double fps;
  vpMujocoArmRenderer renderer;
  std::unique_ptr<vpFont> title_font, font, small_font;
  std::vector<const std::vector<double> *> q_columns;
  std::vector<size_t> frame_rows;
  double t_end = 0.;
  double plot_max[3] = {1., 1., 1.}, plot_scale[3] = {1., 1., 1.};
  vpCameraParameters half_cam;
  std::unique_ptr<vpSimulatedTagCamera> tag_camera;
  vpImage<vpRGBa> background, arm_image, tag_rgba;
  vpImage<unsigned char> tag_image;
};

FrameComposer::FrameComposer(const std::string &scenario, const RunLog &log, const VideoOptions &options)
    : impl(new Impl(scenario, log, options))
{
}

FrameComposer::~FrameComposer() = default;

unsigned int FrameComposer::frames() const
{
  return impl->frames();
}

unsigned int FrameComposer::frameAt(double t) const
{
  return impl->frameAt(t);
}

void FrameComposer::compose(unsigned int k, vpImage<vpRGBa> &frame)
{
  if (k >= impl->frames())
    throw vpException(vpException::badValue, "video frame %u of a run of %u frames", k, impl->frames());
  impl->compose(k, frame);
}

void checkVideoSupport()
{
  if (sovs::findProgram("ffmpeg").empty())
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
  FfmpegEncoder encoder(mp4_path, frame_width, frame_height, options.fps, options.timeout);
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
  const auto start = std::chrono::steady_clock::now();
  const unsigned int n = writeVideo(spec.scenario, stem + ".csv", stem + ".mp4", video, stop);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet)
    std::cout << "      video " << stem << ".mp4: " << n << " frames in " << format(wall, 1) << " s"
              << (stop ? " (interrupted)" : "") << std::endl;
}
} // namespace sovs::study
