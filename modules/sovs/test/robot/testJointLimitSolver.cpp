// SPDX-License-Identifier: GPL-3.0-or-later
// vpJointLimitSolver against a brute-force enumeration of every active set on random small problems, and its bad
// inputs. Links no MuJoCo.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpJointLimitSolver.h>

#include "../sovsTestSupport.h"

namespace
{
const double inf = std::numeric_limits<double>::infinity();

struct Problem {
  Eigen::MatrixXd W;
  Eigen::VectorXd v, v_lo, v_hi;
};

// A random SPD response with a condition number up to about 1e3, velocities of a few rad/s, boxes around zero
// (some bounds infinite, some boxes shifted to one side as the range limits make them).
Problem randomProblem(int n, std::mt19937 &rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Problem p;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      A(i, k) = u(rng);
  p.W = A * A.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
  p.v.resize(n);
  p.v_lo.resize(n);
  p.v_hi.resize(n);
  for (int i = 0; i < n; ++i) {
    p.v(i) = 3.0 * u(rng);
    p.v_lo(i) = -1.0 - 0.5 * u(rng);
    p.v_hi(i) = 1.0 + 0.5 * u(rng);
    const double shape = u(rng);
    if (shape > 0.8)
      p.v_hi(i) = inf;
    else if (shape < -0.8)
      p.v_lo(i) = -inf;
    else if (shape > 0.6)
      p.v_lo(i) = p.v_hi(i) = 0.0; // a joint at its stop, moving neither way
  }
  return p;
}

// Every assignment of (free, on lower, on upper) to the joints; the held forces solved on the held set; the one that
// satisfies the complementarity conditions (to a tolerance) is returned with its count.
int bruteForce(const Problem &p, Eigen::VectorXd &lambda_out)
{
  const int n = static_cast<int>(p.v.size());
  int total = 1;
  for (int i = 0; i < n; ++i)
    total *= 3;
  int found = 0;
  for (int code = 0; code < total; ++code) {
    std::vector<int> side(static_cast<size_t>(n));
    std::vector<int> held;
    int c = code;
    bool finite_bounds = true;
    for (int i = 0; i < n; ++i) {
      side[static_cast<size_t>(i)] = c % 3 - 1; // -1 lower, 0 free, +1 upper
      c /= 3;
      if (side[static_cast<size_t>(i)] != 0) {
        held.push_back(i);
        const double b = side[static_cast<size_t>(i)] > 0 ? p.v_hi(i) : p.v_lo(i);
        finite_bounds = finite_bounds && std::isfinite(b);
      }
    }
    if (!finite_bounds)
      continue;
    const int ns = static_cast<int>(held.size());
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(n);
    if (ns > 0) {
      Eigen::MatrixXd Wss(ns, ns);
      Eigen::VectorXd rhs(ns);
      for (int a = 0; a < ns; ++a) {
        const int ia = held[static_cast<size_t>(a)];
        rhs(a) = (side[static_cast<size_t>(ia)] > 0 ? p.v_hi(ia) : p.v_lo(ia)) - p.v(ia);
        for (int b = 0; b < ns; ++b)
          Wss(a, b) = p.W(ia, held[static_cast<size_t>(b)]);
      }
      const Eigen::VectorXd ls = Wss.llt().solve(rhs);
      for (int a = 0; a < ns; ++a)
        lambda(held[static_cast<size_t>(a)]) = ls(a);
    }
    const Eigen::VectorXd v_plus = p.v + p.W * lambda;
    const double tol = 1e-9;
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) {
      const int s = side[static_cast<size_t>(i)];
      if (s > 0)
        ok = lambda(i) <= tol;
      else if (s < 0)
        ok = lambda(i) >= -tol;
      else
        ok = v_plus(i) <= p.v_hi(i) + tol && v_plus(i) >= p.v_lo(i) - tol;
    }
    if (ok) {
      if (found == 0)
        lambda_out = lambda;
      ++found;
    }
  }
  return found;
}
} // namespace

TEST(JointLimitSolver, MatchesBruteForceOnRandomProblems)
{
  int problems = 0, with_force = 0;
  for (int n = 1; n <= 6; ++n) {
    vpJointLimitSolver solver(static_cast<unsigned int>(n));
    for (unsigned int seed = 1; seed <= 300; ++seed) {
      std::mt19937 rng(seed * 7919u + static_cast<unsigned int>(n));
      const Problem p = randomProblem(n, rng);
      Eigen::VectorXd lambda_ref;
      const int found = bruteForce(p, lambda_ref);
      // The problem is the projection on a box in a strictly convex metric: one solution, found unless a
      // degenerate case (a force exactly zero on its bound) lets two active sets describe it.
      ASSERT_GE(found, 1) << "n = " << n << ", seed " << seed;
      Eigen::VectorXd lambda(n);
      const bool optimal = solver.solve(p.W, p.v, p.v_lo, p.v_hi, lambda);
      EXPECT_TRUE(optimal) << "n = " << n << ", seed " << seed << ": " << solver.getIterations() << " iterations";
      const double scale = 1.0 + lambda_ref.cwiseAbs().maxCoeff();
      EXPECT_LE((lambda - lambda_ref).cwiseAbs().maxCoeff(), 1e-8 * scale)
          << "n = " << n << ", seed " << seed << "\nlambda     " << lambda.transpose() << "\nbrute force "
          << lambda_ref.transpose();
      const Eigen::VectorXd v_plus = p.v + p.W * lambda;
      for (int i = 0; i < n; ++i) {
        EXPECT_LE(v_plus(i), p.v_hi(i) + 1e-9) << "n = " << n << ", seed " << seed << ", joint " << i;
        EXPECT_GE(v_plus(i), p.v_lo(i) - 1e-9) << "n = " << n << ", seed " << seed << ", joint " << i;
      }
      ++problems;
      with_force += lambda_ref.cwiseAbs().maxCoeff() > 0.0 ? 1 : 0;
    }
  }
  // Most random problems leave the box somewhere: the comparison is not one of zero forces.
  EXPECT_GT(with_force, problems / 2);
}

TEST(JointLimitSolver, InsideTheBoxNeedsNoForceAndNoColumn)
{
  vpJointLimitSolver solver(3);
  Eigen::VectorXd v(3), lo = Eigen::VectorXd::Constant(3, -1.0), hi = Eigen::VectorXd::Constant(3, 1.0), lambda(3);
  v << 0.5, -0.9, 0.0;
  int calls = 0;
  EXPECT_TRUE(solver.solveByColumns([&](unsigned int, Eigen::Ref<Eigen::VectorXd>) { ++calls; }, v, lo, hi, lambda));
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(lambda.cwiseAbs().maxCoeff(), 0.0);
}

TEST(JointLimitSolver, AsksForEachColumnAtMostOnce)
{
  std::mt19937 rng(42);
  const Problem p = randomProblem(6, rng);
  vpJointLimitSolver solver(6);
  std::vector<int> calls(6, 0);
  Eigen::VectorXd lambda(6), lambda_full(6);
  solver.solveByColumns(
      [&](unsigned int j, Eigen::Ref<Eigen::VectorXd> col) {
        ++calls[j];
        col = p.W.col(j);
      },
      p.v, p.v_lo, p.v_hi, lambda);
  for (unsigned int j = 0; j < 6; ++j) {
    EXPECT_LE(calls[j], 1) << "column " << j;
    // A column is asked for exactly when its joint was held at some iteration; a joint held at the end was asked.
    if (solver.getBounds()[j] != 0) {
      EXPECT_EQ(calls[j], 1) << "column " << j;
    }
  }
  solver.solve(p.W, p.v, p.v_lo, p.v_hi, lambda_full);
  EXPECT_EQ((lambda - lambda_full).cwiseAbs().maxCoeff(), 0.0);
}

TEST(JointLimitSolver, SingleJointClosedForm)
{
  // One joint: lambda = (bound - v) / w on the violated side, zero inside.
  vpJointLimitSolver solver(1);
  Eigen::MatrixXd W(1, 1);
  W << 0.25;
  Eigen::VectorXd v(1), lo(1), hi(1), lambda(1);
  lo << -1.0;
  hi << 2.0;
  v << 3.0;
  solver.solve(W, v, lo, hi, lambda);
  EXPECT_DOUBLE_EQ(lambda(0), (2.0 - 3.0) / 0.25);
  v << -1.5;
  solver.solve(W, v, lo, hi, lambda);
  EXPECT_DOUBLE_EQ(lambda(0), (-1.0 + 1.5) / 0.25);
  EXPECT_EQ(solver.getBounds()[0], -1);
}

TEST(JointLimitSolver, BadInputsThrowAndLeaveTheOutput)
{
  vpJointLimitSolver solver(2);
  Eigen::MatrixXd W(2, 2);
  W << 2.0, 0.5, 0.5, 1.0;
  Eigen::VectorXd v(2), lo = Eigen::VectorXd::Constant(2, -1.0), hi = Eigen::VectorXd::Constant(2, 1.0);
  v << 3.0, 0.0;
  Eigen::VectorXd lambda = Eigen::VectorXd::Constant(2, 7.0);
  const Eigen::VectorXd untouched = lambda;

  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { vpJointLimitSolver big(17); }, vpException::dimensionError,
                                                 {"vpJointLimitSolver::resize", "17 joints", "16"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.resize(20); }, vpException::dimensionError, {"20"}));
  EXPECT_EQ(solver.size(), 2u);

  Eigen::VectorXd v3(3);
  v3.setZero();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W, v3, lo, hi, lambda); },
                                                 vpException::dimensionError,
                                                 {"vpJointLimitSolver::solve", "v has size 3", "expected 2"}));
  Eigen::VectorXd lambda3(3);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W, v, lo, hi, lambda3); },
                                                 vpException::dimensionError, {"lambda has size 3"}));
  const Eigen::MatrixXd W3 = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W3, v, lo, hi, lambda); },
                                                 vpException::dimensionError, {"W is 3 x 3", "expected 2 x 2"}));

  Eigen::VectorXd v_nan = v;
  v_nan(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W, v_nan, lo, hi, lambda); }, vpException::badValue,
                                                 {"v[1] = nan", "not finite"}));
  Eigen::VectorXd lo_nan = lo;
  lo_nan(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W, v, lo_nan, hi, lambda); }, vpException::badValue,
                                                 {"joint 0", "NaN"}));
  Eigen::VectorXd lo_high = lo;
  lo_high(1) = 1.5;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W, v, lo_high, hi, lambda); },
                                                 vpException::badValue, {"joint 1", "v_lo = 1.5 > v_hi = 1"}));
  Eigen::MatrixXd W_nan = W;
  W_nan(0, 1) = W_nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W_nan, v, lo, hi, lambda); }, vpException::badValue,
                                                 {"W", "not finite"}));
  Eigen::MatrixXd W_asym = W;
  W_asym(0, 1) = 0.7;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W_asym, v, lo, hi, lambda); },
                                                 vpException::badValue, {"not symmetric"}));
  Eigen::MatrixXd W_indef(2, 2);
  W_indef << 1.0, 2.0, 2.0, 1.0; // eigenvalues 3 and -1
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { solver.solve(W_indef, v, lo, hi, lambda); },
                                                 vpException::badValue, {"not positive definite"}));
  // Given column by column the matrix is not checked whole: a held joint with a non-positive response is refused.
  Eigen::MatrixXd W_neg = W;
  W_neg(0, 0) = -2.0;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] {
        solver.solveByColumns([&](unsigned int j, Eigen::Ref<Eigen::VectorXd> col) { col = W_neg.col(j); }, v, lo, hi,
                              lambda);
      },
      vpException::badValue, {"1 held joints", "not positive definite"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] {
        solver.solveByColumns([&](unsigned int j, Eigen::Ref<Eigen::VectorXd> col) { col = W_nan.col(j); }, v, lo, hi,
                              lambda);
      },
      vpException::badValue, {"W(1, 0) = nan"}));
  EXPECT_EQ((lambda - untouched).cwiseAbs().maxCoeff(), 0.0);

  // The solver still works after the failures, as an untouched one does.
  vpJointLimitSolver twin(2);
  Eigen::VectorXd lambda_twin(2);
  solver.solve(W, v, lo, hi, lambda);
  twin.solve(W, v, lo, hi, lambda_twin);
  EXPECT_EQ((lambda - lambda_twin).cwiseAbs().maxCoeff(), 0.0);
}
