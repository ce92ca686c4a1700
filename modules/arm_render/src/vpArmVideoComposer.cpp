// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/arm_render/vpArmVideoComposer.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <visp3/arm_render/vpMujocoArmRenderer.h>
#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include "vpVideoDrawing.h"
#include "vpVideoPlotStrip.h"

using namespace sovs_video;

namespace
{
const double desired_axis = 0.15; // in [m]: axis length of the desired camera frame in the arm's view

void checkFinite(const std::vector<double> &x, const char *name)
{
  for (size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw vpException(vpException::badValue, "vpArmVideoComposer::setTrack: %s[%zu] = %g is not finite", name, i,
                        x[i]);
}

void checkFinite(const vpArray2D<double> &x, const char *name, size_t k)
{
  for (unsigned int i = 0; i < x.size(); ++i)
    if (!std::isfinite(x.data[i]))
      throw vpException(vpException::badValue, "vpArmVideoComposer::setTrack: %s[%zu] holds %g, not finite", name, k,
                        x.data[i]);
}

void checkSize(size_t n, size_t expected, const char *name, const char *of)
{
  if (n != expected)
    throw vpException(vpException::dimensionError, "vpArmVideoComposer::setTrack: %s has %zu values, %s %zu", name, n,
                      of, expected);
}

// The checks of setTrack(), before anything changes.
void checkTrack(const vpArmVideoTrack &t, unsigned int nq)
{
  if (t.time.empty() || t.frame_rows.empty())
    throw vpException(vpException::badValue, "vpArmVideoComposer::setTrack: %zu rows and %zu frames, expected some",
                      t.time.size(), t.frame_rows.size());
  checkSize(t.position_error.size(), t.time.size(), "position_error", "time");
  checkSize(t.rotation_error.size(), t.time.size(), "rotation_error", "time");
  checkSize(t.torque_norm.size(), t.time.size(), "torque_norm", "time");
  checkSize(t.q.size(), t.frame_rows.size(), "q", "frame_rows");
  checkSize(t.bMc.size(), t.frame_rows.size(), "bMc", "frame_rows");
  checkSize(t.bMcd.size(), t.frame_rows.size(), "bMcd", "frame_rows");
  checkSize(t.points.size(), t.frame_rows.size(), "points", "frame_rows");
  checkFinite(t.time, "time");
  checkFinite(t.position_error, "position_error");
  checkFinite(t.rotation_error, "rotation_error");
  checkFinite(t.torque_norm, "torque_norm");
  for (size_t i = 1; i < t.time.size(); ++i)
    if (t.time[i] < t.time[i - 1])
      throw vpException(vpException::badValue, "vpArmVideoComposer::setTrack: time[%zu] = %g is before time[%zu] = %g",
                        i, t.time[i], i - 1, t.time[i - 1]);
  for (size_t k = 0; k < t.frame_rows.size(); ++k) {
    if (t.frame_rows[k] >= t.time.size() || (k > 0 && t.frame_rows[k] < t.frame_rows[k - 1]))
      throw vpException(vpException::badValue,
                        "vpArmVideoComposer::setTrack: frame_rows[%zu] = %zu is not a row from the previous frame's "
                        "to the last (%zu)",
                        k, t.frame_rows[k], t.time.size() - 1);
    if (t.q[k].size() != nq)
      throw vpException(vpException::dimensionError,
                        "vpArmVideoComposer::setTrack: q[%zu] has %u values, the arm has %u joints", k, t.q[k].size(),
                        nq);
    checkFinite(t.q[k], "q", k);
    checkFinite(t.bMc[k], "bMc", k);
    checkFinite(t.bMcd[k], "bMcd", k);
    for (const vpImagePoint &p : t.points[k])
      if (!std::isfinite(p.get_u()) || !std::isfinite(p.get_v()))
        throw vpException(vpException::badValue, "vpArmVideoComposer::setTrack: points[%zu] holds (%g, %g), not finite",
                          k, p.get_u(), p.get_v());
  }
}

// Full-size pixel coordinates at half size, pixel centres on pixel centres.
double half(double x)
{
  return 0.5 * (x + 0.5) - 0.5;
}
} // namespace

class vpArmVideoComposer::Impl
{
public:
  Impl(const std::string &mjcf_file, const vpArmVideoScene &scene_)
      : scene(scene_), renderer(mjcf_file, arm_width, arm_height),
        half_cam(0.5 * scene.cam.get_px(), 0.5 * scene.cam.get_py(), half(scene.cam.get_u0()), half(scene.cam.get_v0()))
  {
    for (size_t i = 0; i < 4; ++i) {
      const vpColVector p = scene.bMo * scene.o_P[i];
      b_P[i] = vpTranslationVector(p[0], p[1], p[2]);
    }
  }

  void setTrack(const vpArmVideoTrack &new_track)
  {
    checkTrack(new_track, renderer.nq());
    std::unique_ptr<vpArmVideoTrack> t(new vpArmVideoTrack(new_track));
    std::unique_ptr<PlotStrip> p(new PlotStrip(t->time, t->position_error, t->rotation_error, t->torque_norm, fonts));
    vpImage<vpRGBa> b;
    drawBackground(*p, b);
    fitView(*t);
    track = std::move(t);
    plots = std::move(p);
    background = b;
  }

  unsigned int frames() const { return track ? static_cast<unsigned int>(track->frame_rows.size()) : 0u; }

  void compose(unsigned int k, vpImage<vpRGBa> &F)
  {
    if (!track)
      throw vpException(vpException::notInitialized, "vpArmVideoComposer::compose: no track (setTrack())");
    if (k >= frames())
      throw vpException(vpException::badValue, "vpArmVideoComposer::compose: frame %u of a video of %u frames", k,
                        frames());
    F = background;
    const size_t row = track->frame_rows[k];
    drawArm(k, F);
    drawHeader(row, F);
    drawCameraView(k, F);
    plots->draw(row, F);
  }

  const vpArmVideoScene scene;
  vpMujocoArmRenderer renderer;
  const vpCameraParameters half_cam;
  CameraView camera_view;

private:
  // A little above the arm, from the scene's azimuth; the section III object is far up, where the lines of sight go.
  void fitView(const vpArmVideoTrack &t)
  {
    std::vector<vpTranslationVector> points;
    for (const vpHomogeneousMatrix &bMcd : t.bMcd)
      for (unsigned int a = 0; a < 3; ++a) // the tips of the desired frame's axes
        points.push_back(bMcd * vpTranslationVector(a == 0 ? desired_axis : 0., a == 1 ? desired_axis : 0.,
                                                    a == 2 ? desired_axis : 0.));
    if (scene.rendered_tag)
      for (const vpTranslationVector &p : b_P)
        points.push_back(p);
    points.emplace_back(0., 0., 0.);
    renderer.fitViewpoint(t.q, points, scene.view_azimuth, vpMath::rad(-18.));
  }

  // What does not change from frame to frame: panels, legends, plot axes.
  void drawBackground(const PlotStrip &p, vpImage<vpRGBa> &B) const
  {
    B.resize(frame_height, frame_width);
    fillRect(B, arm_width, 0, frame_width - arm_width, strip_top, panel_color);
    fillRect(B, 0, strip_top, frame_width, frame_height - strip_top, strip_color);
    fillRect(B, view_left, view_top, view_width, view_height, vpColor(70, 74, 84));

    const std::string view_title = scene.rendered_tag
                                       ? "camera view: the rendered tag36h11 marker (1280x720 shown at half size)"
                                       : "camera view: the four object points (1280x720 shown at half size)";
    fonts.small->drawText(B, view_title, vpImagePoint(view_top + view_height + 8, view_left + 14), dim_text);
    const unsigned int legend_v = view_top + view_height + 34;
    fillDisc(B, frame_rect, view_left + 22, legend_v + 8, 5, current_color);
    fonts.small->drawText(B, scene.rendered_tag ? "marker corners, true pose" : "points now",
                          vpImagePoint(legend_v, view_left + 34), text_color);
    drawRing(B, frame_rect, view_left + 230, legend_v + 8, 7, desired_color);
    fonts.small->drawText(B, "desired (seen from the desired pose)", vpImagePoint(legend_v, view_left + 244),
                          text_color);
    drawClippedLine(B, frame_rect, view_left + 16, legend_v + 34, view_left + 30, legend_v + 34, sight_color, 1);
    fonts.small->drawText(B, "their paths in the image", vpImagePoint(legend_v + 26, view_left + 34), text_color);
    p.drawAxes(B);
  }

  void drawHeader(size_t row, vpImage<vpRGBa> &F) const
  {
    fonts.title->drawText(F, scene.title, vpImagePoint(14, view_left + 14), text_color);
    fonts.small->drawText(F, scene.description, vpImagePoint(46, view_left + 14), dim_text);
    fonts.text->drawText(F, "t = " + format(track->time[row], 2) + " s of " + format(track->time.back(), 2) + " s",
                         vpImagePoint(64, view_left + 14), text_color);
  }

  void drawArm(unsigned int k, vpImage<vpRGBa> &F)
  {
    const vpHomogeneousMatrix &bMc = track->bMc[k], &bMcd = track->bMcd[k];
    renderer.setJointPositions(track->q[k]);
    renderer.clearDecorations();
    const double floor_z = std::min(0., scene.bMo[2][3]) - 0.003;
    renderer.addFloor(floor_z, vpColor(118, 120, 124));
    for (int i = -8; i <= 8; ++i) { // a 0.25 m grid, for depth
      const double c = 0.25 * i, z = floor_z + 0.001;
      renderer.addLine(vpTranslationVector(c, -2., z), vpTranslationVector(c, 2., z), vpColor(70, 72, 76), 1.5);
      renderer.addLine(vpTranslationVector(-2., c, z), vpTranslationVector(2., c, z), vpColor(70, 72, 76), 1.5);
    }
    // The marker, and the lines of sight from the camera to its corners.
    if (scene.rendered_tag)
      renderer.addSquare(scene.bMo * vpHomogeneousMatrix(0., 0., 0.0005, 0., 0., 0.), 1.6 * scene.marker_side,
                         vpColor::white);
    renderer.addSquare(scene.bMo * vpHomogeneousMatrix(0., 0., 0.001, 0., 0., 0.), scene.marker_side,
                       vpColor(25, 25, 25));
    const vpTranslationVector b_c = bMc.getTranslationVector();
    for (const vpTranslationVector &p : b_P)
      renderer.addLine(b_c, p, sight_color, 1.);
    // The camera's path so far, sampled at the frames.
    for (unsigned int i = 1; i <= k; ++i)
      renderer.addLine(track->bMc[i - 1].getTranslationVector(), track->bMc[i].getTranslationVector(), path_color, 2.);
    renderer.addFrame(bMcd, desired_axis);
    renderer.addFrame(bMc, 0.1);
    renderer.render(arm_image);
    for (unsigned int v = 0; v < arm_height; ++v)
      std::copy(arm_image[v], arm_image[v] + arm_width, F[v]);

    const Rect arm_rect = {0., 0., arm_width - 1., arm_height - 1.};
    label(F, arm_rect, bMcd.getTranslationVector(), "desired camera pose c*", desired_color, -1);
    label(F, arm_rect, b_c, "camera c", current_color, 1);
    // The box fits a title of 20 characters and widens, about 12 pixels a character, for a longer one.
    const std::string arm_title = (scene.arm.empty() ? std::string() : scene.arm + " ") + "(MuJoCo)";
    fillRect(F, 0, 0, std::max(250u, 10u + 12u * static_cast<unsigned int>(arm_title.size())), 44, label_box);
    fonts.title->drawText(F, arm_title, vpImagePoint(11, 12), text_color);
    fillRect(F, 0, arm_height - 58, 400, 58, label_box);
    fonts.small->drawText(F, "frames: x red, y green, z blue (the optical axis)", vpImagePoint(arm_height - 52, 12),
                          text_color);
    drawClippedLine(F, arm_rect, 12, arm_height - 18, 32, arm_height - 18, path_color, 2);
    fonts.small->drawText(F, "camera path", vpImagePoint(arm_height - 26, 40), text_color);
    drawClippedLine(F, arm_rect, 140, arm_height - 18, 160, arm_height - 18, sight_color, 1);
    fonts.small->drawText(F,
                          scene.rendered_tag ? "lines of sight to the marker" : "lines of sight to the object points",
                          vpImagePoint(arm_height - 26, 168), text_color);
  }

  // A label beside a point of the base frame: side -1 above it, +1 below it.
  void label(vpImage<vpRGBa> &F, const Rect &r, const vpTranslationVector &b_p, const std::string &text,
             const vpColor &color, int side) const
  {
    vpImagePoint ip;
    if (!renderer.project(b_p, ip) || !std::isfinite(ip.get_u()) || !std::isfinite(ip.get_v()))
      return;
    const vpImagePoint size = fonts.text->getMeasure(text);
    const double u = std::min(std::max(ip.get_u() + 14, r.left + 4), r.right - size.get_j() - 4);
    const double v = std::min(std::max(ip.get_v() + (side < 0 ? -34 : 18), r.top + 4), r.bottom - size.get_i() - 4);
    fonts.text->drawText(F, text, vpImagePoint(v, u), color, label_box);
  }

  void project(const vpColVector &cP, double &u, double &v) const
  {
    if (cP[2] <= 0.) {
      u = v = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    vpMeterPixelConversion::convertPoint(half_cam, cP[0] / cP[2], cP[1] / cP[2], u, v);
  }

  void drawCameraView(unsigned int k, vpImage<vpRGBa> &F)
  {
    const Rect view = {double(view_left), double(view_top), view_left + view_width - 1., view_top + view_height - 1.};
    const vpHomogeneousMatrix &bMc = track->bMc[k], &bMcd = track->bMcd[k];
    if (scene.rendered_tag && camera_view) {
      if (camera_view(bMc.inverse() * scene.bMo, view_image)) {
        if (view_image.getWidth() != view_width || view_image.getHeight() != view_height)
          throw vpException(vpException::dimensionError,
                            "vpArmVideoComposer::compose: the camera's view is %ux%u, expected %ux%u",
                            view_image.getWidth(), view_image.getHeight(), view_width, view_height);
        for (unsigned int v = 0; v < view_height; ++v)
          std::copy(view_image[v], view_image[v] + view_width, F[view_top + v] + view_left);
      } else {
        fonts.small->drawText(F, "the marker is behind the camera", vpImagePoint(view_top + 170, view_left + 220),
                              text_color);
      }
    }
    // The points' paths, sampled at the frames.
    const std::vector<std::array<vpImagePoint, 4>> &points = track->points;
    for (size_t i = 0; i < 4; ++i)
      for (unsigned int j = 1; j <= k; ++j)
        drawClippedLine(F, view, view_left + half(points[j - 1][i].get_u()), view_top + half(points[j - 1][i].get_v()),
                        view_left + half(points[j][i].get_u()), view_top + half(points[j][i].get_v()), sight_color);
    const vpHomogeneousMatrix cdMo = bMcd.inverse() * scene.bMo;
    double u_now[4], v_now[4];
    for (size_t i = 0; i < 4; ++i) {
      u_now[i] = view_left + half(points[k][i].get_u());
      v_now[i] = view_top + half(points[k][i].get_v());
    }
    for (size_t i = 0; i < 4; ++i) {
      const size_t j = (i + 1) % 4;
      drawClippedLine(F, view, u_now[i], v_now[i], u_now[j], v_now[j], current_color, 2);
    }
    for (size_t i = 0; i < 4; ++i) {
      double u = 0., v = 0.;
      project(cdMo * scene.o_P[i], u, v);
      drawRing(F, view, view_left + u, view_top + v, 9, desired_color);
      fillDisc(F, view, u_now[i], v_now[i], 5, current_color);
    }
  }

  Fonts fonts;
  std::array<vpTranslationVector, 4> b_P; // the object points in the base frame
  std::unique_ptr<vpArmVideoTrack> track;
  std::unique_ptr<PlotStrip> plots;
  vpImage<vpRGBa> background, arm_image, view_image;
};

vpArmVideoComposer::vpArmVideoComposer(const std::string &mjcf_file, const vpArmVideoScene &scene)
    : impl(new Impl(mjcf_file, scene))
{
}

vpArmVideoComposer::~vpArmVideoComposer() = default;

unsigned int vpArmVideoComposer::nq() const
{
  return impl->renderer.nq();
}

unsigned int vpArmVideoComposer::getWidth()
{
  return frame_width;
}

unsigned int vpArmVideoComposer::getHeight()
{
  return frame_height;
}

unsigned int vpArmVideoComposer::cameraViewWidth()
{
  return view_width;
}

unsigned int vpArmVideoComposer::cameraViewHeight()
{
  return view_height;
}

vpCameraParameters vpArmVideoComposer::cameraViewParameters() const
{
  return impl->half_cam;
}

void vpArmVideoComposer::setCameraView(const CameraView &view)
{
  impl->camera_view = view;
}

void vpArmVideoComposer::setTrack(const vpArmVideoTrack &track)
{
  impl->setTrack(track);
}

unsigned int vpArmVideoComposer::frames() const
{
  return impl->frames();
}

void vpArmVideoComposer::compose(unsigned int k, vpImage<vpRGBa> &frame)
{
  impl->compose(k, frame);
}
