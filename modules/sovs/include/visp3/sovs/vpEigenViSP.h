// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpEigenViSP.h
  \brief Copies and views between Eigen's vectors and matrices and ViSP's vpColVector and vpMatrix.
*/
#ifndef vpEigenViSP_h
#define vpEigenViSP_h

#include <type_traits>

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>

/*!
  \brief The conversions at the boundary between sovs's Eigen kernels and ViSP's types.

  The public classes take and return ViSP types; their hot paths compute in fixed-size Eigen. These functions are
  the one place where one becomes the other. Unlike ViSP's vp::eigen2visp() (visp3/core/vpEigenConversion.h), which
  takes an Eigen::MatrixXd and includes Eigen/Dense, they accept any Eigen expression, fixed-size blocks included,
  without a dynamic temporary, and need Eigen/Core only. Every conversion is an exact copy of the entries.
*/
namespace sovs
{
/*!
  A vpColVector holding the entries of the Eigen column vector \e x.
  \param x [in] : Any Eigen expression with one column at compile time.
*/
template <typename Derived>
typename std::enable_if<Derived::ColsAtCompileTime == 1, vpColVector>::type toVisp(const Eigen::MatrixBase<Derived> &x)
{
  vpColVector out(static_cast<unsigned int>(x.rows()));
  Eigen::Map<Eigen::VectorXd>(out.data, x.rows()) = x;
  return out;
}

/*!
  A vpMatrix holding the entries of the Eigen matrix \e M (ViSP stores it row by row).
  \param M [in] : Any Eigen expression that is not a column vector at compile time.
*/
template <typename Derived>
typename std::enable_if<Derived::ColsAtCompileTime != 1, vpMatrix>::type toVisp(const Eigen::MatrixBase<Derived> &M)
{
  vpMatrix out(static_cast<unsigned int>(M.rows()), static_cast<unsigned int>(M.cols()));
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.data, M.rows(), M.cols()) = M;
  return out;
}

/*!
  A read-only Eigen view of the entries of \e x, without a copy; it binds to an Eigen::Ref<const Eigen::VectorXd>.
  Valid while \e x is alive and not resized.
*/
inline Eigen::Map<const Eigen::VectorXd> asEigen(const vpColVector &x)
{
  return Eigen::Map<const Eigen::VectorXd>(x.data, static_cast<Eigen::Index>(x.size()));
}

/*!
  A read-only Eigen view of the entries of \e M (row-major), without a copy. Valid while \e M is alive and not
  resized.
*/
inline Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
asEigen(const vpMatrix &M)
{
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      M.data, static_cast<Eigen::Index>(M.getRows()), static_cast<Eigen::Index>(M.getCols()));
}
} // namespace sovs

#endif
