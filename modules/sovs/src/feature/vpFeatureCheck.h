// SPDX-License-Identifier: GPL-3.0-or-later
// Validation shared by the feature classes (internal header).
#ifndef vpFeatureCheck_h
#define vpFeatureCheck_h

#include <cmath>
#include <cstdio>
#include <initializer_list>

#include <Eigen/Core>

#include <visp3/core/vpException.h>

namespace sovs_detail
{
// Largest deviation of R^T R from the identity accepted as a rotation.
const double orthonormalityTolerance = 1e-6;

// Throws vpException::badValue naming where (class::method) and the parameter unless value is finite.
inline void checkFinite(double value, const char *where, const char *name)
{
  if (!std::isfinite(value))
    throw vpException(vpException::badValue, "%s: %s is not finite (%g)", where, name, value);
}

// Throws vpException::badValue unless R is a finite rotation matrix.
inline void checkRotation(const double R[3][3], const char *where)
{
  double worst = 0.;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j) {
      if (!std::isfinite(R[i][j]))
        throw vpException(vpException::badValue, "%s: rotation entry (%u, %u) is not finite (%g)", where, i, j,
                          R[i][j]);
      double dot = 0.;
      for (unsigned int k = 0; k < 3; ++k)
        dot += R[k][i] * R[k][j];
      worst = std::fmax(worst, std::fabs(dot - (i == j ? 1. : 0.)));
    }
  const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
                     R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                     R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
  if (worst > orthonormalityTolerance || det <= 0.)
    throw vpException(vpException::badValue, "%s: the matrix is not a rotation (max |R^T R - I| = %g, det = %g)", where,
                      worst, det);
}

// Throws vpException::fatalError naming the first non-finite entry of a computed block and the feature's parameters:
// finite inputs can still overflow (|t| = 1e300, Z = 1e-300), and no caller must receive such a result silently.
template <typename Derived>
inline void checkFiniteResult(const Eigen::MatrixBase<Derived> &M, const char *where, const char *name,
                              std::initializer_list<double> parameters)
{
  if (M.allFinite())
    return;
  char values[256];
  int used = 0;
  for (double p : parameters)
    if (used >= 0 && used < static_cast<int>(sizeof(values)))
      used += std::snprintf(values + used, sizeof(values) - static_cast<size_t>(used), used ? ", %g" : "%g", p);
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j)))
        throw vpException(vpException::fatalError, "%s: %s(%d, %d) = %g is not finite for the parameters (%s)", where,
                          name, static_cast<int>(i), static_cast<int>(j), M(i, j), values);
}

// The rotation block of a vpRotationMatrix or a vpHomogeneousMatrix, read in place: getRotationMatrix() would
// allocate.
template <typename Matrix> inline void rotationEntries(const Matrix &M, double R[3][3])
{
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      R[i][j] = M[i][j];
}

// The quaternion (w, x, y, z) of a rotation, not yet normalised. Shepperd's method: divide by the largest of the four
// candidates for accuracy at any angle, the half turn included.
inline void quaternionOfRotation(const double R[3][3], double &w, double &x, double &y, double &z)
{
  const double tr = R[0][0] + R[1][1] + R[2][2];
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
}

// The unit quaternion (w, x, y, z) of a rotation: quaternionOfRotation(), normalised.
inline void unitQuaternionOfRotation(const double R[3][3], double &w, double &x, double &y, double &z)
{
  quaternionOfRotation(R, w, x, y, z);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n;
  x /= n;
  y /= n;
  z /= n;
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d &w)
{
  Eigen::Matrix3d S;
  S << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  return S;
}
} // namespace sovs_detail

#endif
