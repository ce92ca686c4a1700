#include <cmath>

#include <Eigen/Geometry>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/visual_features/vpFeatureException.h>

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
    throw vpFeatureException(vpFeatureException::badInitializationError,
                             "vpFeatureQuaternion: the quaternion (%g, %g, %g, %g) is not finite", w, x, y, z);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (std::fabs(n - 1.) > unitNormTolerance)
    throw vpFeatureException(vpFeatureException::badInitializationError,
                             "vpFeatureQuaternion: the quaternion (%g, %g, %g, %g) has norm %.9g, not 1", w, x, y, z,
                             n);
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
  sovs_detail::checkRotation(R, "vpFeatureQuaternion");

  // Shepperd's method: divide by the largest of the four candidates for accuracy at any angle.
  const double tr = R[0][0] + R[1][1] + R[2][2];
  double w, x, y, z;
  if (tr >= R[0][0] && tr >= R[1][1] && tr >= R[2][2]) {
    const double r = std::sqrt(1. + tr);
    w = 0.5 * r;
    x = (R[2][1] - R[1][2]) / (2. * r);
    y = (R[0][2] - R[2][0]) / (2. * r);
    z = (R[1][0] - R[0][1]) / (2. * r);
  } else if (R[0][0] >= R[1][1] && R[0][0] >= R[2][2]) {
    const double r = std::sqrt(1. + R[0][0] - R[1][1] - R[2][2]);
    x = 0.5 * r;
    w = (R[2][1] - R[1][2]) / (2. * r);
    y = (R[0][1] + R[1][0]) / (2. * r);
    z = (R[0][2] + R[2][0]) / (2. * r);
  } else if (R[1][1] >= R[2][2]) {
    const double r = std::sqrt(1. - R[0][0] + R[1][1] - R[2][2]);
    y = 0.5 * r;
    w = (R[0][2] - R[2][0]) / (2. * r);
    x = (R[0][1] + R[1][0]) / (2. * r);
    z = (R[1][2] + R[2][1]) / (2. * r);
  } else {
    const double r = std::sqrt(1. - R[0][0] - R[1][1] + R[2][2]);
    z = 0.5 * r;
    w = (R[1][0] - R[0][1]) / (2. * r);
    x = (R[0][2] + R[2][0]) / (2. * r);
    y = (R[1][2] + R[2][1]) / (2. * r);
  }
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  setQuaternion(w / n, x / n, y / n, z / n);
}

vpFeatureQuaternion &vpFeatureQuaternion::buildFrom(const vpRotationMatrix &R)
{
  double Rm[3][3];
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      Rm[i][j] = R[i][j];
  setFromRotation(Rm);
  return *this;
}

vpFeatureQuaternion &vpFeatureQuaternion::buildFrom(const vpHomogeneousMatrix &M)
{
  // Read the entries in place: vpHomogeneousMatrix::getRotationMatrix() would allocate.
  double Rm[3][3];
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      Rm[i][j] = M[i][j];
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

void vpFeatureQuaternion::computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                             InteractionBlock L_dot) const
{
  checkInitialized("vpFeatureQuaternion");
  const Eigen::Vector3d q(s[0], s[1], s[2]);
  const Eigen::Vector3d w = v.tail<3>();
  // Both types share L_w = sigma/2 (q0 I + sigma [q]x) with sigma = +1 for cdRc (right product q o w) and
  // sigma = -1 for cRcd (left product (-w) o q), and q0_dot = -sigma/2 q^T w.
  const double sigma = (rotation == cdRc) ? 1. : -1.;
  const Eigen::Matrix3d Lw = 0.5 * sigma * (q0 * Eigen::Matrix3d::Identity() + sigma * skew(q));
  const Eigen::Vector3d q_dot = Lw * w;
  const double q0_dot = -0.5 * sigma * q.dot(w);
  const Eigen::Matrix3d Lw_dot = 0.5 * sigma * (q0_dot * Eigen::Matrix3d::Identity() + sigma * skew(q_dot));

  Eigen::Index row = 0;
  for (unsigned int i = 0; i < 3; ++i) {
    if (!(FEATURE_LINE[i] & select))
      continue;
    L.row(row).head<3>().setZero();
    L.row(row).tail<3>() = Lw.row(i);
    L_dot.row(row).head<3>().setZero();
    L_dot.row(row).tail<3>() = Lw_dot.row(i);
    ++row;
  }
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
