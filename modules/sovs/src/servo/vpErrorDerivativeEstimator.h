// SPDX-License-Identifier: GPL-3.0-or-later
// The estimators of the error derivative of vpServoSecondOrder (internal header), one per
// vpServoSecondOrder::vpErrorDerivativeType; their equations are in the task's class documentation.
#ifndef vpErrorDerivativeEstimator_h
#define vpErrorDerivativeEstimator_h

#include <memory>

#include <Eigen/Core>

#include <visp3/sovs/vpServoSecondOrder.h>

namespace sovs_detail
{
//! What an estimator reads at one call of the task.
struct ErrorDerivativeInput {
  const Eigen::Matrix<double, Eigen::Dynamic, 6> &L; // current L_s
  const Eigen::Matrix<double, 6, 1> &v;              // camera twist
  const Eigen::VectorXd &e;                          // error of this call
  const Eigen::VectorXd &e_previous;                 // error of the previous call, valid if has_previous
  const Eigen::VectorXd &s_star_dot;                 // the user's s*_dot
  const Eigen::VectorXd &r_star;                     // desired-motion part of e_dot, valid if motion_set
  bool motion_set;
  bool has_previous; // a previous call succeeded since the last restart
};

/*
  One estimator of e_dot. estimate() writes this call's e_dot and keeps any state of its own pending; commit() makes
  it current once the whole call has succeeded, so that a call that throws leaves the estimator as it was.
*/
class ErrorDerivativeEstimator
{
public:
  virtual ~ErrorDerivativeEstimator() = default;
  // A new bandwidth (rad/s) or period (s) for the observer, which keeps its state.
  virtual void configure(double omega_o, double dt) { static_cast<void>(omega_o), static_cast<void>(dt); }
  virtual void estimate(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot) = 0;
  // The estimate of the unexplained part of e_ddot that the law feeds forward (pending), or null.
  virtual const Eigen::VectorXd *pendingDisturbance() const { return nullptr; }
  // True if commit() needs u, the part of e_ddot that the command explains.
  virtual bool needsInput() const { return false; }
  virtual void commit(const Eigen::VectorXd &u) { static_cast<void>(u); }
  // The disturbance estimate of the last committed call, or null.
  virtual const Eigen::VectorXd *disturbance() const { return nullptr; }
};

// The estimator of type for a task of dimension n; omega_o and dt are used by the observer only, which allocates its
// state here.
std::unique_ptr<ErrorDerivativeEstimator> makeErrorDerivativeEstimator(vpServoSecondOrder::vpErrorDerivativeType type,
                                                                       double omega_o, double dt, Eigen::Index n);
} // namespace sovs_detail

#endif
