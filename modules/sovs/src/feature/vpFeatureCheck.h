// SPDX-License-Identifier: GPL-3.0-or-later
// Validation shared by the features, the pose filter and the computed torque (internal header).
#ifndef vpFeatureCheck_h
#define vpFeatureCheck_h

#include <cmath>
#include <cstdio>
#include <initializer_list>

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpException.h>
#include <visp3/sovs/vpEigenViSP.h>

namespace sovs_detail
{
// Largest deviation of R^T R from the identity accepted as a rotation.
const double orthonormalityTolerance = 1e-6;

// True if every entry of M is finite: x * 0 is 0 for a finite x and NaN for an infinite or NaN one, and the sum of
// those products vectorises, where Eigen's allFinite() compares entry by entry.
template <typename Derived> bool allFinite(const Eigen::MatrixBase<Derived> &M)
{
  return (M.array() * 0.).sum() == 0.;
}

// The exception of checkFinite(), kept out of line from its test.
template <typename Derived>
void throwNotFinite(const Eigen::MatrixBase<Derived> &M, const char *where, const char *name, int code,
                    std::initializer_list<double> parameters)
{
  char context[256] = "";
  int used = 0;
  for (double p : parameters)
    if (used >= 0 && used < static_cast<int>(sizeof(context)))
      used += std::snprintf(context + used, sizeof(context) - static_cast<size_t>(used),
                            used ? ", %g" : " for the parameters (%g", p);
  if (used > 0 && used < static_cast<int>(sizeof(context)) - 1)
    std::snprintf(context + used, sizeof(context) - static_cast<size_t>(used), ")");
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      if (std::isfinite(M(i, j)))
        continue;
      char index[64] = "";
      if (M.cols() > 1)
        std::snprintf(index, sizeof(index), "(%d, %d)", static_cast<int>(i), static_cast<int>(j));
      else if (M.rows() > 1)
        std::snprintf(index, sizeof(index), "[%d]", static_cast<int>(i));
      throw vpException(code, "%s: %s%s = %g is not finite%s", where, name, index, M(i, j), context);
    }
}

// Throws `code` naming where (class::method), the value `name` and its first entry that is not finite, with its
// index: name = x for a scalar, name[i] for a column, name(i, j) for a matrix. `code` is vpException::badValue for an
// input, vpException::fatalError for a computed result, which finite inputs can still overflow (|t| = 1e300,
// Z = 1e-300); the parameters it was computed from, if given, end the message.
template <typename Derived>
inline void checkFinite(const Eigen::MatrixBase<Derived> &M, const char *where, const char *name,
                        int code = vpException::badValue, std::initializer_list<double> parameters = {})
{
  if (!allFinite(M))
    throwNotFinite(M, where, name, code, parameters);
}

// checkFinite() of one value.
inline void checkFinite(double value, const char *where, const char *name)
{
  checkFinite(Eigen::Matrix<double, 1, 1>::Constant(value), where, name);
}

// Refuses a representation type (an enumeration's value, passed as an int) outside 0 .. count - 1: badValue naming
// it and the types expected.
inline void checkRepresentationType(int type, int count, const char *what, const char *expected, const char *where)
{
  if (type < 0 || type >= count)
    throw vpException(vpException::badValue, "%s: unknown %s type %d (expected %s)", where, what, type, expected);
}

// The enumeration of a feature's representation types, as checkRepresentationType() names it.
struct RepresentationTypes {
  int count;
  const char *what, *expected;
};
// The rotation features' cdRc and cRcd.
const RepresentationTypes rotationTypes = {2, "rotation", "cdRc or cRcd"};
// The translation feature's cdMc, cMcd and cMo.
const RepresentationTypes translationTypes = {3, "translation", "cdMc, cMcd or cMo"};

// \e type, once checkRepresentationType() has accepted it as one of \e types: for a constructor's initialiser list
// and a setter.
template <typename Enum> Enum checkedRepresentationType(Enum type, const RepresentationTypes &types, const char *where)
{
  checkRepresentationType(static_cast<int>(type), types.count, types.what, types.expected, where);
  return type;
}

// The 6 values of a twist or an acceleration (linear, angular); dimensionError for another size, badValue for a value
// that is not finite.
inline Eigen::Matrix<double, 6, 1> toVector6(const vpColVector &x, const char *where, const char *name)
{
  if (x.size() != 6)
    throw vpException(vpException::dimensionError, "%s: %s must have 6 values (linear, angular), got %u", where, name,
                      x.size());
  checkFinite(sovs::asEigen(x), where, name);
  return sovs::asEigen(x);
}

// Throws vpException::badValue unless (w, x, y, z) is a finite quaternion of norm 1 within unitNormTolerance.
inline void checkUnitQuaternion(double w, double x, double y, double z, const char *where)
{
  // Largest | |q| - 1 | accepted for a unit quaternion.
  const double unitNormTolerance = 1e-6;
  if (!std::isfinite(w) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw vpException(vpException::badValue, "%s: the quaternion (%g, %g, %g, %g) is not finite", where, w, x, y, z);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (std::fabs(n - 1.) > unitNormTolerance)
    throw vpException(vpException::badValue, "%s: the quaternion (%g, %g, %g, %g) has norm %.9g, not 1", where, w, x, y,
                      z, n);
}

// Throws vpException::badValue unless R is a finite rotation matrix.
inline void checkRotation(const double R[3][3], const char *where)
{
  checkFinite(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&R[0][0]), where, "R");
  // R^T R is symmetric: its upper triangle has every entry. The entries are finite, so a comparison takes the
  // maximum (std::fmax would be a call).
  double worst = 0.;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = i; j < 3; ++j) {
      double dot = 0.;
      for (unsigned int k = 0; k < 3; ++k)
        dot += R[k][i] * R[k][j];
      const double deviation = std::fabs(dot - (i == j ? 1. : 0.));
      if (deviation > worst)
        worst = deviation;
    }
  const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
                     R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                     R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
  if (worst > orthonormalityTolerance || det <= 0.)
    throw vpException(vpException::badValue, "%s: the matrix is not a rotation (max |R^T R - I| = %g, det = %g)", where,
                      worst, det);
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
