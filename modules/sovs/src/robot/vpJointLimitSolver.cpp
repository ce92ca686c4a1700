// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpJointLimitSolver.cpp
  \brief The box complementarity problem of joint speed and range limits, solved by an active set.
*/
#include <visp3/sovs/vpJointLimitSolver.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include <visp3/core/vpException.h>

vpJointLimitSolver::vpJointLimitSolver(unsigned int n_)
{
  resize(n_);
}

void vpJointLimitSolver::resize(unsigned int n_)
{
  if (n_ > static_cast<unsigned int>(max_size)) {
    throw vpException(vpException::dimensionError, "vpJointLimitSolver::resize: %u joints, at most %d are supported",
                      n_, max_size);
  }
  n = n_;
  const Eigen::Index ne = static_cast<Eigen::Index>(n);
  W = SmallMatrix::Zero(ne, ne);
  lambda_all = v_new = SmallVector::Zero(ne);
  bound.assign(n, 0);
  active.assign(n, 0);
  known.assign(n, false);
  iterations = 0;
}

void vpJointLimitSolver::checkProblem(const char *where, const Eigen::Ref<const Eigen::VectorXd> &v,
                                      const Eigen::Ref<const Eigen::VectorXd> &v_lo,
                                      const Eigen::Ref<const Eigen::VectorXd> &v_hi, Eigen::Index lambda_size) const
{
  const Eigen::Index ne = static_cast<Eigen::Index>(n);
  const Eigen::Index sizes[4] = {v.size(), v_lo.size(), v_hi.size(), lambda_size};
  const char *names[4] = {"v", "v_lo", "v_hi", "lambda"};
  for (int k = 0; k < 4; ++k) {
    if (sizes[k] != ne) {
      throw vpException(vpException::dimensionError, "vpJointLimitSolver::%s: %s has size %ld, expected %u", where,
                        names[k], static_cast<long>(sizes[k]), n);
    }
  }
  for (Eigen::Index i = 0; i < ne; ++i) {
    if (!std::isfinite(v(i))) {
      throw vpException(vpException::badValue, "vpJointLimitSolver::%s: v[%ld] = %g is not finite", where,
                        static_cast<long>(i), v(i));
    }
    if (std::isnan(v_lo(i)) || std::isnan(v_hi(i)) || v_lo(i) > v_hi(i)) {
      throw vpException(vpException::badValue,
                        "vpJointLimitSolver::%s: joint %ld has the bounds v_lo = %g > v_hi = %g or a NaN bound", where,
                        static_cast<long>(i), v_lo(i), v_hi(i));
    }
  }
}

void vpJointLimitSolver::fetchColumn(const ResponseColumn &column, unsigned int j)
{
  if (known[j]) {
    return;
  }
  column(j, W.col(j));
  for (unsigned int i = 0; i < n; ++i) {
    if (!std::isfinite(W(i, j))) {
      throw vpException(vpException::badValue,
                        "vpJointLimitSolver::solveByColumns: the response W(%u, %u) = %g is not finite", i, j, W(i, j));
    }
  }
  known[j] = true;
}

bool vpJointLimitSolver::solveByColumns(const ResponseColumn &column, const Eigen::Ref<const Eigen::VectorXd> &v,
                                        const Eigen::Ref<const Eigen::VectorXd> &v_lo,
                                        const Eigen::Ref<const Eigen::VectorXd> &v_hi,
                                        Eigen::Ref<Eigen::VectorXd> lambda)
{
  checkProblem("solveByColumns", v, v_lo, v_hi, lambda.size());
  std::fill(known.begin(), known.end(), false);
  std::fill(bound.begin(), bound.end(), 0);
  lambda_all.setZero();
  bool optimal = false;
  iterations = 0;
  for (unsigned int iteration = 0; iteration < 4 * n; ++iteration) {
    ++iterations;
    Eigen::Index ns = 0;
    for (unsigned int i = 0; i < n; ++i) {
      if (bound[i] != 0) {
        active[static_cast<size_t>(ns++)] = i;
      }
    }
    lambda_all.setZero();
    if (ns > 0) {
      Wss.resize(ns, ns);
      rhs_s.resize(ns);
      for (Eigen::Index a = 0; a < ns; ++a) {
        const unsigned int ia = active[static_cast<size_t>(a)];
        fetchColumn(column, ia);
        rhs_s(a) = (bound[ia] > 0 ? v_hi(ia) : v_lo(ia)) - v(ia);
      }
      for (Eigen::Index a = 0; a < ns; ++a) {
        for (Eigen::Index b = 0; b < ns; ++b) {
          Wss(a, b) = W(active[static_cast<size_t>(a)], active[static_cast<size_t>(b)]);
        }
      }
      const Eigen::LDLT<SmallMatrix> Wss_ldlt(Wss);
      if (Wss_ldlt.info() != Eigen::Success || !(Wss_ldlt.vectorD().minCoeff() > 0.0)) {
        throw vpException(
            vpException::badValue,
            "vpJointLimitSolver::solveByColumns: the response of the %ld held joints is not positive definite "
            "(smallest pivot %g)",
            static_cast<long>(ns), Wss_ldlt.vectorD().minCoeff());
      }
      lambda_s = Wss_ldlt.solve(rhs_s);
      for (Eigen::Index a = 0; a < ns; ++a) {
        lambda_all(active[static_cast<size_t>(a)]) = lambda_s(a);
      }
    }
    v_new = v;
    for (Eigen::Index a = 0; a < ns; ++a) {
      const unsigned int ia = active[static_cast<size_t>(a)];
      v_new += W.col(ia) * lambda_all(ia);
    }
    // A force that pulls towards its bound means the joint is kept inside by the others: release it.
    int release = -1;
    double worst = 0.0;
    for (Eigen::Index a = 0; a < ns; ++a) {
      const unsigned int ia = active[static_cast<size_t>(a)];
      const double wrong = bound[ia] > 0 ? lambda_all(ia) : -lambda_all(ia);
      if (wrong > worst) {
        worst = wrong;
        release = static_cast<int>(ia);
      }
    }
    if (release >= 0) {
      bound[static_cast<unsigned int>(release)] = 0;
      continue;
    }
    int add = -1;
    worst = 0.0;
    for (unsigned int i = 0; i < n; ++i) {
      if (bound[i] != 0) {
        continue;
      }
      const double excess = std::max(v_new(i) - v_hi(i), v_lo(i) - v_new(i));
      if (excess > worst) {
        worst = excess;
        add = static_cast<int>(i);
      }
    }
    if (add < 0) {
      optimal = true;
      break;
    }
    bound[static_cast<unsigned int>(add)] = v_new(add) > v_hi(add) ? 1 : -1;
  }
  lambda = lambda_all;
  return optimal;
}

bool vpJointLimitSolver::solve(const Eigen::Ref<const Eigen::MatrixXd> &W_in,
                               const Eigen::Ref<const Eigen::VectorXd> &v,
                               const Eigen::Ref<const Eigen::VectorXd> &v_lo,
                               const Eigen::Ref<const Eigen::VectorXd> &v_hi, Eigen::Ref<Eigen::VectorXd> lambda)
{
  if (W_in.rows() != static_cast<Eigen::Index>(n) || W_in.cols() != static_cast<Eigen::Index>(n)) {
    throw vpException(vpException::dimensionError, "vpJointLimitSolver::solve: W is %ld x %ld, expected %u x %u",
                      static_cast<long>(W_in.rows()), static_cast<long>(W_in.cols()), n, n);
  }
  checkProblem("solve", v, v_lo, v_hi, lambda.size());
  if (!W_in.allFinite()) {
    throw vpException(vpException::badValue, "vpJointLimitSolver::solve: W has a value that is not finite");
  }
  const double scale = W_in.cwiseAbs().maxCoeff();
  const double asymmetry = (W_in - W_in.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-12 * scale) {
    throw vpException(vpException::badValue, "vpJointLimitSolver::solve: W is not symmetric (|W - W^T| = %g)",
                      asymmetry);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(W_in);
  if (n > 0 && (llt.info() != Eigen::Success || !(llt.matrixLLT().diagonal().minCoeff() > 0.0))) {
    throw vpException(vpException::badValue, "vpJointLimitSolver::solve: W is not positive definite");
  }
  return solveByColumns([&W_in](unsigned int j, Eigen::Ref<Eigen::VectorXd> col) { col = W_in.col(j); }, v, v_lo, v_hi,
                        lambda);
}
