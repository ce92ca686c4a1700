// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <Eigen/Geometry>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/core/vpException.h>

#include "vpFeatureCheck.h"

namespace
{
// Largest | |q| - 1 | accepted for a unit quaternion.
const double unitNormTolerance = 1e-6;
} // namespace

using sovs_detail::skew;

vpFeatureQuaternion::vpFeatureQuaternion() : vpBasicFeatureSecondOrder(), rotation(cdRc), q0(1.)
{
  init();
}

vpFeatureQuaternion::vpFeatureQuaternion(vpFeatureQuaternionRotationRepresentationType r)
    : vpBasicFeatureSecondOrder(), rotation(r), q0(1.)
{
  init();
}

void vpFeatureQuaternion::init()
{
  dim_s = 3;
  nbParameters = 3;
  s.resize(dim_s, true);
  q0 = 1.;
  if (flags == nullptr)
    flags = new bool[nbParameters];
  for (unsigned int i = 0; i < nbParameters; ++i)
    flags[i] = false;
}

void vpFeatureQuaternion::setFeatureQuaternionType(vpFeatureQuaternionRotationRepresentationType r)
{
  rotation = r;
}

void vpFeatureQuaternion::setQuaternion(double w, double x, double y, double z)
{
  if (!std::isfinite(w) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw vpException(vpException::badValue,
                      "vpFeatureQuaternion::buildFrom: the quaternion (%g, %g, %g, %g) is not finite", w, x, y, z);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (std::fabs(n - 1.) > unitNormTolerance)
    throw vpException(vpException::badValue,
                      "vpFeatureQuaternion::buildFrom: the quaternion (%g, %g, %g, %g) has norm %.9g, not 1", w, x, y,
                      z, n);
  // q and -q are the same rotation: keep the one with q0 >= 0, the rotation by at most pi.
  const double sign = (w < 0.) ? -1. : 1.;
  q0 = sign * w / n;
  s[0] = sign * x / n;
  s[1] = sign * y / n;
  s[2] = sign * z / n;
  for (unsigned int i = 0; i < nbParameters; ++i)
    flags[i] = true;
}

void vpFeatureQuaternion::setFromRotation(const double R[3][3])
{
  sovs_detail::checkRotation(R, "vpFeatureQuaternion::buildFrom");

  double w, x, y, z;
  sovs_detail::unitQuaternionOfRotation(R, w, x, y, z);
  setQuaternion(w, x, y, z);
}

vpFeatureQuaternion &vpFeatureQuaternion::buildFrom(const vpRotationMatrix &R)
{
  double Rm[3][3];
  sovs_detail::rotationEntries(R, Rm);
  setFromRotation(Rm);
  return *this;
}

vpFeatureQuaternion &vpFeatureQuaternion::buildFrom(const vpHomogeneousMatrix &M)
{
  double Rm[3][3];
  sovs_detail::rotationEntries(M, Rm);
  setFromRotation(Rm);
  return *this;
}

vpFeatureQuaternion &vpFeatureQuaternion::buildFrom(const vpQuaternionVector &q)
{
  setQuaternion(q.w(), q.x(), q.y(), q.z());
  return *this;
}

vpFeatureQuaternion &vpFeatureQuaternion::buildFrom(double w, double x, double y, double z)
{
  setQuaternion(w, x, y, z);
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
  sovs_detail::checkFiniteResult(Lw_dot, where, "L_dot angular block", {q0, s[0], s[1], s[2]});
  sovs_detail::checkFiniteResult(Lw_cd_dot, where, "L_cd_dot angular block", {q0, s[0], s[1], s[2]});
}

void vpFeatureQuaternion::computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                             InteractionBlock L_dot) const
{
  Eigen::Matrix3d Lw, Lw_dot, Lw_cd, Lw_cd_dot;
  computeAngular(v.tail<3>(), Eigen::Vector3d::Zero(), Lw, Lw_dot, Lw_cd, Lw_cd_dot);
  Eigen::Index row = 0;
  for (unsigned int i = 0; i < 3; ++i)
    if (FEATURE_LINE[i] & select) {
      L.row(row) << 0., 0., 0., Lw.row(i);
      L_dot.row(row) << 0., 0., 0., Lw_dot.row(i);
      ++row;
    }
}

void vpFeatureQuaternion::computeInteractionWithDesiredMotion(const Twist &v, const Twist &v_cd, unsigned int select,
                                                              InteractionBlock L, InteractionBlock L_dot,
                                                              InteractionBlock L_cd, InteractionBlock L_cd_dot) const
{
  Eigen::Matrix3d Lw, Lw_dot, Lw_cd, Lw_cd_dot;
  computeAngular(v.tail<3>(), v_cd.tail<3>(), Lw, Lw_dot, Lw_cd, Lw_cd_dot);
  Eigen::Index row = 0;
  for (unsigned int i = 0; i < 3; ++i)
    if (FEATURE_LINE[i] & select) {
      L.row(row) << 0., 0., 0., Lw.row(i);
      L_dot.row(row) << 0., 0., 0., Lw_dot.row(i);
      L_cd.row(row) << 0., 0., 0., Lw_cd.row(i);
      L_cd_dot.row(row) << 0., 0., 0., Lw_cd_dot.row(i);
      ++row;
    }
}

bool vpFeatureQuaternion::hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const
{
  const vpFeatureQuaternion *q = dynamic_cast<const vpFeatureQuaternion *>(&other);
  return q != nullptr && q->rotation == rotation;
}

void vpFeatureQuaternion::print(unsigned int select) const
{
  std::cout << "Quaternion " << (rotation == cdRc ? "cdRc" : "cRcd") << ": q0 = " << q0;
  const char *names[3] = {"q1", "q2", "q3"};
  for (unsigned int i = 0; i < 3; ++i)
    if (FEATURE_LINE[i] & select)
      std::cout << "  " << names[i] << " = " << s[i];
  std::cout << std::endl;
}

// vpServo::addFeature(s) duplicates s to stand for a zero desired feature: return the identity rotation.
vpFeatureQuaternion *vpFeatureQuaternion::duplicate() const
{
  vpFeatureQuaternion *q = new vpFeatureQuaternion(rotation);
  q->buildFrom(1., 0., 0., 0.);
  return q;
}

void vpFeatureQuaternion::display(const vpCameraParameters &, const vpImage<unsigned char> &, const vpColor &,
                                  unsigned int) const
{
  // An orientation has no image-plane drawing, as for vpFeatureThetaU.
}

void vpFeatureQuaternion::display(const vpCameraParameters &, const vpImage<vpRGBa> &, const vpColor &,
                                  unsigned int) const
{
}

unsigned int vpFeatureQuaternion::selectQ1()
{
  return FEATURE_LINE[0];
}
unsigned int vpFeatureQuaternion::selectQ2()
{
  return FEATURE_LINE[1];
}
unsigned int vpFeatureQuaternion::selectQ3()
{
  return FEATURE_LINE[2];
}
