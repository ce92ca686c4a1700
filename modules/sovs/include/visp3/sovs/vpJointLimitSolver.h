// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpJointLimitSolver.h
  \brief The box complementarity problem of joint speed and range limits, solved by an active set.
*/
#ifndef vpJointLimitSolver_h
#define vpJointLimitSolver_h

#include <functional>
#include <vector>

#include <Eigen/Core>

#include <visp3/core/vpConfig.h>

/*!
  \class vpJointLimitSolver
  \ingroup group_sovs_robot

  \brief Generalized forces that keep the end-of-step joint velocities of an arm inside a box, each acting only
  against its own excess.

  A physics step would end with the joint velocities \f${\bf v}\f$; a generalized force \f$\lambda\f$ applied during
  the step changes them to \f${\bf v}^+ = {\bf v} + {\bf W}\lambda\f$, with \f${\bf W}\f$ the symmetric positive
  definite velocity response (for semi-implicit Euler of time step \f$\Delta t\f$, \f${\bf W} = \Delta t\,
  {\bf M}^{-1}\f$, or \f$\Delta t\,({\bf M} + \Delta t\,{\bf D})^{-1}\f$ with implicit damping). The limits ask
  \f$\underline{\bf v} \le {\bf v}^+ \le \overline{\bf v}\f$ and a stop pushes only: for each joint \f$i\f$,
  \f[ \lambda_i > 0 \Rightarrow v^+_i = \underline{v}_i, \qquad \lambda_i < 0 \Rightarrow v^+_i = \overline{v}_i,
      \qquad \underline{v}_i < v^+_i < \overline{v}_i \Rightarrow \lambda_i = 0. \f]
  This box linear complementarity problem is the optimality condition of the projection of \f${\bf v}\f$ on the
  box in the metric \f${\bf W}^{-1}\f$,
  \f[ {\bf v}^+ = \arg\min_{\underline{\bf v} \le {\bf u} \le \overline{\bf v}}
      \tfrac{1}{2}({\bf u} - {\bf v})^T{\bf W}^{-1}({\bf u} - {\bf v}), \f]
  (\f$\lambda\f$ is the difference of the multipliers of the lower and upper bounds), so it has exactly one
  solution: the kinetic-energy-closest velocity inside the box.

  solveByColumns() finds it with an active set \f${\cal S}\f$ of joints held on a bound. Starting from \f${\cal S} =
  \emptyset\f$, it solves \f${\bf W}_{\cal SS}\lambda_{\cal S} = {\bf b}_{\cal S} - {\bf v}_{\cal S}\f$
  (\f${\bf b}\f$ the bound each joint is held on), then releases the joint whose force pulls hardest towards its
  bound (it is kept inside by the others), or else adds the joint that exceeds its box most; it stops when no force
  has the wrong sign and no joint is outside. The columns of \f${\bf W}\f$ are asked for only for the joints that
  enter \f${\cal S}\f$, each once, so that a caller with a costly response (one factorised solve per column) pays only
  for the joints that a limit stops. Bounds may be infinite. The solve does not allocate; at most max_size joints.

  \code
  vpJointLimitSolver solver(2);
  Eigen::MatrixXd W(2, 2);
  W << 2.0, 0.5, 0.5, 1.0;                                         // (rad/s) per N·m
  Eigen::VectorXd v(2), v_lo(2), v_hi(2), lambda(2);
  v << 1.5, -0.2;                                                  // rad/s the step would end with
  v_lo << -1.0, -1.0;
  v_hi << 1.0, 1.0;
  solver.solve(W, v, v_lo, v_hi, lambda);                         // lambda(0) < 0 stops joint 1 at 1 rad/s
  \endcode
*/
class VISP_EXPORT vpJointLimitSolver
{
public:
  //! The most joints solve() accepts (the size of its fixed-capacity scratch).
  static const int max_size = 16;
  //! Fills \e column with column \e j of \f${\bf W}\f$ (size of the problem).
  typedef std::function<void(unsigned int j, Eigen::Ref<Eigen::VectorXd> column)> ResponseColumn;

  /*!
    \param n [in] : Number of joints, at most max_size.
    \exception vpException::dimensionError : \e n is larger than max_size.
  */
  explicit vpJointLimitSolver(unsigned int n = 0);
  /*!
    Sets the number of joints, at most max_size.
    \exception vpException::dimensionError : \e n is larger than max_size; the size is then unchanged.
  */
  void resize(unsigned int n);
  //! Number of joints.
  unsigned int size() const { return n; }

  /*!
    Solves the problem with a response given column by column.
    \param column [in] : Gives column \e j of \f${\bf W}\f$; called at most once per joint and solve().
    \param v [in] : End-of-step velocities without the forces, size size().
    \param v_lo [in] : Lower bounds, size size(), possibly \f$-\infty\f$.
    \param v_hi [in] : Upper bounds, size size(), >= \e v_lo, possibly \f$+\infty\f$.
    \param lambda [out] : The forces, size size(); written only when the call succeeds.
    \return true when the active set is optimal, false when the iteration limit (4 size()) stopped it first; then
    \e lambda is that of the last active set.
    \exception vpException::dimensionError : A size differs from size().
    \exception vpException::badValue : A NaN in \e v or a bound, an infinite \e v, \e v_lo > \e v_hi, a non-finite
    column, or a held subset of \f${\bf W}\f$ that is not positive definite; the message names it.
  */
  bool solveByColumns(const ResponseColumn &column, const Eigen::Ref<const Eigen::VectorXd> &v,
                      const Eigen::Ref<const Eigen::VectorXd> &v_lo, const Eigen::Ref<const Eigen::VectorXd> &v_hi,
                      Eigen::Ref<Eigen::VectorXd> lambda);
  /*!
    Solves the problem with the whole response \e W (size() x size(), symmetric positive definite), as solve()
    above.
    \exception vpException::dimensionError : A size differs from size().
    \exception vpException::badValue : As solveByColumns(), or \e W not symmetric or not positive definite.
  */
  bool solve(const Eigen::Ref<const Eigen::MatrixXd> &W, const Eigen::Ref<const Eigen::VectorXd> &v,
             const Eigen::Ref<const Eigen::VectorXd> &v_lo, const Eigen::Ref<const Eigen::VectorXd> &v_hi,
             Eigen::Ref<Eigen::VectorXd> lambda);

  //! Active-set iterations of the last solve().
  unsigned int getIterations() const { return iterations; }
  //! Bound each joint was held on at the last solve(): +1 upper, -1 lower, 0 free.
  const std::vector<int> &getBounds() const { return bound; }

private:
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_size, max_size> SmallMatrix;
  typedef Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_size, 1> SmallVector;

  void checkProblem(const char *where, const Eigen::Ref<const Eigen::VectorXd> &v,
                    const Eigen::Ref<const Eigen::VectorXd> &v_lo, const Eigen::Ref<const Eigen::VectorXd> &v_hi,
                    Eigen::Index lambda_size) const;
  void fetchColumn(const ResponseColumn &column, unsigned int j);

  unsigned int n = 0;
  unsigned int iterations = 0;
  SmallMatrix W, Wss;
  SmallVector lambda_all, v_new, rhs_s, lambda_s;
  std::vector<int> bound;
  std::vector<unsigned int> active;
  std::vector<bool> known;
};

#endif
