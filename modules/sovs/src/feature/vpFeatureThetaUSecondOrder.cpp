// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpFeatureThetaUSecondOrder.h>

#include "vpFeatureCheck.h"

namespace
{
// Below this angle (rad) beta and gamma come from their series: the closed forms cancel to about eps / theta^4.
const double seriesAngle = 0.1;

// beta(theta) = (1 - (theta/2) cot(theta/2)) / theta^2 and gamma = beta'(theta) / theta (see the class comment).
void betaGamma(double theta, double &beta, double &gamma)
{
  if (theta < seriesAngle) {
    const double t2 = theta * theta;
    beta = 1. / 12. + t2 * (1. / 720. + t2 * (1. / 30240. + t2 * (1. / 1209600. + t2 / 47900160.)));
    gamma = 1. / 360. + t2 * (1. / 7560. + t2 * (1. / 201600. + t2 / 5987520.));
    return;
  }
  const double sh = std::sin(0.5 * theta), cot = std::cos(0.5 * theta) / sh;
  const double t2 = theta * theta;
  beta = 1. / t2 - cot / (2. * theta);
  gamma = -2. / (t2 * t2) + cot / (2. * t2 * theta) + 1. / (4. * t2 * sh * sh);
}

const char *typeName(vpFeatureThetaUSecondOrder::vpFeatureThetaUSecondOrderRotationRepresentationType r)
{
  return r == vpFeatureThetaUSecondOrder::cdRc ? "cdRc" : "cRcd";
}
} // namespace

using sovs_detail::skew;

vpFeatureThetaUSecondOrder::vpFeatureThetaUSecondOrder() : vpFeatureThetaUSecondOrder(cdRc) {}

vpFeatureThetaUSecondOrder::vpFeatureThetaUSecondOrder(vpFeatureThetaUSecondOrderRotationRepresentationType r)
    : vpFeatureRotationBuilder<vpFeatureThetaUSecondOrder>("vpFeatureThetaUSecondOrder::buildFrom"),
      rotation(sovs_detail::checkedRepresentationType(r, sovs_detail::rotationTypes,
                                                      "vpFeatureThetaUSecondOrder::vpFeatureThetaUSecondOrder"))
{
  init();
}

void vpFeatureThetaUSecondOrder::init()
{
  resetComponents(3, 3);
}

void vpFeatureThetaUSecondOrder::setFeatureThetaUType(vpFeatureThetaUSecondOrderRotationRepresentationType r)
{
  rotation = sovs_detail::checkedRepresentationType(r, sovs_detail::rotationTypes,
                                                    "vpFeatureThetaUSecondOrder::setFeatureThetaUType");
}

double vpFeatureThetaUSecondOrder::getTheta() const
{
  return std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
}

void vpFeatureThetaUSecondOrder::setFromQuaternion(double w, double x, double y, double z)
{
  sovs_detail::checkUnitQuaternion(w, x, y, z, "vpFeatureThetaUSecondOrder::buildFrom");
  // q and -q are the same rotation: the one with w >= 0 turns by theta <= pi. atan2 keeps the angle accurate at
  // both ends, where acos(w) or asin(|v|) would not.
  const double sign = (w < 0.) ? -1. : 1.;
  const double nv = std::sqrt(x * x + y * y + z * z);
  const double theta = 2. * std::atan2(nv, sign * w);
  const double k = nv > 0. ? sign * theta / nv : 0.;
  s[0] = k * x;
  s[1] = k * y;
  s[2] = k * z;
  setFlags();
}

vpFeatureThetaUSecondOrder &vpFeatureThetaUSecondOrder::buildFrom(const vpThetaUVector &tu)
{
  sovs_detail::checkFinite(Eigen::Vector3d(tu[0], tu[1], tu[2]), "vpFeatureThetaUSecondOrder::buildFrom",
                           "the rotation vector tu");
  const double theta = std::sqrt(tu[0] * tu[0] + tu[1] * tu[1] + tu[2] * tu[2]);
  if (theta <= M_PI) {
    for (unsigned int i = 0; i < 3; ++i)
      s[i] = tu[i];
    setFlags();
    return *this;
  }
  // The same rotation by an angle of at most pi: the quaternion (cos(theta/2), sin(theta/2) u), made w >= 0.
  const double c = std::cos(0.5 * theta), k = std::sin(0.5 * theta) / theta;
  setFromQuaternion(c, k * tu[0], k * tu[1], k * tu[2]);
  return *this;
}

void vpFeatureThetaUSecondOrder::computeAngular(const Eigen::Vector3d &w, const Eigen::Vector3d &w_cd,
                                                Eigen::Matrix3d &Lw, Eigen::Matrix3d &Lw_dot, Eigen::Matrix3d &Lw_cd,
                                                Eigen::Matrix3d &Lw_cd_dot) const
{
  checkInitialized("vpFeatureThetaUSecondOrder::computeInteraction");
  const Eigen::Vector3d phi(s[0], s[1], s[2]);
  double beta, gamma;
  betaGamma(phi.norm(), beta, gamma);
  // With A(x) = I + [x]x / 2 + beta [x]x^2 and sigma = +1 for cdRc, -1 for cRcd: L_w = sigma A(sigma phi) and
  // L_cd,w = -sigma A(-sigma phi); their rates follow from A_dot(x; x_dot) with x_dot = +-sigma phi_dot.
  const double sigma = (rotation == cdRc) ? 1. : -1.;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d S = skew(phi), S2 = S * S;
  Lw = sigma * I + 0.5 * S + sigma * beta * S2;
  Lw_cd = -sigma * I + 0.5 * S - sigma * beta * S2;
  const Eigen::Vector3d phi_dot = Lw * w + Lw_cd * w_cd;
  const Eigen::Matrix3d S_dot = skew(phi_dot);
  const Eigen::Matrix3d even = gamma * phi.dot(phi_dot) * S2 + beta * (S_dot * S + S * S_dot);
  Lw_dot = 0.5 * S_dot + sigma * even;
  Lw_cd_dot = 0.5 * S_dot - sigma * even;
  const char *where = "vpFeatureThetaUSecondOrder::computeInteraction";
  sovs_detail::checkFinite(Lw_dot, where, "L_dot angular block", vpException::fatalError, {s[0], s[1], s[2]});
  sovs_detail::checkFinite(Lw_cd_dot, where, "L_cd_dot angular block", vpException::fatalError, {s[0], s[1], s[2]});
}

bool vpFeatureThetaUSecondOrder::hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const
{
  const vpFeatureThetaUSecondOrder *tu = dynamic_cast<const vpFeatureThetaUSecondOrder *>(&other);
  return tu != nullptr && tu->rotation == rotation;
}

void vpFeatureThetaUSecondOrder::print(unsigned int select) const
{
  std::cout << "ThetaU " << typeName(rotation) << ": theta = " << getTheta();
  const char *const names[3] = {"tux", "tuy", "tuz"};
  printSelected(select, names);
}

// vpServo::addFeature(s) duplicates s to stand for a zero desired feature: return the identity rotation.
vpFeatureThetaUSecondOrder *vpFeatureThetaUSecondOrder::duplicate() const
{
  vpFeatureThetaUSecondOrder *tu = new vpFeatureThetaUSecondOrder(rotation);
  tu->buildFrom(vpThetaUVector(0., 0., 0.));
  return tu;
}
