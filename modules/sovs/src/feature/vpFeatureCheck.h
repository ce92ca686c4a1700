// Validation shared by the feature classes (internal header).
#ifndef vpFeatureCheck_h
#define vpFeatureCheck_h

#include <cmath>

#include <Eigen/Core>

#include <visp3/visual_features/vpFeatureException.h>

namespace sovs_detail
{
// Largest deviation of R^T R from the identity accepted as a rotation.
const double orthonormalityTolerance = 1e-6;

inline void checkFinite(double value, const char *feature, const char *name)
{
  if (!std::isfinite(value))
    throw vpFeatureException(vpFeatureException::badInitializationError, "%s: %s is not finite (%g)", feature, name,
                             value);
}

// Throws vpFeatureException::badInitializationError unless R is a finite rotation matrix.
inline void checkRotation(const double R[3][3], const char *feature)
{
  double worst = 0.;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j) {
      if (!std::isfinite(R[i][j]))
        throw vpFeatureException(vpFeatureException::badInitializationError,
                                 "%s: rotation entry (%u, %u) is not finite (%g)", feature, i, j, R[i][j]);
      double dot = 0.;
      for (unsigned int k = 0; k < 3; ++k)
        dot += R[k][i] * R[k][j];
      worst = std::fmax(worst, std::fabs(dot - (i == j ? 1. : 0.)));
    }
  const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
                     R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                     R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
  if (worst > orthonormalityTolerance || det <= 0.)
    throw vpFeatureException(vpFeatureException::badInitializationError,
                             "%s: the matrix is not a rotation (max |R^T R - I| = %g, det = %g)", feature, worst, det);
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d &w)
{
  Eigen::Matrix3d S;
  S << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  return S;
}
} // namespace sovs_detail

#endif
