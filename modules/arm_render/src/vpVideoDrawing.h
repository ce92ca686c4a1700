// SPDX-License-Identifier: GPL-3.0-or-later
// Drawing in a video frame: clipped lines, filled rectangles and discs, rings, plot ticks, numbers and fonts, with the
// colours of the video (internal header of arm_render).
#ifndef vpVideoDrawing_h
#define vpVideoDrawing_h

#include <memory>
#include <string>

#include <visp3/core/vpColor.h>
#include <visp3/core/vpFont.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace sovs_video
{
// A frame is 1280x720: on the left (640x540) the arm; on the right the header and the camera's view (640x360, the
// 1280x720 camera at half size); below (1280x180) the strip of plots.
const unsigned int frame_width = 1280, frame_height = 720;
const unsigned int arm_width = 640, arm_height = 540;
const unsigned int view_left = 640, view_top = 90;
const unsigned int view_width = 640, view_height = 360;
const unsigned int strip_top = 540;

const vpColor text_color(230, 232, 236), dim_text(160, 165, 175), panel_color(28, 31, 38), strip_color(22, 24, 30);
const vpColor current_color(60, 220, 90), desired_color(255, 70, 70), path_color(255, 215, 60);
const vpColor sight_color(150, 230, 160), label_box(20, 22, 28);

//! A rectangle of pixels, edges included.
struct Rect {
  double left, top, right, bottom;
  //! Whether (u, v) is inside, at least \e margin from every edge.
  bool contains(double u, double v, double margin = 0.) const
  {
    return u >= left + margin && u <= right - margin && v >= top + margin && v <= bottom - margin;
  }
};

//! The whole frame.
const Rect frame_rect = {0., 0., frame_width - 1., frame_height - 1.};

//! Liang-Barsky: the part of the segment inside the rectangle; false when none is, or a point is not finite.
bool clip(double &u1, double &v1, double &u2, double &v2, const Rect &r);

//! The part of the segment inside \e r.
void drawClippedLine(vpImage<vpRGBa> &I, const Rect &r, double u1, double v1, double u2, double v2,
                     const vpColor &color, unsigned int thickness = 1);

//! A filled rectangle, cut at the image's edges.
void fillRect(vpImage<vpRGBa> &I, unsigned int left, unsigned int top, unsigned int width, unsigned int height,
              const vpColor &color);

//! A filled disc, drawn only when it lies wholly inside \e r.
void fillDisc(vpImage<vpRGBa> &I, const Rect &r, double u, double v, double radius, const vpColor &color);

//! A circle two pixels wide, drawn only when it lies wholly inside \e r.
void drawRing(vpImage<vpRGBa> &I, const Rect &r, double u, double v, double radius, const vpColor &color);

//! A tick step of 1, 2 or 5 times a power of ten, giving about four ticks over [0, range].
double tickStep(double range);

//! \e x with \e decimals digits after the point.
std::string format(double x, int decimals);

//! The three sizes of text of a frame, in ViSP's fonts: its TrueType Rubik when installed, else its monospace.
struct Fonts {
  Fonts();
  std::unique_ptr<vpFont> title, text, small;
};
} // namespace sovs_video

#endif
