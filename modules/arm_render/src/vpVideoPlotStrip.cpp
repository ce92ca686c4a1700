// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpVideoPlotStrip.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <visp3/core/vpImagePoint.h>

// Internal to arm_render: left out of the documentation.
//! \cond
namespace sovs_video
{
namespace
{
const vpColor plot_colors[3] = {vpColor(255, 160, 40), vpColor(80, 200, 255), vpColor(220, 120, 255)};
const char *const titles[3] = {"position error |c*t_c| (mm)", "rotation error, angle of c*R_c (deg)",
                               "torque norm |tau| (N m)"};
} // namespace

PlotStrip::PlotStrip(const std::vector<double> &time_, const std::vector<double> &position_error,
                     const std::vector<double> &rotation_error, const std::vector<double> &torque_norm,
                     const Fonts &fonts_)
    : time(time_), y{&position_error, &rotation_error, &torque_norm}, fonts(fonts_), t0(time_.front()),
      t_end(time_.back()), plot_max{1., 1., 1.}, plot_scale{1000., 1., 1.} // position error in mm
{
  // The vertical range of each plot: 0 to the run's largest value, rounded up to a tick.
  for (unsigned int p = 0; p < 3; ++p) {
    double y_max = 0.;
    for (double v : *y[p])
      if (std::isfinite(v))
        y_max = std::max(y_max, plot_scale[p] * v);
    if (!(y_max > 0.))
      y_max = 1.;
    const double step = tickStep(1.05 * y_max);
    plot_max[p] = step * std::ceil(1.05 * y_max / step);
  }
}

Rect PlotStrip::plotArea(unsigned int p) const
{
  const double x0 = p * frame_width / 3.;
  return {x0 + 58., strip_top + 36., x0 + frame_width / 3. - 16., frame_height - 26.};
}

void PlotStrip::drawAxes(vpImage<vpRGBa> &background) const
{
  for (unsigned int p = 0; p < 3; ++p)
    drawAxes(p, background);
}

void PlotStrip::draw(size_t row, vpImage<vpRGBa> &F) const
{
  for (unsigned int p = 0; p < 3; ++p)
    draw(p, row, F);
}

void PlotStrip::drawAxes(unsigned int p, vpImage<vpRGBa> &background) const
{
  const Rect a = plotArea(p);
  const double y_max = plot_max[p];
  const double y_step = tickStep(y_max);
  for (double v_y = 0.; v_y <= y_max * (1. + 1e-9); v_y += y_step) {
    const double v = a.bottom - (a.bottom - a.top) * v_y / y_max;
    drawClippedLine(background, frame_rect, a.left, v, a.right, v, vpColor(48, 52, 62));
    const std::string label = format(v_y, y_step < 1. ? (y_step < 0.1 ? 2 : 1) : 0);
    const double w = fonts.small->getMeasure(label).get_j();
    fonts.small->drawText(background, label, vpImagePoint(v - 8, a.left - 8 - w), dim_text);
  }
  const double duration = std::max(t_end - t0, 1e-9);
  const double t_step = tickStep(duration);
  for (double t = 0.; t <= duration * (1. + 1e-9); t += t_step) {
    const double u = a.left + (a.right - a.left) * t / duration;
    drawClippedLine(background, frame_rect, u, a.bottom, u, a.bottom + 4, dim_text);
    const bool last = t + t_step > duration * (1. + 1e-9);
    const std::string label = format(t, t_step < 1. ? 1 : 0) + (last ? " s" : "");
    const double w = fonts.small->getMeasure(label).get_j();
    fonts.small->drawText(background, label, vpImagePoint(a.bottom + 6, std::min(u - 0.5 * w, a.right + 12 - w)),
                          dim_text);
  }
  drawClippedLine(background, frame_rect, a.left, a.top, a.left, a.bottom, dim_text);
  drawClippedLine(background, frame_rect, a.left, a.bottom, a.right, a.bottom, dim_text);
}

void PlotStrip::draw(unsigned int p, size_t row, vpImage<vpRGBa> &F) const
{
  const std::vector<double> &values = *y[p];
  const Rect a = plotArea(p);
  const double y_max = plot_max[p], scale = plot_scale[p];
  const double duration = std::max(t_end - t0, 1e-9);
  auto u_of = [&](size_t i) { return a.left + (a.right - a.left) * (time[i] - t0) / duration; };
  auto v_of = [&](size_t i) { return a.bottom - (a.bottom - a.top) * scale * values[i] / y_max; };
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
  fonts.text->drawText(F, titles[p], vpImagePoint(strip_top + 8, x0 + 16), plot_colors[p]);
  const std::string value = format(scale * values[row], p == 0 ? 1 : 2);
  const double w = fonts.text->getMeasure(value).get_j();
  fonts.text->drawText(F, value, vpImagePoint(strip_top + 8, x0 + frame_width / 3. - 16 - w), text_color);
}
} // namespace sovs_video
//! \endcond
