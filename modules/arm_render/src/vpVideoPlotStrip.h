// SPDX-License-Identifier: GPL-3.0-or-later
// The strip of plots at the bottom of a video frame (internal header of arm_render).
#ifndef vpVideoPlotStrip_h
#define vpVideoPlotStrip_h

#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "vpVideoDrawing.h"

namespace sovs_video
{
/*
  Three plots side by side, left to right the position error (in mm), the rotation error and the torque norm, over
  the whole run: their axes are fixed for the video (0 to the largest value, rounded up to a tick; the run's first to
  last time), and each frame draws the curve up to its row, a disc at the current value and the value in figures.
*/
class PlotStrip
{
public:
  //! The series are the run's rows; they must outlive the strip and hold finite values.
  PlotStrip(const std::vector<double> &time, const std::vector<double> &position_error,
            const std::vector<double> &rotation_error, const std::vector<double> &torque_norm, const Fonts &fonts);

  //! The axes, ticks and labels, into the frame's background.
  void drawAxes(vpImage<vpRGBa> &background) const;
  //! The curves up to \e row and the current values.
  void draw(size_t row, vpImage<vpRGBa> &F) const;

private:
  Rect plotArea(unsigned int p) const;
  void drawAxes(unsigned int p, vpImage<vpRGBa> &background) const;
  void draw(unsigned int p, size_t row, vpImage<vpRGBa> &F) const;

  const std::vector<double> &time;
  const std::vector<double> *y[3];
  const Fonts &fonts;
  double t0, t_end;
  double plot_max[3], plot_scale[3];
};
} // namespace sovs_video

#endif
