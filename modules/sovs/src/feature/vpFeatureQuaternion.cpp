// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <Eigen/Geometry>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/core/vpException.h>

#include "vpFeatureCheck.h"

using sovs_detail::skew;

vpFeatureQuaternion::vpFeatureQuaternion() : vpFeatureQuaternion(cdRc) {}

vpFeatureQuaternion::vpFeatureQuaternion(vpFeatureQuaternionRotationRepresentationType r)
    : vpFeatureRotationBuilder<vpFeatureQuaternion>("vpFeatureQuaternion::buildFrom"),
      rotation(sovs_detail::checkedRepresentationType(r, sovs_detail::rotationTypes,
                                                      "vpFeatureQuaternion::vpFeatureQuaternion")),
      q0(1.)
{
  init();
}

void vpFeatureQuaternion::init()
{
  resetComponents(3, 3);
  q0 = 1.;
}

void vpFeatureQuaternion::setFeatureQuaternionType(vpFeatureQuaternionRotationRepresentationType r)
{
  rotation = sovs_detail::checkedRepresentationType(r, sovs_detail::rotationTypes,
                                                    "vpFeatureQuaternion::setFeatureQuaternionType");
}

void vpFeatureQuaternion::setFromQuaternion(double w, double x, double y, double z)
{
  sovs_detail::checkUnitQuaternion(w, x, y, z, "vpFeatureQuaternion::buildFrom");
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  // q and -q are the same rotation: keep the one with q0 >= 0, the rotation by at most pi.
  const double sign = (w < 0.) ? -1. : 1.;
  q0 = sign * w / n;
  s[0] = sign * x / n;
  s[1] = sign * y / n;
  s[2] = sign * z / n;
  setFlags();
}

vpFeatureQuaternion &vpFeatureQuaternion::buildFrom(double w, double x, double y, double z)
{
  setFromQuaternion(w, x, y, z);
  return *this;
}

void vpFeatureQuaternion::computeAngular(const Eigen::Vector3d &w, const Eigen::Vector3d &w_cd, Eigen::Matrix3d &Lw,
                                         Eigen::Matrix3d &Lw_dot, Eigen::Matrix3d &Lw_cd,
                                         Eigen::Matrix3d &Lw_cd_dot) const
{
  checkInitialized("vpFeatureQuaternion::computeInteraction");
  const Eigen::Vector3d q(s[0], s[1], s[2]);
  // Both types share L_w = sigma/2 (q0 I + sigma [q]x) and L_cd,w = -sigma/2 (q0 I - sigma [q]x), with sigma = +1 for
  // cdRc (q_dot = q o w / 2 - w* o q / 2) and sigma = -1 for cRcd (the conjugate), and q0_dot = -sigma/2 q^T (w - w*).
  const double sigma = (rotation == cdRc) ? 1. : -1.;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Lw = 0.5 * sigma * (q0 * I + sigma * skew(q));
  Lw_cd = -0.5 * sigma * (q0 * I - sigma * skew(q));
  const Eigen::Vector3d q_dot = Lw * w + Lw_cd * w_cd;
  const double q0_dot = -0.5 * sigma * q.dot(w - w_cd);
  Lw_dot = 0.5 * sigma * (q0_dot * I + sigma * skew(q_dot));
  Lw_cd_dot = -0.5 * sigma * (q0_dot * I - sigma * skew(q_dot));
  const char *where = "vpFeatureQuaternion::computeInteraction";
  sovs_detail::checkFinite(Lw_dot, where, "L_dot angular block", vpException::fatalError, {q0, s[0], s[1], s[2]});
  sovs_detail::checkFinite(Lw_cd_dot, where, "L_cd_dot angular block", vpException::fatalError, {q0, s[0], s[1], s[2]});
}

bool vpFeatureQuaternion::hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const
{
  const vpFeatureQuaternion *q = dynamic_cast<const vpFeatureQuaternion *>(&other);
  return q != nullptr && q->rotation == rotation;
}

void vpFeatureQuaternion::print(unsigned int select) const
{
  std::cout << "Quaternion " << (rotation == cdRc ? "cdRc" : "cRcd") << ": q0 = " << q0;
  const char *const names[3] = {"q1", "q2", "q3"};
  printSelected(select, names);
}

// vpServo::addFeature(s) duplicates s to stand for a zero desired feature: return the identity rotation.
vpFeatureQuaternion *vpFeatureQuaternion::duplicate() const
{
  vpFeatureQuaternion *q = new vpFeatureQuaternion(rotation);
  q->buildFrom(1., 0., 0., 0.);
  return q;
}
