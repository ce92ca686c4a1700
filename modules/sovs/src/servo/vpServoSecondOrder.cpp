#include <cmath>

#include <Eigen/Geometry>

#include <visp3/sovs/vpServoSecondOrder.h>
#include <visp3/vs/vpServoException.h>

namespace
{
vpMatrix toVisp(const Eigen::MatrixXd &M)
{
  vpMatrix out(static_cast<unsigned int>(M.rows()), static_cast<unsigned int>(M.cols()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      out[static_cast<unsigned int>(i)][static_cast<unsigned int>(j)] = M(i, j);
  return out;
}

vpColVector toVisp(const Eigen::VectorXd &x)
{
  vpColVector out(static_cast<unsigned int>(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i)
    out[static_cast<unsigned int>(i)] = x[i];
  return out;
}

void checkFiniteVector(const vpColVector &x, const char *name)
{
  for (unsigned int i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw vpServoException(vpServoException::servoError, "vpServoSecondOrder: %s[%u] is not finite (%g)", name, i,
                             x[i]);
}
} // namespace

vpServoSecondOrder::vpServoSecondOrder()
    : dim(0), lType(vpServo::CURRENT), edotType(ERROR_DERIVATIVE_LV), kp(0.), kd(0.), dt_fd(0.), threshold(1e-6),
      hasPrevious(false), rank(0)
{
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
    throw vpServoException(vpServoException::noFeatureError,
                           "vpServoSecondOrder::addFeature: the selection 0x%x keeps no component of the feature",
                           select);
  if (s_star == nullptr) {
    // Zero desired value: the feature's own duplicate, as vpServo does.
    ownedDesired.emplace_back(static_cast<vpBasicFeatureSecondOrder *>(s.duplicate()));
    s_star = ownedDesired.back().get();
  }
  if (s_star->getDimension(select) != d)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::addFeature: s has %u selected components but s* has %u", d,
                      s_star->getDimension(select));
  features.push_back(Entry{&s, s_star, select, d});
  dim += d;
  resize();
}

void vpServoSecondOrder::resize()
{
  const Eigen::Index n = dim;
  e.setZero(n);
  e_prev.setZero(n);
  e_dot.setZero(n);
  sd_dot.setZero(n);
  sd_ddot.setZero(n);
  rhs.setZero(n);
  values.setZero(n);
  values_star.setZero(n);
  L.setZero(n, 6);
  L_dot.setZero(n, 6);
  L_star.setZero(n, 6);
  L_star_dot.setZero(n, 6);
  L_hat.setZero(n, 6);
  L_hat_dot.setZero(n, 6);
  Lp.setZero(6, n);
  hasPrevious = false;
}

void vpServoSecondOrder::setInteractionMatrixType(const vpServo::vpServoIteractionMatrixType &type)
{
  if (type != vpServo::CURRENT && type != vpServo::DESIRED && type != vpServo::MEAN)
    throw vpServoException(vpServoException::servoError,
                           "vpServoSecondOrder: interaction matrix type %d is not CURRENT, DESIRED or MEAN",
                           static_cast<int>(type));
  lType = type;
}

void vpServoSecondOrder::setGains(double kp_, double kd_)
{
  if (!std::isfinite(kp_) || kp_ < 0.)
    throw vpServoException(vpServoException::servoError, "vpServoSecondOrder: kp = %g must be finite and >= 0", kp_);
  if (!std::isfinite(kd_) || kd_ < 0.)
    throw vpServoException(vpServoException::servoError, "vpServoSecondOrder: kd = %g must be finite and >= 0", kd_);
  kp = kp_;
  kd = kd_;
}

void vpServoSecondOrder::setErrorDerivative(vpErrorDerivativeType type, double dt)
{
  if (type == ERROR_DERIVATIVE_FINITE_DIFFERENCE && !(std::isfinite(dt) && dt > 0.))
    throw vpServoException(vpServoException::servoError,
                           "vpServoSecondOrder: the finite-difference time step dt = %g s must be > 0", dt);
  edotType = type;
  dt_fd = dt;
  hasPrevious = false;
}

void vpServoSecondOrder::setDesiredFeatureRate(const vpColVector &s_star_dot)
{
  if (s_star_dot.size() != dim)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::setDesiredFeatureRate: s*_dot has %u values, the task has dimension %u",
                      s_star_dot.size(), dim);
  checkFiniteVector(s_star_dot, "s*_dot");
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
  checkFiniteVector(s_star_ddot, "s*_ddot");
  for (unsigned int i = 0; i < dim; ++i)
    sd_ddot[i] = s_star_ddot[i];
}

void vpServoSecondOrder::setPseudoInverseThreshold(double t)
{
  if (!std::isfinite(t) || t < 0. || t >= 1.)
    throw vpServoException(vpServoException::servoError,
                           "vpServoSecondOrder: the pseudo-inverse threshold %g must be in [0, 1)", t);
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

void vpServoSecondOrder::computeControlLaw(const vpColVector &v, vpColVector &a)
{
  if (features.empty())
    throw vpServoException(vpServoException::noFeatureError,
                           "vpServoSecondOrder::computeControlLaw: no feature was added to the task");
  if (v.size() != 6)
    throw vpException(vpException::dimensionError,
                      "vpServoSecondOrder::computeControlLaw: the camera twist must have 6 values, got %u", v.size());
  checkFiniteVector(v, "v");
  Vector6 tw;
  for (unsigned int i = 0; i < 6; ++i)
    tw[i] = v[i];

  const Vector6 zero = Vector6::Zero();
  Eigen::Index row = 0;
  for (const Entry &f : features) {
    f.s->computeInteraction(tw, f.select, L.middleRows(row, f.dim), L_dot.middleRows(row, f.dim));
    f.s->selectedValues(f.select, values.data() + row);
    f.s_star->selectedValues(f.select, values_star.data() + row);
    if (lType != vpServo::CURRENT)
      f.s_star->computeInteraction(zero, f.select, L_star.middleRows(row, f.dim), L_star_dot.middleRows(row, f.dim));
    row += f.dim;
  }
  e = values - values_star;

  switch (edotType) {
  case ERROR_DERIVATIVE_LV:
    e_dot.noalias() = L.lazyProduct(tw);
    break;
  case ERROR_DERIVATIVE_LV_MINUS_SDOT:
    e_dot.noalias() = L.lazyProduct(tw);
    e_dot -= sd_dot;
    break;
  case ERROR_DERIVATIVE_FINITE_DIFFERENCE:
    if (hasPrevious) {
      e_dot = (e - e_prev) / dt_fd;
    } else {
      e_dot.noalias() = L.lazyProduct(tw);
      e_dot -= sd_dot;
    }
    break;
  }
  e_prev = e;
  hasPrevious = true;

  switch (lType) {
  case vpServo::DESIRED:
    L_hat = L_star;
    L_hat_dot.setZero();
    break;
  case vpServo::MEAN:
    L_hat = 0.5 * (L + L_star);
    L_hat_dot = 0.5 * L_dot;
    break;
  default:
    L_hat = L;
    L_hat_dot = L_dot;
    break;
  }

  // (20): a = L_hat^+ (s*_ddot - kd e_dot - kp e - L [v x w; 0] - L_hat_dot v)
  Vector6 coriolis;
  coriolis.head<3>() = tw.head<3>().cross(tw.tail<3>());
  coriolis.tail<3>().setZero();
  rhs = sd_ddot - kd * e_dot - kp * e;
  rhs.noalias() -= L.lazyProduct(coriolis);
  rhs.noalias() -= L_hat_dot.lazyProduct(tw);
  pseudoInverse();

  if (a.size() != 6)
    a.resize(6, false);
  const Vector6 acc = Lp.lazyProduct(rhs);
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(acc[i]))
      throw vpServoException(vpServoException::servoError,
                             "vpServoSecondOrder::computeControlLaw: acceleration component %u is not finite (%g): "
                             "check the features",
                             i, acc[i]);
    a[i] = acc[i];
  }
}

void vpServoSecondOrder::pseudoInverse()
{
  // L^+ = (L^T L)^+ L^T through the 6x6 normal matrix: fixed size, no allocation. Lazy products keep Eigen's
  // blocked GEMM, made for large matrices, out of these 6 x n ones.
  const Matrix6 A = L_hat.transpose().lazyProduct(L_hat);

  // Well-conditioned case (all PBVS and IBVS tasks away from singularities): invert by Cholesky. The 1-norm
  // condition number is within a factor 6 of lambda_max / lambda_min; below 1e10 every singular value is far above
  // the truncation threshold, so the eigen route below would keep them all and give the same result.
  llt.compute(A);
  if (llt.info() == Eigen::Success) {
    const Matrix6 Ainv = llt.solve(Matrix6::Identity());
    const double cond = A.cwiseAbs().colwise().sum().maxCoeff() * Ainv.cwiseAbs().colwise().sum().maxCoeff();
    if (std::isfinite(cond) && cond < 1e10) {
      Lp.noalias() = Ainv.lazyProduct(L_hat.transpose());
      rank = 6;
      return;
    }
  }

  // Near a singularity: drop the singular values sigma_i <= threshold * sigma_max, i.e. the eigenvalues of L^T L
  // below threshold^2 * lambda_max, so that the command stays finite.
  eig.compute(A);
  const Vector6 &lambda = eig.eigenvalues(); // increasing order
  const double lambda_max = lambda[5];
  Vector6 inv = Vector6::Zero();
  rank = 0;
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
  Lp.noalias() = Ainv.lazyProduct(L_hat.transpose());
}

vpColVector vpServoSecondOrder::getError() const
{
  return toVisp(e);
}
vpColVector vpServoSecondOrder::getErrorDerivative() const
{
  return toVisp(e_dot);
}
vpMatrix vpServoSecondOrder::getInteractionMatrix() const
{
  return toVisp(Eigen::MatrixXd(L));
}
vpMatrix vpServoSecondOrder::getInteractionMatrixEstimate() const
{
  return toVisp(Eigen::MatrixXd(L_hat));
}
vpMatrix vpServoSecondOrder::getInteractionMatrixDerivative() const
{
  return toVisp(Eigen::MatrixXd(L_hat_dot));
}
vpMatrix vpServoSecondOrder::getPseudoInverse() const
{
  return toVisp(Eigen::MatrixXd(Lp));
}

void vpServoSecondOrder::print(std::ostream &os) const
{
  const char *types[] = {"CURRENT", "DESIRED", "MEAN"};
  const char *edots[] = {"L v", "L v - s*_dot", "finite difference"};
  os << "Second-order visual servoing task: " << features.size() << " feature(s), dimension " << dim << "\n"
     << "  kp = " << kp << " 1/s^2, kd = " << kd << " 1/s, interaction matrix "
     << types[lType == vpServo::DESIRED ? 1 : (lType == vpServo::MEAN ? 2 : 0)] << ", e_dot from " << edots[edotType];
  if (edotType == ERROR_DERIVATIVE_FINITE_DIFFERENCE)
    os << " (dt = " << dt_fd << " s)";
  os << "\n  e = " << e.transpose() << "\n  e_dot = " << e_dot.transpose() << "\n  rank = " << rank << std::endl;
}
