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

#include "../feature/vpFeatureCheck.h"
#include "vpErrorDerivativeEstimator.h"
#include "vpNormalPseudoInverse.h"

namespace
{
using sovs::toVisp;
typedef Eigen::Matrix<double, Eigen::Dynamic, 6> MatrixX6;

using sovs_detail::checkFinite;

// Throws vpException::badValue naming the first value of x that is not finite.
void checkFiniteInput(const vpColVector &x, const char *where, const char *name)
{
  checkFinite(sovs::asEigen(x), where, name);
}

/*
  The arithmetic of (20) for a task of dimension N, or Eigen::Dynamic: the PBVS tasks (n = 6) take fixed sizes, whose
  loops unroll, with the operations of the dynamic expressions on each entry in the same order.
*/
template <int N> struct Law {
  typedef Eigen::Matrix<double, N, 1> Vector;
  typedef Eigen::Matrix<double, N, 6> Matrix;
  typedef Eigen::Matrix<double, 6, 1> Vector6;

  static Eigen::Map<const Vector> vec(const Eigen::VectorXd &x) { return Eigen::Map<const Vector>(x.data(), x.size()); }
  static Eigen::Map<const Matrix> mat(const MatrixX6 &M) { return Eigen::Map<const Matrix>(M.data(), M.rows(), 6); }

  // rhs = s*_ddot - kd e_dot - kp e - d* - d_hat - L [v x w; 0] - L_hat_dot v, d* and d_hat where not null.
  static void rightHandSide(const Eigen::VectorXd &sd_ddot, double kd, const Eigen::VectorXd &e_dot, double kp,
                            const Eigen::VectorXd &e, const Eigen::VectorXd *d_star, const Eigen::VectorXd *d_hat,
                            const MatrixX6 &L, const Vector6 &coriolis, const MatrixX6 &L_hat_dot, const Vector6 &tw,
                            Eigen::VectorXd &rhs)
  {
    Eigen::Map<Vector> r(rhs.data(), rhs.size());
    r = vec(sd_ddot) - kd * vec(e_dot) - kp * vec(e);
    if (d_star)
      r -= vec(*d_star);
    if (d_hat)
      r -= vec(*d_hat);
    r.noalias() -= mat(L).lazyProduct(coriolis);
    r.noalias() -= mat(L_hat_dot).lazyProduct(tw);
  }

  // Lp rhs as Eigen's lazy product with an inner size known at run time sums it: from zero, the columns in sequence.
  static Vector6 apply(const Eigen::Matrix<double, 6, Eigen::Dynamic> &Lp, const Eigen::VectorXd &rhs)
  {
    const Eigen::Index n = N == Eigen::Dynamic ? rhs.size() : N;
    Vector6 acc = Vector6::Zero();
    for (Eigen::Index k = 0; k < n; ++k)
      acc += Lp.col(k) * rhs[k];
    return acc;
  }

  // u = L (a + [v x w; 0]) + L_dot v - s*_ddot + d*, d* where not null.
  static void input(const MatrixX6 &L, const Vector6 &acc, const Vector6 &coriolis, const MatrixX6 &L_dot,
                    const Vector6 &tw, const Eigen::VectorXd &sd_ddot, const Eigen::VectorXd *d_star,
                    Eigen::VectorXd &u)
  {
    Eigen::Map<Vector> out(u.data(), u.size());
    out.noalias() = mat(L).lazyProduct(acc + coriolis);
    out.noalias() += mat(L_dot).lazyProduct(tw);
    out -= vec(sd_ddot);
    if (d_star)
      out += vec(*d_star);
  }
};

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

// What one call computes. A call writes into next() and, once it has succeeded, makes it cur(), which the getters
// and the next call read: a call that throws leaves the task as it was, without copying or allocating.
struct vpServoSecondOrder::Impl {
  struct Step {
    Eigen::VectorXd e, e_dot;
    Eigen::VectorXd r_star, d_star; // desired-motion parts of e_dot and e_ddot
    MatrixX6 L, L_dot, L_star, L_star_dot, L_hat, L_hat_dot, L_cd, L_cd_dot;
    Eigen::Matrix<double, 6, Eigen::Dynamic> Lp;
    unsigned int rank = 0;
    bool hat_is_current = true; // L_hat and L_hat_dot are L and L_dot (vpServo::CURRENT), not copied
    void resize(Eigen::Index n);
    const MatrixX6 &estimate() const { return hat_is_current ? L : L_hat; }
    const MatrixX6 &estimateDerivative() const { return hat_is_current ? L_dot : L_hat_dot; }
  };
  Step steps[2];
  int current = 0;
  Step &cur() { return steps[current]; }
  Step &next() { return steps[1 - current]; }
  void commit() { current = 1 - current; }
  Eigen::VectorXd sd_dot, sd_ddot; // the user's s*_dot and s*_ddot
  Eigen::VectorXd rhs, u;          // right-hand side of (20), commanded part of e_ddot
  std::unique_ptr<sovs_detail::ErrorDerivativeEstimator> estimator;
};

vpServoSecondOrder::vpServoSecondOrder()
    : dim(0), lType(vpServo::CURRENT), edotType(ERROR_DERIVATIVE_LV), kp(0.), kd(0.), period(0.), threshold(1e-6),
      omega_o(15.), gainsSet(false), motionSet(false), hasPrevious(false), v_cd(Vector6::Zero()),
      v_cd_dot(Vector6::Zero()), ws(new Impl)
{
  ws->estimator = sovs_detail::makeErrorDerivativeEstimator(edotType, omega_o, period, dim);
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
  const FeatureKind kind = kindOf(s);
  Entry f{&s, s_star, select, d, owned, kind != OtherFeature, typeid(*s_star) == typeid(s) ? kind : OtherFeature};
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
  if (!hasSameType(f))
    throw vpException(vpException::badValue,
                      "%s: the desired feature of feature %u (%s) is not of the type and representation of the "
                      "current one (%s)",
                      where, index, typeid(*f.s_star).name(), typeid(*f.s).name());
}

// The sovs feature classes: their error() is the plain s - s* of vpBasicFeature, computed in place on the hot path,
// and their hasSameTypeAs() compares the representation, read in place too when s* is of the same class (the dynamic
// types cannot change; the representation can).
vpServoSecondOrder::FeatureKind vpServoSecondOrder::kindOf(const vpBasicFeatureSecondOrder &s)
{
  const std::type_info &t = typeid(s);
  if (t == typeid(vpFeatureTranslationSecondOrder))
    return TranslationFeature;
  if (t == typeid(vpFeatureQuaternion))
    return QuaternionFeature;
  if (t == typeid(vpFeaturePointSecondOrder))
    return PointFeature;
  return OtherFeature;
}

bool vpServoSecondOrder::hasSameType(const Entry &f)
{
  switch (f.kind) {
  case TranslationFeature:
    return static_cast<const vpFeatureTranslationSecondOrder *>(f.s)->getFeatureTranslationType() ==
           static_cast<const vpFeatureTranslationSecondOrder *>(f.s_star)->getFeatureTranslationType();
  case QuaternionFeature:
    return static_cast<const vpFeatureQuaternion *>(f.s)->getFeatureQuaternionType() ==
           static_cast<const vpFeatureQuaternion *>(f.s_star)->getFeatureQuaternionType();
  case PointFeature:
    return true;
  case OtherFeature:
    break;
  }
  return f.s->hasSameTypeAs(*f.s_star);
}

void vpServoSecondOrder::Impl::Step::resize(Eigen::Index n)
{
  for (Eigen::VectorXd *x : {&e, &e_dot, &r_star, &d_star})
    x->setZero(n);
  for (MatrixX6 *M : {&L, &L_dot, &L_star, &L_star_dot, &L_hat, &L_hat_dot, &L_cd, &L_cd_dot})
    M->setZero(n, 6);
  Lp.setZero(6, n);
  rank = 0;
  hat_is_current = true;
}

void vpServoSecondOrder::resize()
{
  const Eigen::Index n = dim;
  for (Eigen::VectorXd *x : {&ws->sd_dot, &ws->sd_ddot, &ws->rhs, &ws->u})
    x->setZero(n);
  for (Impl::Step &step : ws->steps)
    step.resize(n);
  // The observer's state has the task's dimension: it restarts.
  ws->estimator = sovs_detail::makeErrorDerivativeEstimator(edotType, omega_o, period, dim);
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
  if (type == ERROR_DERIVATIVE_OBSERVER && edotType == ERROR_DERIVATIVE_OBSERVER)
    ws->estimator->configure(omega_o, dt);
  else
    ws->estimator = sovs_detail::makeErrorDerivativeEstimator(type, omega_o, dt, dim);
  edotType = type;
  period = dt;
  hasPrevious = false;
}

void vpServoSecondOrder::setObserverBandwidth(double omega)
{
  if (!std::isfinite(omega) || omega <= 0.)
    throw vpException(vpException::badValue,
                      "vpServoSecondOrder::setObserverBandwidth: omega_o = %g rad/s must be finite and > 0", omega);
  if (edotType == ERROR_DERIVATIVE_OBSERVER)
    ws->estimator->configure(omega, period);
  omega_o = omega;
  hasPrevious = false;
}

void vpServoSecondOrder::setDesiredCameraMotion(const vpColVector &v_star, const vpColVector &a_star)
{
  const char *where = "vpServoSecondOrder::setDesiredCameraMotion";
  if (v_star.size() != 6)
    throw vpException(vpException::dimensionError, "%s: v_star must have 6 values (v, w), got %u", where,
                      v_star.size());
  if (a_star.size() != 6)
    throw vpException(vpException::dimensionError, "%s: a_star must have 6 values, got %u", where, a_star.size());
  checkFiniteInput(v_star, where, "v_star");
  checkFiniteInput(a_star, where, "a_star");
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
  checkFiniteInput(s_star_dot, "vpServoSecondOrder::setDesiredFeatureRate", "s*_dot");
  for (unsigned int i = 0; i < dim; ++i)
    ws->sd_dot[i] = s_star_dot[i];
}

void vpServoSecondOrder::setDesiredFeatureAcceleration(const vpColVector &s_star_ddot)
{
  if (s_star_ddot.size() != dim)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::setDesiredFeatureAcceleration: s*_ddot has %u values, the task has "
                      "dimension %u",
                      s_star_ddot.size(), dim);
  checkFiniteInput(s_star_ddot, "vpServoSecondOrder::setDesiredFeatureAcceleration", "s*_ddot");
  for (unsigned int i = 0; i < dim; ++i)
    ws->sd_ddot[i] = s_star_ddot[i];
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
  Eigen::VectorXd &e = ws->next().e;
  if (f.own_error) {
    // s - s* of the selected components, read in place.
    const vpColVector &s = f.s->s, &s_star = f.s_star->s;
    Eigen::Index k = row;
    for (unsigned int i = 0; i < f.s->dim_s; ++i)
      if (vpBasicFeature::FEATURE_LINE[i] & f.select)
        e[k++] = s[i] - s_star[i];
    return;
  }
  const vpColVector ek = f.s->error(*f.s_star, f.select);
  if (ek.size() != f.dim)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::computeControlLaw: error() of feature at row %d returned %u values for %u "
                      "selected components",
                      static_cast<int>(row), ek.size(), f.dim);
  for (unsigned int i = 0; i < f.dim; ++i)
    e[row + i] = ek[i];
}

void vpServoSecondOrder::computeFeatures(const Vector6 &tw, const char *where)
{
  Impl::Step &s = ws->next();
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
  checkFiniteInput(v, where, "v");
  Vector6 tw;
  for (unsigned int i = 0; i < 6; ++i)
    tw[i] = v[i];

  // Every result goes to next and is committed at the end (one swap, and the estimator's commit()): a call that
  // throws leaves the task as it was (the previous error, e-dot estimator and observer state, and what the getters
  // return).
  Impl &w = *ws;
  Impl::Step &s = w.next();
  computeFeatures(tw, where);
  checkFinite(s.e, where, "e", vpException::fatalError);

  const sovs_detail::ErrorDerivativeInput in{s.L, tw, s.e, w.cur().e, w.sd_dot, s.r_star, motionSet, hasPrevious};
  w.estimator->estimate(in, s.e_dot);
  checkFinite(s.e_dot, where, "e_dot", vpException::fatalError);

  s.hat_is_current = false;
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
    s.hat_is_current = true;
    break;
  }

  // (20) with the desired motion: a = L_hat^+ (s*_ddot - d* - kd e_dot - kp e - L [v x w; 0] - L_hat_dot v), where
  // the observer's d_hat stands for the unknown part of -d*.
  Vector6 coriolis;
  coriolis.head<3>() = tw.head<3>().cross(tw.tail<3>());
  coriolis.tail<3>().setZero();
  const bool six = dim == 6;
  const Eigen::VectorXd *d_star = motionSet ? &s.d_star : nullptr;
  const Eigen::VectorXd *d_hat = w.estimator->pendingDisturbance();
  (six ? Law<6>::rightHandSide : Law<Eigen::Dynamic>::rightHandSide)(w.sd_ddot, kd, s.e_dot, kp, s.e, d_star, d_hat,
                                                                     s.L, coriolis, s.estimateDerivative(), tw, w.rhs);
  s.rank = sovs_detail::normalPseudoInverse(s.estimate(), threshold, s.Lp, where);

  const Vector6 acc = six ? Law<6>::apply(s.Lp, w.rhs) : Law<Eigen::Dynamic>::apply(s.Lp, w.rhs);
  checkFinite(acc, where, "a", vpException::fatalError);

  // What the commanded acceleration makes of e_ddot until the next call: the observer's input.
  if (w.estimator->needsInput())
    (six ? Law<6>::input : Law<Eigen::Dynamic>::input)(s.L, acc, coriolis, s.L_dot, tw, w.sd_ddot, d_star, w.u);

  // Commit: nothing below throws.
  if (a.size() != 6)
    a.resize(6, false);
  for (unsigned int i = 0; i < 6; ++i)
    a[i] = acc[i];
  w.estimator->commit(w.u);
  w.commit();
  hasPrevious = true;
}

unsigned int vpServoSecondOrder::getRank() const
{
  return ws->cur().rank;
}
vpColVector vpServoSecondOrder::getError() const
{
  return toVisp(ws->cur().e);
}
vpColVector vpServoSecondOrder::getErrorDerivative() const
{
  return toVisp(ws->cur().e_dot);
}
vpColVector vpServoSecondOrder::getObserverDisturbance() const
{
  const Eigen::VectorXd *d_hat = ws->estimator->disturbance();
  return toVisp(d_hat ? *d_hat : Eigen::VectorXd(Eigen::VectorXd::Zero(dim)));
}
vpColVector vpServoSecondOrder::getDesiredMotionFeedForward() const
{
  return toVisp(motionSet ? Eigen::VectorXd(-ws->cur().d_star) : Eigen::VectorXd(Eigen::VectorXd::Zero(dim)));
}
vpMatrix vpServoSecondOrder::getInteractionMatrix() const
{
  return toVisp(Eigen::MatrixXd(ws->cur().L));
}
vpMatrix vpServoSecondOrder::getInteractionMatrixEstimate() const
{
  return toVisp(Eigen::MatrixXd(ws->cur().estimate()));
}
vpMatrix vpServoSecondOrder::getInteractionMatrixDerivative() const
{
  return toVisp(Eigen::MatrixXd(ws->cur().estimateDerivative()));
}
vpMatrix vpServoSecondOrder::getPseudoInverse() const
{
  return toVisp(Eigen::MatrixXd(ws->cur().Lp));
}

void vpServoSecondOrder::print(std::ostream &os) const
{
  const char *types[] = {"CURRENT", "DESIRED", "MEAN"};
  os << "Second-order visual servoing task: " << features.size() << " feature(s), dimension " << dim << "\n"
     << "  kp = " << kp << " 1/s^2, kd = " << kd << " 1/s" << (gainsSet ? "" : " (not set)") << ", interaction matrix "
     << types[lType == vpServo::DESIRED ? 1 : (lType == vpServo::MEAN ? 2 : 0)] << ", e_dot from "
     << edotName(edotType);
  if (edotType == ERROR_DERIVATIVE_FINITE_DIFFERENCE || edotType == ERROR_DERIVATIVE_OBSERVER)
    os << " (dt = " << period << " s)";
  if (edotType == ERROR_DERIVATIVE_OBSERVER)
    os << ", observer bandwidth " << omega_o << " rad/s";
  if (motionSet)
    os << "\n  desired camera twist " << v_cd.transpose();
  os << "\n  e = " << ws->cur().e.transpose() << "\n  e_dot = " << ws->cur().e_dot.transpose()
     << "\n  rank = " << ws->cur().rank << std::endl;
}
