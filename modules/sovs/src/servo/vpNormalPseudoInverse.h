// SPDX-License-Identifier: GPL-3.0-or-later
// The pseudo-inverse of vpServoSecondOrder (internal header): through the 6x6 normal matrix, fixed size, without
// allocation.
#ifndef vpNormalPseudoInverse_h
#define vpNormalPseudoInverse_h

#include <Eigen/Core>

namespace sovs_detail
{
/*
  L^+ = (L^T L)^+ L^T for an n x 6 matrix L. A Cholesky solve when L^T L is well conditioned (1-norm condition number
  below 1e10), otherwise its eigen decomposition, dropping the singular values of L below threshold times the largest
  one. Writes Lp (6 x n, already of that size) and returns the rank kept. Throws vpException::fatalError, naming
  where, if L^T L is not finite; Lp is then unchanged.
*/
unsigned int normalPseudoInverse(const Eigen::Matrix<double, Eigen::Dynamic, 6> &L, double threshold,
                                 Eigen::Matrix<double, 6, Eigen::Dynamic> &Lp, const char *where);
} // namespace sovs_detail

#endif
