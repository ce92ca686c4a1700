// SPDX-License-Identifier: GPL-3.0-or-later
#include <initializer_list>
#include <utility>

#include <visp3/sovs/vpErrorObserver.h>

#include "vpErrorDerivativeEstimator.h"

namespace
{
using sovs_detail::ErrorDerivativeEstimator;
using sovs_detail::ErrorDerivativeInput;

// e_dot = L v. A PBVS task (n = 6) takes the fixed-size product, the same sums in the same order.
void lv(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot)
{
  typedef Eigen::Matrix<double, 6, 6> Matrix6;
  if (e_dot.size() == 6 && in.L.rows() == 6)
    Eigen::Map<Eigen::Matrix<double, 6, 1>>(e_dot.data()).noalias() =
        Eigen::Map<const Matrix6>(in.L.data()).lazyProduct(in.v);
  else
    e_dot.noalias() = in.L.lazyProduct(in.v);
}

// e_dot from the twists alone: exact for a fixed s* or a known motion of it.
void fromTwists(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot)
{
  lv(in, e_dot);
  e_dot -= in.s_star_dot;
  if (in.motion_set)
    e_dot += in.r_star;
}

class LV : public ErrorDerivativeEstimator
{
public:
  void estimate(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot) override { lv(in, e_dot); }
};

class LVMinusSDot : public ErrorDerivativeEstimator
{
public:
  void estimate(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot) override
  {
    lv(in, e_dot);
    e_dot -= in.s_star_dot;
  }
};

class FromMotion : public ErrorDerivativeEstimator
{
public:
  void estimate(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot) override { fromTwists(in, e_dot); }
};

// The first call, which has no previous error, takes e_dot from the twists.
class FiniteDifference : public ErrorDerivativeEstimator
{
public:
  explicit FiniteDifference(double dt_) : dt(dt_) {}
  void estimate(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot) override
  {
    if (in.has_previous)
      e_dot = (in.e - in.e_previous) / dt;
    else
      fromTwists(in, e_dot);
  }

private:
  double dt;
};

// vpErrorObserver, in two copies: the committed one and the one this call updates.
class Observer : public ErrorDerivativeEstimator
{
public:
  Observer(double omega_o, double dt, Eigen::Index n) : cur(omega_o, dt), next(omega_o, dt)
  {
    // Sized once here, so that the calls do not allocate; not initialized until the first call.
    if (n > 0)
      for (vpErrorObserver *o : {&cur, &next}) {
        o->initialize(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        o->reset();
      }
  }
  void configure(double omega_o, double dt) override
  {
    for (vpErrorObserver *o : {&cur, &next}) {
      o->setBandwidth(omega_o);
      o->setPeriod(dt);
    }
  }
  void estimate(const ErrorDerivativeInput &in, Eigen::VectorXd &e_dot) override
  {
    if (in.has_previous && cur.isInitialized()) {
      next = cur;
      next.update(in.e);
    } else {
      fromTwists(in, e_dot);
      next.initialize(in.e, e_dot);
    }
    e_dot = next.getErrorDerivative();
  }
  const Eigen::VectorXd *pendingDisturbance() const override { return &next.getDisturbance(); }
  bool needsInput() const override { return true; }
  void commit(const Eigen::VectorXd &u) override
  {
    next.setInput(u);
    std::swap(cur, next);
  }
  const Eigen::VectorXd *disturbance() const override { return cur.isInitialized() ? &cur.getDisturbance() : nullptr; }

private:
  vpErrorObserver cur, next;
};
} // namespace

namespace sovs_detail
{
std::unique_ptr<ErrorDerivativeEstimator> makeErrorDerivativeEstimator(vpServoSecondOrder::vpErrorDerivativeType type,
                                                                       double omega_o, double dt, Eigen::Index n)
{
  switch (type) {
  case vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT:
    return std::unique_ptr<ErrorDerivativeEstimator>(new LVMinusSDot);
  case vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE:
    return std::unique_ptr<ErrorDerivativeEstimator>(new FiniteDifference(dt));
  case vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION:
    return std::unique_ptr<ErrorDerivativeEstimator>(new FromMotion);
  case vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER:
    return std::unique_ptr<ErrorDerivativeEstimator>(new Observer(omega_o, dt, n));
  case vpServoSecondOrder::ERROR_DERIVATIVE_LV:
    break;
  }
  return std::unique_ptr<ErrorDerivativeEstimator>(new LV);
}
} // namespace sovs_detail
