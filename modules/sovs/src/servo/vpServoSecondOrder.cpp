// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <typeinfo>

#include <Eigen/Geometry>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpEigenViSP.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "vpErrorObserver.h"

namespace
{
using sovs::toVisp;

void checkFiniteVector(const vpColVector &x, const char *where, const char *name)
{
  for (unsigned int i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw vpException(vpException::badValue, "%s: %s[%u] is not finite (%g)", where, name, i, x[i]);
}

// Throws vpException::fatalError naming the first non-finite component of a computed vector.
void checkFiniteResult(const Eigen::VectorXd &x, const char *name)
{
  if (x.allFinite())
    return;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw vpException(vpException::fatalError,
                        "vpServoSecondOrder::computeControlLaw: %s[%d] = %g is not finite: check the features", name,
                        static_cast<int>(i), x[i]);
}

// The sovs features, whose error() is the plain s - s* of vpBasicFeature, computed in place on the hot path.
bool hasDifferenceError(const vpBasicFeatureSecondOrder &s)
{
  const std::type_info &t = typeid(s);
  return t == typeid(vpFeatureTranslationSecondOrder) || t == typeid(vpFeatureQuaternion) ||
         t == typeid(vpFeaturePointSecondOrder);
}

const char *edotName(vpServoSecondOrder::vpErrorDerivativeType type)
{
  switch (type) {
  case vpServoSecondOrder::ERROR_DERIVATIVE_LV:
    return "L v";
  case vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT:
    return "L v - s*_dot";
  case vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE:
    return "finite difference";
  case vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION:
    return "the desired camera motion";
  case vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER:
    return "observer";
  }
  return "?";
}
} // namespace

vpServoSecondOrder::vpServoSecondOrder()
    : dim(0), lType(vpServo::CURRENT), edotType(ERROR_DERIVATIVE_LV), kp(0.), kd(0.), dt_fd(0.), threshold(1e-6),
      omega_o(15.), gainsSet(false), motionSet(false), hasPrevious(false), v_cd(Vector6::Zero()),
      v_cd_dot(Vector6::Zero()), obs_gain(Eigen::Vector3d::Zero())
{
}

vpServoSecondOrder::~vpServoSecondOrder()
{
  // Detach from every feature still alive, even when its partner in the entry is gone.
  auto detach = [this](vpBasicFeatureSecondOrder *p) {
    std::vector<vpServoSecondOrder *> &tasks = p->tasks;
    const auto it = std::find(tasks.begin(), tasks.end(), this);
    if (it != tasks.end())
      tasks.erase(it);
  };
  for (const Entry &f : features) {
    if (f.s_alive)
      detach(f.s);
    if (!f.owned_star && f.star_alive)
      detach(f.s_star);
  }
}

void vpServoSecondOrder::forgetFeature(const vpBasicFeatureSecondOrder *p)
{
  for (Entry &f : features) {
    if (f.s == p)
      f.s_alive = false;
    if (f.s_star == p)
      f.star_alive = false;
  }
}

void vpServoSecondOrder::addFeature(vpBasicFeatureSecondOrder &s, vpBasicFeatureSecondOrder &s_star,
                                    unsigned int select)
{
  addEntry(s, &s_star, select);
}

void vpServoSecondOrder::addFeature(vpBasicFeatureSecondOrder &s, unsigned int select)
{
  addEntry(s, nullptr, select);
}

void vpServoSecondOrder::addEntry(vpBasicFeatureSecondOrder &s, vpBasicFeatureSecondOrder *s_star, unsigned int select)
{
  const unsigned int d = s.getDimension(select);
  if (d == 0)
    throw vpException(vpException::badValue,
                      "vpServoSecondOrder::addFeature: the selection 0x%x keeps no component of the feature", select);
  const bool owned = (s_star == nullptr);
  if (owned) {
    // Zero desired value: the feature's own duplicate, as vpServo does; marked as vpServo's so that it counts as
    // built, as the init() state of vpServo's duplicates does.
    ownedDesired.emplace_back(static_cast<vpBasicFeatureSecondOrder *>(s.duplicate()));
    s_star = ownedDesired.back().get();
    s_star->setDeallocate(vpBasicFeature::vpServo);
  }
  Entry f{&s, s_star, select, d, owned, hasDifferenceError(s)};
  checkEntry(f, static_cast<unsigned int>(features.size()), "vpServoSecondOrder::addFeature");
  if (s_star->getDimension(select) != d)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::addFeature: s has %u selected components but s* has %u", d,
                      s_star->getDimension(select));
  features.push_back(f);
  s.tasks.push_back(this);
  if (!owned)
    s_star->tasks.push_back(this);
  dim += d;
  resize();
}

void vpServoSecondOrder::checkEntry(const Entry &f, unsigned int index, const char *where) const
{
  if (!f.s_alive || !f.star_alive)
    throw vpException(vpException::notInitialized,
                      "%s: feature %u or its desired feature was destroyed while the task still held it", where, index);
  if (!f.s->hasSameTypeAs(*f.s_star))
    throw vpException(vpException::badValue,
                      "%s: the desired feature of feature %u (%s) is not of the type and representation of the "
                      "current one (%s)",
                      where, index, typeid(*f.s_star).name(), typeid(*f.s).name());
}

void vpServoSecondOrder::Step::resize(Eigen::Index n)
{
  for (Eigen::VectorXd *x : {&e, &e_dot, &r_star, &d_star, &u, &obs_e, &obs_e_dot, &obs_d, &obs_nu})
    x->setZero(n);
  for (MatrixX6 *M : {&L, &L_dot, &L_star, &L_star_dot, &L_hat, &L_hat_dot, &L_cd, &L_cd_dot})
    M->setZero(n, 6);
  Lp.setZero(6, n);
  rank = 0;
}

void vpServoSecondOrder::Step::swap(Step &o)
{
  for (auto x :
       {std::make_pair(&e, &o.e), std::make_pair(&e_dot, &o.e_dot), std::make_pair(&r_star, &o.r_star),
        std::make_pair(&d_star, &o.d_star), std::make_pair(&u, &o.u), std::make_pair(&obs_e, &o.obs_e),
        std::make_pair(&obs_e_dot, &o.obs_e_dot), std::make_pair(&obs_d, &o.obs_d), std::make_pair(&obs_nu, &o.obs_nu)})
    x.first->swap(*x.second);
  for (auto M : {std::make_pair(&L, &o.L), std::make_pair(&L_dot, &o.L_dot), std::make_pair(&L_star, &o.L_star),
                 std::make_pair(&L_star_dot, &o.L_star_dot), std::make_pair(&L_hat, &o.L_hat),
                 std::make_pair(&L_hat_dot, &o.L_hat_dot), std::make_pair(&L_cd, &o.L_cd),
                 std::make_pair(&L_cd_dot, &o.L_cd_dot)})
    M.first->swap(*M.second);
  Lp.swap(o.Lp);
  std::swap(rank, o.rank);
}

void vpServoSecondOrder::resize()
{
  const Eigen::Index n = dim;
  for (Eigen::VectorXd *x : {&sd_dot, &sd_ddot, &rhs, &values, &values_star})
    x->setZero(n);
  cur.resize(n);
  next.resize(n);
  hasPrevious = false;
}

void vpServoSecondOrder::setInteractionMatrixType(const vpServo::vpServoIteractionMatrixType &type)
{
  if (type != vpServo::CURRENT && type != vpServo::DESIRED && type != vpServo::MEAN)
    throw vpException(vpException::badValue,
                      "vpServoSecondOrder::setInteractionMatrixType: type %d is not CURRENT, DESIRED or MEAN",
                      static_cast<int>(type));
  lType = type;
}

void vpServoSecondOrder::setGains(double kp_, double kd_)
{
  if (!std::isfinite(kp_) || kp_ < 0.)
    throw vpException(vpException::badValue, "vpServoSecondOrder::setGains: kp = %g must be finite and >= 0", kp_);
  if (!std::isfinite(kd_) || kd_ < 0.)
    throw vpException(vpException::badValue, "vpServoSecondOrder::setGains: kd = %g must be finite and >= 0", kd_);
  kp = kp_;
  kd = kd_;
  gainsSet = true;
}

void vpServoSecondOrder::setErrorDerivative(vpErrorDerivativeType type, double dt)
{
  const int t = static_cast<int>(type);
  if (t < ERROR_DERIVATIVE_LV || t > ERROR_DERIVATIVE_OBSERVER)
    throw vpException(vpException::badValue,
                      "vpServoSecondOrder::setErrorDerivative: the estimator %d is not one of ERROR_DERIVATIVE_LV (0) "
                      "to ERROR_DERIVATIVE_OBSERVER (4)",
                      t);
  const bool needs_dt = (type == ERROR_DERIVATIVE_FINITE_DIFFERENCE || type == ERROR_DERIVATIVE_OBSERVER);
  if (needs_dt && !(std::isfinite(dt) && dt > 0.))
    throw vpException(vpException::badValue, "vpServoSecondOrder::setErrorDerivative: the period dt = %g s must be > 0",
                      dt);
  edotType = type;
  dt_fd = dt;
  hasPrevious = false;
  updateObserverGains();
}

void vpServoSecondOrder::setObserverBandwidth(double omega)
{
  if (!std::isfinite(omega) || omega <= 0.)
    throw vpException(vpException::badValue,
                      "vpServoSecondOrder::setObserverBandwidth: omega_o = %g rad/s must be finite and > 0", omega);
  omega_o = omega;
  hasPrevious = false;
  updateObserverGains();
}

void vpServoSecondOrder::updateObserverGains()
{
  if (dt_fd <= 0.)
    return;
  // Eigenvalues of (I - K C) A at the discrete images of a third-order Butterworth pattern of radius omega_o, the
  // pole pattern of the steady-state Kalman filter of this chain of integrators driven by white noise on d_dot; in a
  // form accurate at any omega_o T (sovs_detail::observerGain()).
  obs_gain = sovs_detail::observerGain(omega_o, dt_fd);
}

void vpServoSecondOrder::setDesiredCameraMotion(const vpColVector &v_star, const vpColVector &a_star)
{
  const char *where = "vpServoSecondOrder::setDesiredCameraMotion";
  if (v_star.size() != 6)
    throw vpException(vpException::dimensionError, "%s: v_star must have 6 values (v, w), got %u", where,
                      v_star.size());
  if (a_star.size() != 6)
    throw vpException(vpException::dimensionError, "%s: a_star must have 6 values, got %u", where, a_star.size());
  checkFiniteVector(v_star, where, "v_star");
  checkFiniteVector(a_star, where, "a_star");
  for (unsigned int i = 0; i < 6; ++i) {
    v_cd[i] = v_star[i];
    v_cd_dot[i] = a_star[i];
  }
  // Classical acceleration to body-twist rate: v_dot = a + [v x w; 0].
  v_cd_dot.head<3>() += v_cd.head<3>().cross(v_cd.tail<3>());
  motionSet = true;
}

void vpServoSecondOrder::setDesiredFeatureRate(const vpColVector &s_star_dot)
{
  if (s_star_dot.size() != dim)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::setDesiredFeatureRate: s*_dot has %u values, the task has dimension %u",
                      s_star_dot.size(), dim);
  checkFiniteVector(s_star_dot, "vpServoSecondOrder::setDesiredFeatureRate", "s*_dot");
  for (unsigned int i = 0; i < dim; ++i)
    sd_dot[i] = s_star_dot[i];
}

void vpServoSecondOrder::setDesiredFeatureAcceleration(const vpColVector &s_star_ddot)
{
  if (s_star_ddot.size() != dim)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::setDesiredFeatureAcceleration: s*_ddot has %u values, the task has "
                      "dimension %u",
                      s_star_ddot.size(), dim);
  checkFiniteVector(s_star_ddot, "vpServoSecondOrder::setDesiredFeatureAcceleration", "s*_ddot");
  for (unsigned int i = 0; i < dim; ++i)
    sd_ddot[i] = s_star_ddot[i];
}

void vpServoSecondOrder::setPseudoInverseThreshold(double t)
{
  if (!std::isfinite(t) || t < 0. || t >= 1.)
    throw vpException(vpException::badValue,
                      "vpServoSecondOrder::setPseudoInverseThreshold: the threshold %g must be in [0, 1)", t);
  threshold = t;
}

void vpServoSecondOrder::resetErrorDerivative()
{
  hasPrevious = false;
}

vpColVector vpServoSecondOrder::computeControlLaw(const vpColVector &v)
{
  vpColVector a(6);
  computeControlLaw(v, a);
  return a;
}

void vpServoSecondOrder::computeError(const Entry &f, Eigen::Index row)
{
  if (f.own_error) {
    f.s->selectedValues(f.select, values.data() + row);
    f.s_star->selectedValues(f.select, values_star.data() + row);
    next.e.segment(row, f.dim) = values.segment(row, f.dim) - values_star.segment(row, f.dim);
    return;
  }
  const vpColVector ek = f.s->error(*f.s_star, f.select);
  if (ek.size() != f.dim)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::computeControlLaw: error() of feature at row %d returned %u values for %u "
                      "selected components",
                      static_cast<int>(row), ek.size(), f.dim);
  for (unsigned int i = 0; i < f.dim; ++i)
    next.e[row + i] = ek[i];
}

void vpServoSecondOrder::computeControlLaw(const vpColVector &v, vpColVector &a)
{
  const char *where = "vpServoSecondOrder::computeControlLaw";
  if (features.empty())
    throw vpException(vpException::notInitialized, "%s: no feature was added to the task; call addFeature() first",
                      where);
  if (!gainsSet)
    throw vpException(vpException::notInitialized, "%s: the gains were never set; call setGains(kp, kd) first", where);
  if (edotType == ERROR_DERIVATIVE_FROM_MOTION && !motionSet)
    throw vpException(vpException::notInitialized,
                      "%s: ERROR_DERIVATIVE_FROM_MOTION needs the desired camera motion; call "
                      "setDesiredCameraMotion() first",
                      where);
  if (v.size() != 6)
    throw vpException(vpException::dimensionError, "%s: the camera twist must have 6 values, got %u", where, v.size());
  checkFiniteVector(v, where, "v");
  Vector6 tw;
  for (unsigned int i = 0; i < 6; ++i)
    tw[i] = v[i];

  // Every result goes to next and is committed by one swap at the end: a call that throws leaves the task as it
  // was (the previous error, e-dot estimator and observer state, and what the getters return).
  Step &s = next;
  const Vector6 zero = Vector6::Zero();
  Eigen::Index row = 0;
  for (unsigned int k = 0; k < features.size(); ++k) {
    const Entry &f = features[k];
    checkEntry(f, k, where);
    if (!f.owned_star && !f.s_star->isInitialized())
      throw vpException(vpException::notInitialized,
                        "%s: the desired feature of feature %u was never built; call its buildFrom() first", where, k);
    auto Lk = s.L.middleRows(row, f.dim), Lk_dot = s.L_dot.middleRows(row, f.dim);
    auto Lk_star = s.L_star.middleRows(row, f.dim), Lk_star_dot = s.L_star_dot.middleRows(row, f.dim);
    if (motionSet)
      f.s->computeInteractionWithDesiredMotion(tw, v_cd, f.select, Lk, Lk_dot, s.L_cd.middleRows(row, f.dim),
                                               s.L_cd_dot.middleRows(row, f.dim));
    else
      f.s->computeInteraction(tw, f.select, Lk, Lk_dot);
    computeError(f, row);

    // A scene feature's s* is seen from c*, which moves with v_cd; a relative feature's s* is constant. The type can
    // change with the features' setters, so it is read at every call.
    const bool relative = f.s->dependsOnDesiredFrame();
    const bool star_moves = motionSet && !relative;
    if (star_moves || lType != vpServo::CURRENT)
      f.s_star->computeInteraction(star_moves ? v_cd : zero, f.select, Lk_star, Lk_star_dot);
    if (motionSet) {
      auto r = s.r_star.segment(row, f.dim), d = s.d_star.segment(row, f.dim);
      if (relative) {
        r.noalias() = s.L_cd.middleRows(row, f.dim).lazyProduct(v_cd);
        d.noalias() = s.L_cd.middleRows(row, f.dim).lazyProduct(v_cd_dot);
        d.noalias() += s.L_cd_dot.middleRows(row, f.dim).lazyProduct(v_cd);
      } else {
        r.noalias() = -Lk_star.lazyProduct(v_cd);
        d.noalias() = -Lk_star.lazyProduct(v_cd_dot);
        d.noalias() -= Lk_star_dot.lazyProduct(v_cd);
      }
    }
    row += f.dim;
  }
  checkFiniteResult(s.e, "e");

  estimateErrorDerivative(tw);
  checkFiniteResult(s.e_dot, "e_dot");

  switch (lType) {
  case vpServo::DESIRED:
    s.L_hat = s.L_star;
    s.L_hat_dot.setZero();
    break;
  case vpServo::MEAN:
    s.L_hat = 0.5 * (s.L + s.L_star);
    s.L_hat_dot = 0.5 * s.L_dot;
    break;
  default:
    s.L_hat = s.L;
    s.L_hat_dot = s.L_dot;
    break;
  }

  // (20) with the desired motion: a = L_hat^+ (s*_ddot - d* - kd e_dot - kp e - L [v x w; 0] - L_hat_dot v), where
  // the observer's d_hat stands for the unknown part of -d*.
  Vector6 coriolis;
  coriolis.head<3>() = tw.head<3>().cross(tw.tail<3>());
  coriolis.tail<3>().setZero();
  rhs = sd_ddot - kd * s.e_dot - kp * s.e;
  if (motionSet)
    rhs -= s.d_star;
  if (edotType == ERROR_DERIVATIVE_OBSERVER)
    rhs -= s.obs_d;
  rhs.noalias() -= s.L.lazyProduct(coriolis);
  rhs.noalias() -= s.L_hat_dot.lazyProduct(tw);
  pseudoInverse();

  const Vector6 acc = s.Lp.lazyProduct(rhs);
  for (unsigned int i = 0; i < 6; ++i)
    if (!std::isfinite(acc[i]))
      throw vpException(vpException::fatalError, "%s: acceleration component %u is not finite (%g): check the features",
                        where, i, acc[i]);

  if (edotType == ERROR_DERIVATIVE_OBSERVER) {
    // What the commanded acceleration makes of e_ddot until the next call: the observer's input.
    s.u.noalias() = s.L.lazyProduct(acc + coriolis);
    s.u.noalias() += s.L_dot.lazyProduct(tw);
    s.u -= sd_ddot;
    if (motionSet)
      s.u += s.d_star;
  }

  // Commit: nothing below throws.
  if (a.size() != 6)
    a.resize(6, false);
  for (unsigned int i = 0; i < 6; ++i)
    a[i] = acc[i];
  cur.swap(next);
  hasPrevious = true;
}

void vpServoSecondOrder::estimateErrorDerivative(const Vector6 &tw)
{
  // Into next, from the previous call's results in cur.
  Step &s = next;
  // e_dot from the twists alone: exact for a fixed s* (LV) or a known motion of it.
  auto fromTwists = [&] {
    s.e_dot.noalias() = s.L.lazyProduct(tw);
    s.e_dot -= sd_dot;
    if (motionSet)
      s.e_dot += s.r_star;
  };
  switch (edotType) {
  case ERROR_DERIVATIVE_LV:
    s.e_dot.noalias() = s.L.lazyProduct(tw);
    break;
  case ERROR_DERIVATIVE_LV_MINUS_SDOT:
    s.e_dot.noalias() = s.L.lazyProduct(tw);
    s.e_dot -= sd_dot;
    break;
  case ERROR_DERIVATIVE_FINITE_DIFFERENCE:
    if (hasPrevious)
      s.e_dot = (s.e - cur.e) / dt_fd;
    else
      fromTwists();
    break;
  case ERROR_DERIVATIVE_FROM_MOTION:
    fromTwists();
    break;
  case ERROR_DERIVATIVE_OBSERVER:
    if (hasPrevious) {
      s.obs_e = cur.obs_e;
      s.obs_e_dot = cur.obs_e_dot;
      s.obs_d = cur.obs_d;
      sovs_detail::observerUpdate(s.obs_e, s.obs_e_dot, s.obs_d, s.obs_nu, obs_gain, dt_fd, s.e, cur.u);
    } else {
      fromTwists();
      s.obs_e = s.e;
      s.obs_e_dot = s.e_dot;
      s.obs_d.setZero();
    }
    s.e_dot = s.obs_e_dot;
    break;
  }
}

void vpServoSecondOrder::pseudoInverse()
{
  Step &s = next;
  // L^+ = (L^T L)^+ L^T through the 6x6 normal matrix: fixed size, no allocation. Lazy products keep Eigen's
  // blocked GEMM, made for large matrices, out of these 6 x n ones.
  const Matrix6 A = s.L_hat.transpose().lazyProduct(s.L_hat);
  if (!A.allFinite())
    throw vpException(vpException::fatalError,
                      "vpServoSecondOrder::computeControlLaw: L^T L is not finite (the interaction matrix reaches %g): "
                      "check the features",
                      s.L_hat.cwiseAbs().maxCoeff());

  // Well-conditioned case (all PBVS and IBVS tasks away from singularities): invert by Cholesky. The 1-norm
  // condition number is within a factor 6 of lambda_max / lambda_min; below 1e10 every singular value is far above
  // the truncation threshold, so the eigen route below would keep them all and give the same result.
  llt.compute(A);
  if (llt.info() == Eigen::Success) {
    const Matrix6 Ainv = llt.solve(Matrix6::Identity());
    const double cond = A.cwiseAbs().colwise().sum().maxCoeff() * Ainv.cwiseAbs().colwise().sum().maxCoeff();
    if (std::isfinite(cond) && cond < 1e10) {
      s.Lp.noalias() = Ainv.lazyProduct(s.L_hat.transpose());
      s.rank = 6;
      return;
    }
  }

  // Near a singularity: drop the singular values sigma_i <= threshold * sigma_max, i.e. the eigenvalues of L^T L
  // below threshold^2 * lambda_max, so that the command stays finite.
  eig.compute(A);
  const Vector6 &lambda = eig.eigenvalues(); // increasing order
  const double lambda_max = lambda[5];
  Vector6 inv = Vector6::Zero();
  s.rank = 0;
  if (lambda_max > 0.) {
    const double cut = threshold * threshold * lambda_max;
    for (int i = 0; i < 6; ++i)
      if (lambda[i] > cut) {
        inv[i] = 1. / lambda[i];
        ++s.rank;
      }
  }
  const Matrix6 &V = eig.eigenvectors();
  const Matrix6 Ainv = V * inv.asDiagonal() * V.transpose();
  s.Lp.noalias() = Ainv.lazyProduct(s.L_hat.transpose());
}

vpColVector vpServoSecondOrder::getError() const
{
  return toVisp(cur.e);
}
vpColVector vpServoSecondOrder::getErrorDerivative() const
{
  return toVisp(cur.e_dot);
}
vpColVector vpServoSecondOrder::getObserverDisturbance() const
{
  return toVisp(edotType == ERROR_DERIVATIVE_OBSERVER ? cur.obs_d : Eigen::VectorXd(Eigen::VectorXd::Zero(dim)));
}
vpColVector vpServoSecondOrder::getDesiredMotionFeedForward() const
{
  return toVisp(motionSet ? Eigen::VectorXd(-cur.d_star) : Eigen::VectorXd(Eigen::VectorXd::Zero(dim)));
}
vpMatrix vpServoSecondOrder::getInteractionMatrix() const
{
  return toVisp(Eigen::MatrixXd(cur.L));
}
vpMatrix vpServoSecondOrder::getInteractionMatrixEstimate() const
{
  return toVisp(Eigen::MatrixXd(cur.L_hat));
}
vpMatrix vpServoSecondOrder::getInteractionMatrixDerivative() const
{
  return toVisp(Eigen::MatrixXd(cur.L_hat_dot));
}
vpMatrix vpServoSecondOrder::getPseudoInverse() const
{
  return toVisp(Eigen::MatrixXd(cur.Lp));
}

void vpServoSecondOrder::print(std::ostream &os) const
{
  const char *types[] = {"CURRENT", "DESIRED", "MEAN"};
  os << "Second-order visual servoing task: " << features.size() << " feature(s), dimension " << dim << "\n"
     << "  kp = " << kp << " 1/s^2, kd = " << kd << " 1/s" << (gainsSet ? "" : " (not set)") << ", interaction matrix "
     << types[lType == vpServo::DESIRED ? 1 : (lType == vpServo::MEAN ? 2 : 0)] << ", e_dot from "
     << edotName(edotType);
  if (edotType == ERROR_DERIVATIVE_FINITE_DIFFERENCE || edotType == ERROR_DERIVATIVE_OBSERVER)
    os << " (dt = " << dt_fd << " s)";
  if (edotType == ERROR_DERIVATIVE_OBSERVER)
    os << ", observer bandwidth " << omega_o << " rad/s";
  if (motionSet)
    os << "\n  desired camera twist " << v_cd.transpose();
  os << "\n  e = " << cur.e.transpose() << "\n  e_dot = " << cur.e_dot.transpose() << "\n  rank = " << cur.rank
     << std::endl;
}
