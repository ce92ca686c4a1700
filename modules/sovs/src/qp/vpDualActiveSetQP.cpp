// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpDualActiveSetQP.cpp
  \brief Goldfarb-Idnani dual active-set method on a preallocated workspace.
*/
#include <visp3/sovs/vpDualActiveSetQP.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <visp3/core/vpException.h>

namespace
{
const double inf = std::numeric_limits<double>::infinity();

// Relative size of the part of a new normal outside the span of the active ones below which it counts as a
// combination of them (z = 0): the rounding of the Givens updates is of order 1e-16 per rotation.
const double dependence_tolerance = 1e-10;

void checkSize(const char *name, Eigen::Index rows, Eigen::Index cols, Eigen::Index rows_expected,
               Eigen::Index cols_expected)
{
  if (rows != rows_expected || cols != cols_expected) {
    std::ostringstream os;
    os << "vpDualActiveSetQP::solve: " << name << " is " << rows << " x " << cols << ", expected " << rows_expected
       << " x " << cols_expected;
    throw vpException(vpException::dimensionError, os.str());
  }
}

template <typename Derived> void checkFiniteEntries(const char *name, const Eigen::MatrixBase<Derived> &M)
{
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j))) {
        std::ostringstream os;
        os << "vpDualActiveSetQP::solve: " << name << "(" << i << ", " << j << ") = " << M(i, j) << " is not finite";
        throw vpException(vpException::badValue, os.str());
      }
}

// The Givens rotation (c, s) with c a + s b = hypot(a, b) and -s a + c b = 0, applied to columns j and j + 1 of J.
void rotateColumns(Eigen::MatrixXd &J, int n, int j, double c, double s)
{
  for (int k = 0; k < n; ++k) {
    const double a = J(k, j), b = J(k, j + 1);
    J(k, j) = c * a + s * b;
    J(k, j + 1) = -s * a + c * b;
  }
}

// out = J^T v over the first n rows and columns of J.
template <typename Vector>
void transposedProduct(const Eigen::MatrixXd &J, const Vector &v, int n, Eigen::VectorXd &out)
{
  for (int j = 0; j < n; ++j) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
      sum += J(i, j) * v(i);
    out(j) = sum;
  }
}

// out = J_2 v_2 (Negate: -J_2 v_2, each term subtracted in turn), with J_2 the columns first..n-1 of J and v_2 the
// same entries of v.
template <bool Negate>
void trailingColumnsProduct(const Eigen::MatrixXd &J, const Eigen::VectorXd &v, int first, int n, Eigen::VectorXd &out)
{
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int j = first; j < n; ++j) {
      if (Negate)
        sum -= J(i, j) * v(j);
      else
        sum += J(i, j) * v(j);
    }
    out(i) = sum;
  }
}
} // namespace

vpDualActiveSetQP::vpDualActiveSetQP(unsigned int n, unsigned int m_eq, unsigned int m_in)
    : cap_n(0), cap_eq(0), cap_in(0), tolerance(1e-12), max_iter(1), status(optimal), iterations(0), active_in(0),
      lambda_in(), lambda_eq(), was_active(), warm_n(-1), warm_eq(-1), warm_in(-1), L(), J(), R(), xw(), d(), z(), r(),
      u(), s(), active(), q(0)
{
  resize(n, m_eq, m_in);
}

void vpDualActiveSetQP::resize(unsigned int n, unsigned int m_eq, unsigned int m_in)
{
  if (n == 0)
    throw vpException(vpException::badValue, "vpDualActiveSetQP::resize: the number of variables n = 0 must be > 0");
  cap_n = static_cast<int>(n);
  cap_eq = static_cast<int>(m_eq);
  cap_in = static_cast<int>(m_in);
  max_iter = 10u * (n + m_eq + m_in);
  L = J = R = Eigen::MatrixXd::Zero(cap_n, cap_n);
  xw = d = z = r = u = Eigen::VectorXd::Zero(cap_n);
  s = Eigen::VectorXd::Zero(cap_in);
  active = Eigen::VectorXi::Zero(cap_n);
  lambda_in = Eigen::VectorXd::Zero(cap_in);
  lambda_eq = Eigen::VectorXd::Zero(cap_eq);
  was_active = Eigen::VectorXi::Zero(cap_in);
  resetActiveSet();
  status = optimal;
  iterations = active_in = 0;
}

void vpDualActiveSetQP::resetActiveSet()
{
  was_active.setZero();
  warm_n = warm_eq = warm_in = -1;
}

void vpDualActiveSetQP::setTolerance(double tol)
{
  if (!(std::isfinite(tol) && tol > 0.0))
    throw vpException(vpException::badValue, "vpDualActiveSetQP::setTolerance: tol = %g must be finite and > 0", tol);
  tolerance = tol;
}

void vpDualActiveSetQP::setMaxIterations(unsigned int max_iterations)
{
  if (max_iterations == 0)
    throw vpException(vpException::badValue, "vpDualActiveSetQP::setMaxIterations: max_iterations = 0 must be > 0");
  max_iter = max_iterations;
}

bool vpDualActiveSetQP::isActive(unsigned int i) const
{
  return static_cast<int>(i) < was_active.size() && static_cast<int>(i) < warm_in && was_active(i) != 0;
}

vpDualActiveSetQP::Status vpDualActiveSetQP::solve(const Eigen::Ref<const Eigen::MatrixXd> &H,
                                                   const Eigen::Ref<const Eigen::VectorXd> &g,
                                                   const Eigen::Ref<const Eigen::MatrixXd> &C_in,
                                                   const Eigen::Ref<const Eigen::VectorXd> &d_in,
                                                   Eigen::Ref<Eigen::VectorXd> x)
{
  const Eigen::MatrixXd::Index n = g.size();
  // An empty block of the right width: no allocation for a 0 x n map.
  const Eigen::Map<const Eigen::MatrixXd> C_eq(nullptr, 0, n);
  const Eigen::Map<const Eigen::VectorXd> d_eq(nullptr, 0);
  return solve(H, g, C_eq, d_eq, C_in, d_in, x);
}

void vpDualActiveSetQP::checkInputs(const Eigen::Ref<const Eigen::MatrixXd> &H,
                                    const Eigen::Ref<const Eigen::VectorXd> &g,
                                    const Eigen::Ref<const Eigen::MatrixXd> &C_eq,
                                    const Eigen::Ref<const Eigen::VectorXd> &d_eq,
                                    const Eigen::Ref<const Eigen::MatrixXd> &C_in,
                                    const Eigen::Ref<const Eigen::VectorXd> &d_in,
                                    const Eigen::Ref<Eigen::VectorXd> &x) const
{
  const Eigen::Index n = g.size();
  if (n == 0 || n > cap_n || C_eq.rows() > cap_eq || C_in.rows() > cap_in) {
    std::ostringstream os;
    os << "vpDualActiveSetQP::solve: a problem of " << n << " variables, " << C_eq.rows() << " equalities and "
       << C_in.rows() << " inequalities; the workspace holds 1 to " << cap_n << " variables, " << cap_eq
       << " equalities and " << cap_in << " inequalities";
    throw vpException(vpException::dimensionError, os.str());
  }
  checkSize("H", H.rows(), H.cols(), n, n);
  checkSize("C_eq", C_eq.rows(), C_eq.cols(), C_eq.rows(), n);
  checkSize("d_eq", d_eq.size(), 1, C_eq.rows(), 1);
  checkSize("C_in", C_in.rows(), C_in.cols(), C_in.rows(), n);
  checkSize("d_in", d_in.size(), 1, C_in.rows(), 1);
  checkSize("x", x.size(), 1, n, 1);
  checkFiniteEntries("H", H);
  checkFiniteEntries("g", g);
  checkFiniteEntries("C_eq", C_eq);
  checkFiniteEntries("d_eq", d_eq);
  checkFiniteEntries("C_in", C_in);
  for (Eigen::Index i = 0; i < d_in.size(); ++i)
    if (std::isnan(d_in(i)) || d_in(i) == inf) {
      std::ostringstream os;
      os << "vpDualActiveSetQP::solve: d_in(" << i << ", 0) = " << d_in(i) << " must be a number below +inf";
      throw vpException(vpException::badValue, os.str());
    }
}

bool vpDualActiveSetQP::factorise(const Eigen::Ref<const Eigen::MatrixXd> &H, int n)
{
  // H = L L^T from the lower triangle, in place in L.
  for (int j = 0; j < n; ++j) {
    double diag = H(j, j);
    for (int k = 0; k < j; ++k)
      diag -= L(j, k) * L(j, k);
    if (!(diag > 0.0) || !std::isfinite(diag))
      return false;
    L(j, j) = std::sqrt(diag);
    for (int i = j + 1; i < n; ++i) {
      double v = H(i, j);
      for (int k = 0; k < j; ++k)
        v -= L(i, k) * L(j, k);
      L(i, j) = v / L(j, j);
    }
  }
  // A pivot below this fraction of the largest leaves H positive definite only by rounding.
  double largest = 0.0, smallest = inf;
  for (int j = 0; j < n; ++j) {
    largest = std::max(largest, L(j, j));
    smallest = std::min(smallest, L(j, j));
  }
  if (smallest <= 1e-12 * largest)
    return false;
  // J = L^{-T}: upper triangular, column by column of L^T J = I.
  for (int c = 0; c < n; ++c) {
    for (int i = n - 1; i >= 0; --i) {
      double v = i == c ? 1.0 : 0.0;
      for (int k = i + 1; k < n; ++k)
        v -= L(k, i) * J(k, c);
      J(i, c) = v / L(i, i);
    }
  }
  return true;
}

template <typename Row> void vpDualActiveSetQP::stepDirections(const Row &np, int n)
{
  // d = J^T n_p; z = J_2 d_2; r = R^{-1} d_1.
  transposedProduct(J, np, n, d);
  trailingColumnsProduct<false>(J, d, q, n, z);
  for (int i = q - 1; i >= 0; --i) {
    double v = d(i);
    for (int k = i + 1; k < q; ++k)
      v -= R(i, k) * r(k);
    r(i) = v / R(i, i);
  }
}

void vpDualActiveSetQP::addConstraint(int n)
{
  // d = J^T n_p (from stepDirections()): rotate columns q..n-1 of J so that d has zeros below q, then d_{0..q} is the
  // new column of R.
  for (int j = n - 2; j >= q; --j) {
    const double a = d(j), b = d(j + 1);
    if (b == 0.0)
      continue;
    const double h = std::hypot(a, b);
    const double c = a / h, sn = b / h;
    d(j) = h;
    d(j + 1) = 0.0;
    rotateColumns(J, n, j, c, sn);
  }
  for (int i = 0; i <= q; ++i)
    R(i, q) = d(i);
  ++q;
}

void vpDualActiveSetQP::dropConstraint(int l, int n)
{
  // Remove column l of R (and entry l of the active set), then restore R to triangular by rotations of rows j, j + 1,
  // the same rotations applied to columns j, j + 1 of J.
  for (int k = l; k < q - 1; ++k) {
    for (int i = 0; i <= k + 1; ++i)
      R(i, k) = R(i, k + 1);
    active(k) = active(k + 1);
    u(k) = u(k + 1);
  }
  for (int i = 0; i < q; ++i)
    R(i, q - 1) = 0.0;
  for (int j = l; j < q - 1; ++j) {
    const double a = R(j, j), b = R(j + 1, j);
    if (b == 0.0)
      continue;
    const double h = std::hypot(a, b);
    const double c = a / h, sn = b / h;
    for (int k = j; k < q - 1; ++k) {
      const double x1 = R(j, k), x2 = R(j + 1, k);
      R(j, k) = c * x1 + sn * x2;
      R(j + 1, k) = -sn * x1 + c * x2;
    }
    rotateColumns(J, n, j, c, sn);
  }
  --q;
}

vpDualActiveSetQP::Status
vpDualActiveSetQP::solve(const Eigen::Ref<const Eigen::MatrixXd> &H, const Eigen::Ref<const Eigen::VectorXd> &g,
                         const Eigen::Ref<const Eigen::MatrixXd> &C_eq, const Eigen::Ref<const Eigen::VectorXd> &d_eq,
                         const Eigen::Ref<const Eigen::MatrixXd> &C_in, const Eigen::Ref<const Eigen::VectorXd> &d_in,
                         Eigen::Ref<Eigen::VectorXd> x)
{
  checkInputs(H, g, C_eq, d_eq, C_in, d_in, x);
  const int n = static_cast<int>(g.size());
  const int me = static_cast<int>(C_eq.rows()), mi = static_cast<int>(C_in.rows());
  if (!factorise(H, n)) {
    std::ostringstream os;
    os << "vpDualActiveSetQP::solve: H (" << n << " x " << n << ", H(0, 0) = " << H(0, 0)
       << ") is not positive definite";
    throw vpException(vpException::badValue, os.str());
  }
  const bool warm = warm_n == n && warm_eq == me && warm_in == mi;

  // Unconstrained minimum x = -H^{-1} g = -J J^T g.
  transposedProduct(J, g, n, d);
  trailingColumnsProduct<true>(J, d, 0, n, xw);
  q = 0;
  unsigned int iter = 0;
  auto finish = [&](Status st) {
    status = st;
    iterations = iter;
    if (st != optimal)
      return st;
    lambda_in.head(mi).setZero();
    lambda_eq.head(me).setZero();
    was_active.head(mi).setZero();
    active_in = 0;
    for (int k = 0; k < q; ++k) {
      if (active(k) >= 0) {
        lambda_in(active(k)) = u(k);
        was_active(active(k)) = 1;
        ++active_in;
      } else {
        lambda_eq(-1 - active(k)) = u(k);
      }
    }
    warm_n = n;
    warm_eq = me;
    warm_in = mi;
    x = xw.head(n);
    return st;
  };

  // Equalities: full steps, in either direction, never dropped.
  for (int k = 0; k < me; ++k) {
    const auto np = C_eq.row(k).transpose();
    const double sk = np.dot(xw.head(n)) - d_eq(k);
    stepDirections(np, n);
    const double zn = z.head(n).dot(np);
    if (zn <= dependence_tolerance * dependence_tolerance * d.head(n).squaredNorm()) {
      // A combination of the equalities already active: redundant if it holds, else no point satisfies them all.
      if (std::abs(sk) <= tolerance * (1.0 + std::abs(d_eq(k))))
        continue;
      return finish(infeasible);
    }
    const double t = -sk / zn;
    xw.head(n) += t * z.head(n);
    for (int j = 0; j < q; ++j)
      u(j) -= t * r(j);
    u(q) = t;
    active(q) = -1 - k;
    addConstraint(n);
    ++iter;
  }

  for (;;) {
    // The violated inequality to add: the previous active set first, each violation relative to its row's norm.
    int p = -1;
    double worst = 0.0, worst_warm = 0.0;
    int p_warm = -1;
    for (int i = 0; i < mi; ++i) {
      s(i) = inf;
      if (d_in(i) == -inf)
        continue;
      bool is_active = false;
      for (int k = 0; k < q; ++k)
        is_active = is_active || active(k) == i;
      if (is_active)
        continue;
      s(i) = C_in.row(i).dot(xw.head(n)) - d_in(i);
      if (s(i) >= -tolerance * (1.0 + std::abs(d_in(i))))
        continue;
      const double norm = C_in.row(i).norm();
      const double rel = norm > 0.0 ? s(i) / norm : -inf;
      if (rel < worst) {
        worst = rel;
        p = i;
      }
      if (warm && was_active(i) && rel < worst_warm) {
        worst_warm = rel;
        p_warm = i;
      }
    }
    if (p_warm >= 0)
      p = p_warm;
    if (p < 0)
      return finish(optimal);
    const auto np = C_in.row(p).transpose();
    double sp = s(p);
    double up = 0.0;
    for (;;) {
      if (++iter > max_iter)
        return finish(iterationLimit);
      stepDirections(np, n);
      // Partial step: the first active inequality whose multiplier reaches zero.
      double t1 = inf;
      int l = -1;
      for (int k = 0; k < q; ++k)
        if (active(k) >= 0 && r(k) > 0.0 && u(k) / r(k) < t1) {
          t1 = u(k) / r(k);
          l = k;
        }
      const double zn = z.head(n).dot(np);
      const bool dependent = zn <= dependence_tolerance * dependence_tolerance * d.head(n).squaredNorm();
      // Rounding can leave p satisfied after a partial step: it is then added with a zero step.
      const double t2 = dependent ? inf : std::max(0.0, -sp / zn);
      const double t = std::min(t1, t2);
      if (t == inf)
        return finish(infeasible);
      if (!dependent)
        xw.head(n) += t * z.head(n);
      for (int k = 0; k < q; ++k)
        u(k) -= t * r(k);
      up += t;
      if (!dependent && t2 <= t1) {
        u(q) = up;
        active(q) = p;
        addConstraint(n);
        break;
      }
      // Partial step: l leaves; p is still violated (t < t2) and is taken up again.
      u(l) = 0.0;
      dropConstraint(l, n);
      sp = np.dot(xw.head(n)) - d_in(p);
    }
  }
}
