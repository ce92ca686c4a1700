// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpDisplay.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/core/vpException.h>

#include "vpFeatureCheck.h"

namespace
{
// The point (x, y) of the normalised image plane as a cross of 15 pixels in the image I.
template <typename Image>
void drawCross(const vpCameraParameters &cam, const Image &I, double x, double y, const vpColor &color,
               unsigned int thickness)
{
  double u = 0., v = 0.;
  vpMeterPixelConversion::convertPoint(cam, x, y, u, v);
  vpDisplay::displayCross(I, vpImagePoint(v, u), 15, color, thickness);
}
} // namespace

vpFeaturePointSecondOrder::vpFeaturePointSecondOrder() : vpBasicFeatureSecondOrder(), Z(1.)
{
  init();
}

void vpFeaturePointSecondOrder::init()
{
  // Two components (x, y) plus the depth, which is a parameter of L but not a feature.
  resetComponents(2, 3);
  Z = 1.;
}

void vpFeaturePointSecondOrder::set_x(double x)
{
  sovs_detail::checkFinite(x, "vpFeaturePointSecondOrder::set_x", "x");
  s[0] = x;
  flags[0] = true;
}

void vpFeaturePointSecondOrder::set_y(double y)
{
  sovs_detail::checkFinite(y, "vpFeaturePointSecondOrder::set_y", "y");
  s[1] = y;
  flags[1] = true;
}

void vpFeaturePointSecondOrder::set_Z(double Z_)
{
  sovs_detail::checkFinite(Z_, "vpFeaturePointSecondOrder::set_Z", "Z");
  if (Z_ <= 0.)
    throw vpException(vpException::badValue,
                      "vpFeaturePointSecondOrder::set_Z: the depth Z = %g m must be > 0 (point behind the camera)", Z_);
  Z = Z_;
  flags[2] = true;
}

vpFeaturePointSecondOrder &vpFeaturePointSecondOrder::buildFrom(double x, double y, double Z_)
{
  set_Z(Z_);
  set_x(x);
  set_y(y);
  return *this;
}

void vpFeaturePointSecondOrder::computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                                   InteractionBlock L_dot) const
{
  checkInitialized("vpFeaturePointSecondOrder::computeInteraction");
  const double x = s[0], y = s[1];
  const double rho = 1. / Z;
  Eigen::Matrix<double, 2, 6> Lf;
  Lf << -rho, 0, x * rho, x * y, -(1 + x * x), y, 0, -rho, y * rho, 1 + y * y, -x * y, -x;

  // Rates of x, y and of the inverse depth for a scene point fixed in the world.
  const Eigen::Vector2d xy_dot = Lf * v;
  const double xd = xy_dot[0], yd = xy_dot[1];
  const double Z_dot = -v[2] - v[3] * y * Z + v[4] * x * Z;
  const double rho_dot = -Z_dot * rho * rho;
  Eigen::Matrix<double, 2, 6> Lf_dot;
  Lf_dot << -rho_dot, 0, xd * rho + x * rho_dot, xd * y + x * yd, -2 * x * xd, yd, 0, -rho_dot, yd * rho + y * rho_dot,
      2 * y * yd, -xd * y - x * yd, -xd;
  const char *where = "vpFeaturePointSecondOrder::computeInteraction";
  sovs_detail::checkFinite(Lf, where, "L", vpException::fatalError, {x, y, Z});
  sovs_detail::checkFinite(Lf_dot, where, "L_dot", vpException::fatalError, {x, y, Z});
  selectRows(Lf, select, L);
  selectRows(Lf_dot, select, L_dot);
}

bool vpFeaturePointSecondOrder::hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const
{
  return dynamic_cast<const vpFeaturePointSecondOrder *>(&other) != nullptr;
}

void vpFeaturePointSecondOrder::print(unsigned int select) const
{
  std::cout << "Point:";
  if (FEATURE_LINE[0] & select)
    std::cout << "  x = " << s[0];
  if (FEATURE_LINE[1] & select)
    std::cout << "  y = " << s[1];
  std::cout << "  Z = " << Z << std::endl;
}

vpFeaturePointSecondOrder *vpFeaturePointSecondOrder::duplicate() const
{
  return new vpFeaturePointSecondOrder;
}

void vpFeaturePointSecondOrder::display(const vpCameraParameters &cam, const vpImage<unsigned char> &I,
                                        const vpColor &color, unsigned int thickness) const
{
  drawCross(cam, I, s[0], s[1], color, thickness);
}

void vpFeaturePointSecondOrder::display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color,
                                        unsigned int thickness) const
{
  drawCross(cam, I, s[0], s[1], color, thickness);
}
