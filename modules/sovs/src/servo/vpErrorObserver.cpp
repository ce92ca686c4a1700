// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpErrorObserver.h>

#include "../feature/vpFeatureCheck.h"

namespace
{
void checkRate(double x, const char *where, const char *name, const char *unit)
{
  if (!std::isfinite(x) || x <= 0.)
    throw vpException(vpException::badValue, "%s: %s = %g %s must be finite and > 0", where, name, x, unit);
}
} // namespace

vpErrorObserver::vpErrorObserver(double omega, double period)
    : omega_o(omega), T(period), K(gain(omega, period)), initialized(false)
{
}

/*
  With (z - z1)(z^2 - 2 r cos(th) z + r^2) = z^3 + c2 z^2 + c1 z + c0, the closed form
    K = (1 + c0, (3 - 3 c0 - c1 + c2) / (2T), (1 + c0 + c1 + c2) / T^2)
  has its last two gains as differences of O(1) numbers that are O((w T)^2) and O((w T)^3): at w T = 1e-7 the third
  is lost to rounding. With eps_i = z_i - 1 and their elementary symmetric functions s1, s2, s3, c2 = -3 - s1,
  c1 = 3 + 2 s1 + s2 and c0 = -1 - s1 - s2 - s3, so that
    K = (-expm1(-2 w T), (s2 + 3 s3 / 2) / T, -s3 / T^2),
  where every eps_i comes from expm1 and sin (no 1 - cos) and s2, s3 are sums of terms of one sign: a few ulps at any
  w T. Above w T = 1/2 the direct form loses at most (w T)^-3 = 8 times the rounding of its terms, as accurate, and
  it is kept there so that the gains of the default bandwidth (w T = 0.75 at 15 rad/s and 20 Hz) are those of the
  closed form, bit for bit.
*/
Eigen::Vector3d vpErrorObserver::gain(double omega, double period)
{
  checkRate(omega, "vpErrorObserver::gain", "omega_o", "rad/s");
  checkRate(period, "vpErrorObserver::gain", "T", "s");
  const double wT = omega * period;
  if (wT >= 0.5) {
    const double z1 = std::exp(-wT), r = std::exp(-0.5 * wT), th = 0.5 * std::sqrt(3.) * wT;
    const double c2 = -(z1 + 2. * r * std::cos(th)), c1 = r * r + 2. * z1 * r * std::cos(th), c0 = -z1 * r * r;
    return Eigen::Vector3d(1. + c0, (3. - 3. * c0 - c1 + c2) / (2. * period), (1. + c0 + c1 + c2) / (period * period));
  }
  const double eps1 = std::expm1(-wT); // z1 - 1
  // z2 - 1 = r e^{i th} - 1 = alpha + i beta, with r = exp(-wT / 2) and th = sqrt(3) wT / 2.
  const double th = 0.5 * std::sqrt(3.) * wT, half = std::sin(0.5 * th);
  const double alpha = std::expm1(-0.5 * wT) * std::cos(th) - 2. * half * half;
  const double beta = std::exp(-0.5 * wT) * std::sin(th);
  const double m2 = alpha * alpha + beta * beta; // |z2 - 1|^2 = eps2 eps3
  const double s2 = 2. * alpha * eps1 + m2, s3 = eps1 * m2;
  return Eigen::Vector3d(-std::expm1(-2. * wT), (s2 + 1.5 * s3) / period, -s3 / (period * period));
}

void vpErrorObserver::setBandwidth(double omega)
{
  K = gain(omega, T);
  omega_o = omega;
}

void vpErrorObserver::setPeriod(double period)
{
  K = gain(omega_o, period);
  T = period;
}

void vpErrorObserver::checkVector(const Eigen::Ref<const Eigen::VectorXd> &x, const char *where, const char *name) const
{
  if (x.size() != e_hat.size())
    throw vpException(vpException::dimensionError, "%s: %s has %d values, the observer has %d components", where, name,
                      static_cast<int>(x.size()), static_cast<int>(e_hat.size()));
  sovs_detail::checkFinite(x, where, name);
}

void vpErrorObserver::initialize(const Eigen::Ref<const Eigen::VectorXd> &e,
                                 const Eigen::Ref<const Eigen::VectorXd> &e_dot)
{
  const char *where = "vpErrorObserver::initialize";
  if (e.size() == 0)
    throw vpException(vpException::dimensionError, "%s: the error has no component", where);
  if (e_dot.size() != e.size())
    throw vpException(vpException::dimensionError, "%s: e_dot has %d values, e has %d", where,
                      static_cast<int>(e_dot.size()), static_cast<int>(e.size()));
  sovs_detail::checkFinite(e, where, "e");
  sovs_detail::checkFinite(e_dot, where, "e_dot");
  e_hat = e;
  e_dot_hat = e_dot;
  d_hat.setZero(e.size());
  nu.setZero(e.size());
  u.setZero(e.size());
  initialized = true;
}

void vpErrorObserver::initialize(const vpColVector &e, const vpColVector &e_dot)
{
  initialize(Eigen::Map<const Eigen::VectorXd>(e.data, e.size()),
             Eigen::Map<const Eigen::VectorXd>(e_dot.data, e_dot.size()));
}

void vpErrorObserver::update(const Eigen::Ref<const Eigen::VectorXd> &e)
{
  const char *where = "vpErrorObserver::update";
  if (!initialized)
    throw vpException(vpException::notInitialized, "%s: the observer has no state; call initialize() first", where);
  checkVector(e, where, "e");
  // Predict over T with the held input and disturbance, then correct by the innovation nu; one pass over the
  // components, each the same operations as the vector form.
  // The state is read and written through local pointers and scalars, which the compiler need not reload after each
  // store; x * 0 is 0 for a finite x and NaN otherwise, so one sum tells whether the whole state is finite.
  const double T2 = 0.5 * T * T, K0 = K[0], K1 = K[1], K2 = K[2];
  double *x = e_hat.data(), *x_dot = e_dot_hat.data(), *d = d_hat.data(), *innovation = nu.data();
  const double *input = u.data(), *measured = e.data();
  double finite = 0.;
  for (Eigen::Index i = 0; i < e_hat.size(); ++i) {
    const double ud = input[i] + d[i];
    double xi = x[i] + (T * x_dot[i] + T2 * ud), xi_dot = x_dot[i] + T * ud;
    const double n = measured[i] - xi;
    xi += K0 * n;
    xi_dot += K1 * n;
    const double di = d[i] + K2 * n;
    x[i] = xi;
    x_dot[i] = xi_dot;
    d[i] = di;
    innovation[i] = n;
    finite += xi * 0. + xi_dot * 0. + di * 0.;
  }
  if (finite != 0.) {
    initialized = false;
    throw vpException(vpException::fatalError,
                      "%s: the state is not finite (the error or the input is too large); the observer was reset",
                      where);
  }
}

void vpErrorObserver::update(const vpColVector &e)
{
  update(Eigen::Map<const Eigen::VectorXd>(e.data, e.size()));
}

void vpErrorObserver::setInput(const Eigen::Ref<const Eigen::VectorXd> &u_next)
{
  const char *where = "vpErrorObserver::setInput";
  if (!initialized)
    throw vpException(vpException::notInitialized, "%s: the observer has no state; call initialize() first", where);
  checkVector(u_next, where, "u");
  u = u_next;
}
