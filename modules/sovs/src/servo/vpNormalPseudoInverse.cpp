// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <visp3/core/vpException.h>

#include "vpNormalPseudoInverse.h"

namespace
{
typedef Eigen::Matrix<double, 6, 6> Matrix6;
typedef Eigen::Matrix<double, 6, 1> Vector6;

/*
  The dot product of two columns of n values as Eigen 3.4 reduces it with SSE2 packets of two (the lazy product
  L^T L): lanes 0 and 1 summed apart, over two packets at a time, then together, then the odd last value. Written out,
  the normal matrix costs its 21 distinct entries instead of 36 evaluations, to the bit the same. n >= 1.
*/
double columnDot(const double *a, const double *b, Eigen::Index n)
{
  if (n < 2)
    return a[0] * b[0];
  const Eigen::Index end = (n / 2) * 2, end2 = (n / 4) * 4;
  double r0 = a[0] * b[0], r0b = a[1] * b[1];
  if (end > 2) {
    double r1 = a[2] * b[2], r1b = a[3] * b[3];
    for (Eigen::Index k = 4; k < end2; k += 4) {
      r0 += a[k] * b[k];
      r0b += a[k + 1] * b[k + 1];
      r1 += a[k + 2] * b[k + 2];
      r1b += a[k + 3] * b[k + 3];
    }
    r0 += r1;
    r0b += r1b;
    if (end > end2) {
      r0 += a[end2] * b[end2];
      r0b += a[end2 + 1] * b[end2 + 1];
    }
  }
  double res = r0 + r0b;
  for (Eigen::Index k = end; k < n; ++k)
    res += a[k] * b[k];
  return res;
}

/*
  X = (L L^T)^-1 from the lower Cholesky factor L (the lower triangle of LLT), column by column: forward then back
  substitution against the identity. The operations are those of Eigen 3.4's triangular solve of a 6 x 6 right-hand
  side (LLT::solve(Identity)), in its order: panels of four rows solved in place with the reciprocal of the diagonal,
  the remaining rows updated by one dot product each, so the result is the same to the bit, without the packing and
  blocking that the generic solver spends on a matrix this small.
*/
void choleskyInverse(const Matrix6 &L, Matrix6 &X)
{
  double a[6];
  for (int i = 0; i < 6; ++i)
    a[i] = 1. / L(i, i);
  for (int j = 0; j < 6; ++j) {
    double x[6] = {0., 0., 0., 0., 0., 0.};
    x[j] = 1.;
    // L y = e_j: rows 0 to 3 in place, then rows 4 and 5 less their dot product with them, then the 2 x 2 panel.
    for (int i = 0; i < 4; ++i) {
      x[i] *= a[i];
      for (int r = i + 1; r < 4; ++r)
        x[r] -= x[i] * L(r, i);
    }
    for (int r = 4; r < 6; ++r)
      x[r] -= L(r, 0) * x[0] + L(r, 1) * x[1] + L(r, 2) * x[2] + L(r, 3) * x[3];
    x[4] *= a[4];
    x[5] -= x[4] * L(5, 4);
    x[5] *= a[5];
    // L^T x = y: rows 5 to 2 by dot products with the rows below, then rows 0 and 1 less their dot product with
    // rows 2 to 5, then the 2 x 2 panel. Row 5 of L^T is its diagonal alone.
    x[5] *= a[5];
    x[4] = (x[4] - L(5, 4) * x[5]) * a[4];
    x[3] = (x[3] - (L(4, 3) * x[4] + L(5, 3) * x[5])) * a[3];
    x[2] = (x[2] - (L(3, 2) * x[3] + L(4, 2) * x[4] + L(5, 2) * x[5])) * a[2];
    for (int r = 0; r < 2; ++r)
      x[r] -= L(2, r) * x[2] + L(3, r) * x[3] + L(4, r) * x[4] + L(5, r) * x[5];
    x[1] *= a[1];
    x[0] = (x[0] - L(1, 0) * x[1]) * a[0];
    for (int i = 0; i < 6; ++i)
      X(i, j) = x[i];
  }
}
} // namespace

namespace sovs_detail
{
unsigned int normalPseudoInverse(const Eigen::Matrix<double, Eigen::Dynamic, 6> &L, double threshold,
                                 Eigen::Matrix<double, 6, Eigen::Dynamic> &Lp, const char *where)
{
  Matrix6 A;
  for (int j = 0; j < 6; ++j)
    for (int i = j; i < 6; ++i)
      A(i, j) = A(j, i) = columnDot(L.col(i).data(), L.col(j).data(), L.rows());
  if (!A.allFinite())
    throw vpException(vpException::fatalError,
                      "%s: L^T L is not finite (the interaction matrix reaches %g): check the features", where,
                      L.cwiseAbs().maxCoeff());

  // Well-conditioned case (all PBVS and IBVS tasks away from singularities): invert by Cholesky. The 1-norm
  // condition number is within a factor 6 of lambda_max / lambda_min; below 1e10 every singular value is far above
  // the truncation threshold, so the eigen route below would keep them all and give the same result.
  const Eigen::LLT<Matrix6> llt(A);
  if (llt.info() == Eigen::Success) {
    Matrix6 Ainv;
    choleskyInverse(llt.matrixLLT(), Ainv);
    const double cond = A.cwiseAbs().colwise().sum().maxCoeff() * Ainv.cwiseAbs().colwise().sum().maxCoeff();
    if (std::isfinite(cond) && cond < 1e10) {
      // Lazy products keep Eigen's blocked GEMM, made for large matrices, out of these 6 x n ones.
      Lp.noalias() = Ainv.lazyProduct(L.transpose());
      return 6;
    }
  }

  // Near a singularity: drop the singular values sigma_i <= threshold * sigma_max, i.e. the eigenvalues of L^T L
  // below threshold^2 * lambda_max, so that the command stays finite.
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig(A);
  const Vector6 &lambda = eig.eigenvalues(); // increasing order
  const double lambda_max = lambda[5];
  Vector6 inv = Vector6::Zero();
  unsigned int rank = 0;
  if (lambda_max > 0.) {
    const double cut = threshold * threshold * lambda_max;
    for (int i = 0; i < 6; ++i)
      if (lambda[i] > cut) {
        inv[i] = 1. / lambda[i];
        ++rank;
      }
  }
  const Matrix6 &V = eig.eigenvectors();
  const Matrix6 Ainv = V * inv.asDiagonal() * V.transpose();
  Lp.noalias() = Ainv.lazyProduct(L.transpose());
  return rank;
}
} // namespace sovs_detail
