// SPDX-License-Identifier: GPL-3.0-or-later
/*
  The observer of vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, per error component: e_ddot = u + d with d held
  between two samples, state (e, e_dot, d), predicted with the previous call's u and corrected by the measured e.
  Internal to the module (its tests include it); the equations are in vpServoSecondOrder's class documentation.
*/
#ifndef vpErrorObserver_h
#define vpErrorObserver_h

#include <cmath>

#include <Eigen/Core>

namespace sovs_detail
{
/*
  Gain K placing the eigenvalues of (I - K C) A at z_i = exp(s_i T), s_i in omega_o {-1, exp(+-2i pi/3)}: with
  (z - z1)(z^2 - 2 r cos(th) z + r^2) = z^3 + c2 z^2 + c1 z + c0,
    K = (1 + c0, (3 - 3 c0 - c1 + c2) / (2T), (1 + c0 + c1 + c2) / T^2).
  The last two are differences of O(1) numbers that are O((w T)^2) and O((w T)^3): at w T = 1e-7 the third is lost to
  rounding. With eps_i = z_i - 1 and their elementary symmetric functions s1, s2, s3, c2 = -3 - s1,
  c1 = 3 + 2 s1 + s2 and c0 = -1 - s1 - s2 - s3, so that
    K = (-expm1(-2 w T), (s2 + 3 s3 / 2) / T, -s3 / T^2),
  where every eps_i comes from expm1 and sin (no 1 - cos) and s2, s3 are sums of terms of one sign: a few ulps at any
  w T. Above w T = 1/2 the direct form loses at most (w T)^-3 = 8 times the rounding of its terms, as accurate, and
  it is used there so that the gains of the default bandwidth (w T = 0.75 at 15 rad/s and 20 Hz) are those the
  study's results were computed with, bit for bit.
*/
inline Eigen::Vector3d observerGain(double omega_o, double T)
{
  const double wT = omega_o * T;
  if (wT >= 0.5) {
    const double z1 = std::exp(-wT), r = std::exp(-0.5 * wT), th = 0.5 * std::sqrt(3.) * wT;
    const double c2 = -(z1 + 2. * r * std::cos(th)), c1 = r * r + 2. * z1 * r * std::cos(th), c0 = -z1 * r * r;
    return Eigen::Vector3d(1. + c0, (3. - 3. * c0 - c1 + c2) / (2. * T), (1. + c0 + c1 + c2) / (T * T));
  }
  const double eps1 = std::expm1(-wT); // z1 - 1
  // z2 - 1 = r e^{i th} - 1 = alpha + i beta, with r = exp(-wT / 2) and th = sqrt(3) wT / 2.
  const double th = 0.5 * std::sqrt(3.) * wT, half = std::sin(0.5 * th);
  const double alpha = std::expm1(-0.5 * wT) * std::cos(th) - 2. * half * half;
  const double beta = std::exp(-0.5 * wT) * std::sin(th);
  const double m2 = alpha * alpha + beta * beta; // |z2 - 1|^2 = eps2 eps3
  const double s2 = 2. * alpha * eps1 + m2, s3 = eps1 * m2;
  return Eigen::Vector3d(-std::expm1(-2. * wT), (s2 + 1.5 * s3) / T, -s3 / (T * T));
}

/*
  One step of the observer: prediction over T with the previous call's u and d_hat held, then correction of
  (e_hat, e_dot_hat, d_hat) by the measured error e; nu receives the innovation. All of the same size: no allocation.
*/
template <typename V, typename E, typename U>
void observerUpdate(V &e_hat, V &e_dot_hat, V &d_hat, V &nu, const Eigen::Vector3d &K, double T, const E &e, const U &u)
{
  e_hat += T * e_dot_hat + 0.5 * T * T * (u + d_hat);
  e_dot_hat += T * (u + d_hat);
  nu = e - e_hat;
  e_hat += K[0] * nu;
  e_dot_hat += K[1] * nu;
  d_hat += K[2] * nu;
}
} // namespace sovs_detail

#endif
