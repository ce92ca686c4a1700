// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpVideoDrawing.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <visp3/core/vpImageDraw.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpIoTools.h>

// Internal to arm_render: left out of the documentation.
//! \cond
namespace sovs_video
{
bool clip(double &u1, double &v1, double &u2, double &v2, const Rect &r)
{
  if (!std::isfinite(u1) || !std::isfinite(v1) || !std::isfinite(u2) || !std::isfinite(v2))
    return false;
  const double du = u2 - u1, dv = v2 - v1;
  const double p[4] = {-du, du, -dv, dv}, q[4] = {u1 - r.left, r.right - u1, v1 - r.top, r.bottom - v1};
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

void drawClippedLine(vpImage<vpRGBa> &I, const Rect &r, double u1, double v1, double u2, double v2,
                     const vpColor &color, unsigned int thickness)
{
  if (clip(u1, v1, u2, v2, r))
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
  const int n = static_cast<int>(radius);
  for (int dv = -n; dv <= n; ++dv)
    for (int du = -n; du <= n; ++du)
      if (du * du + dv * dv <= radius * radius)
        I[static_cast<unsigned int>(std::lround(v) + dv)][static_cast<unsigned int>(std::lround(u) + du)] = c;
}

void drawRing(vpImage<vpRGBa> &I, const Rect &r, double u, double v, double radius, const vpColor &color)
{
  if (r.contains(u, v, radius + 1.))
    vpImageDraw::drawCircle(I, vpImagePoint(v, u), static_cast<unsigned int>(radius), color, 2);
}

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

namespace
{
std::unique_ptr<vpFont> makeFont(unsigned int height)
{
  if (vpIoTools::checkFilename(VISP_RUBIK_REGULAR_FONT_RESOURCES))
    return std::unique_ptr<vpFont>(new vpFont(height));
  return std::unique_ptr<vpFont>(new vpFont(height, vpFont::GENERIC_MONOSPACE));
}
} // namespace

Fonts::Fonts() : title(makeFont(22)), text(makeFont(16)), small(makeFont(14)) {}
} // namespace sovs_video
//! \endcond
