// SPDX-License-Identifier: GPL-3.0-or-later
// The discretisation of vpErrorObserver (vpServoSecondOrder's ERROR_DERIVATIVE_OBSERVER) at small omega_o T: its gain
// against the series of the closed form, and its lag behind a ramp of the disturbance against the continuous-time
// value.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/sovs/vpErrorObserver.h>

namespace
{
// The gains to third order in x = omega_o T, from the series of (1 + c0, (3 - 3c0 - c1 + c2) / 2, 1 + c0 + c1 + c2)
// for the roots exp(x {-1, e^{+-2i pi/3}}): 2x - 2x^2 + 4x^3/3, 2x^2 - 2x^3 + 7x^4/6, x^3 - x^4 + x^5/2 (then divided
// by 1, T, T^2). The neglected terms are O(x^3) relative, below 1e-15 at x <= 1e-5.
Eigen::Vector3d gainSeries(double omega_o, double T)
{
  const double x = omega_o * T, x2 = x * x, x3 = x2 * x;
  return Eigen::Vector3d(2. * x - 2. * x2 + 4. / 3. * x3, (2. * x2 - 2. * x3 + 7. / 6. * x3 * x) / T,
                         (x3 - x3 * x + 0.5 * x3 * x2) / (T * T));
}

// Steady lag d - d_hat of the observer behind the disturbance d(t) = c t, driven by the error it makes,
// e(t) = c t^3 / 6 (u = 0), started like vpServoSecondOrder from e_hat = e, e_dot_hat = e_dot, d_hat = 0. Run over
// omega_o t = 16, where the slowest modes of the estimation error, exp(-omega_o t / 2), are down to 3e-4 of the lag
// (1.6e7 updates at omega_o T = 1e-6).
double rampLag(double omega_o, double T, double c)
{
  vpErrorObserver observer(omega_o, T);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(1);
  observer.initialize(e, e);
  const long long steps = static_cast<long long>(std::llround(16. / (omega_o * T)));
  for (long long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * T;
    e[0] = c * t * t * t / 6.;
    observer.update(e);
  }
  return c * static_cast<double>(steps) * T - observer.getDisturbance()[0];
}
} // namespace

// Written with the coefficients of the characteristic polynomial, the gain on d is a difference of O(1) numbers that
// is O((omega_o T)^3): at omega_o T = 1e-7 it came out negative (-0.044 for omega_o = 1, T = 1e-7, against 1e-7).
// The form of vpErrorObserver::gain() matches the series to rounding at 1e-5 and 1e-7.
TEST(ErrorObserverDiscretisation, GainMatchesItsSeriesAtSmallOmegaT)
{
  for (double omega_o : {1., 15.}) {
    for (double x : {1e-5, 1e-7, 1e-9}) {
      const double T = x / omega_o;
      const Eigen::Vector3d K = vpErrorObserver::gain(omega_o, T), S = gainSeries(omega_o, T);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(K[i] / S[i], 1., 1e-12) << "omega_o " << omega_o << ", omega_o T " << x << ", gain " << i;
    }
  }
  // Where omega_o T is not small, the closed form computed in long double (cancellation costs at most 1e3 of its
  // 1e-19 rounding at 0.1) is kept to rounding, on both sides of the switch between the two forms at 1/2 and at the
  // default bandwidth (0.75 at 15 rad/s and 20 Hz).
  for (double x : {0.1, 0.4999999, 0.5, 0.75, 3.}) {
    const long double w = 15., T = x / 15., lx = w * T;
    const long double z1 = std::exp(-lx), r = std::exp(-lx / 2), th = std::sqrt(3.L) / 2 * lx;
    const long double c2 = -(z1 + 2 * r * std::cos(th)), c1 = r * r + 2 * z1 * r * std::cos(th), c0 = -z1 * r * r;
    const long double ref[3] = {1 + c0, (3 - 3 * c0 - c1 + c2) / (2 * T), (1 + c0 + c1 + c2) / (T * T)};
    const Eigen::Vector3d K = vpErrorObserver::gain(15., static_cast<double>(T));
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(K[i] / static_cast<double>(ref[i]), 1., 1e-14) << "omega_o T " << x << ", gain " << i;
  }
}

// For the Butterworth pattern the continuous-time observer lags a ramp of d by 2 d_dot / omega_o. The discrete one
// tends to it as omega_o T -> 0: the lag at omega_o T = 1e-6 must be that of 1e-5, both within 1e-3 of the
// continuous value (measured: see the output). At 1e-6 the gain on d, of order (omega_o T)^3 = 1e-18, is below the
// rounding of the coefficients of the characteristic polynomial: written with them, it would be lost.
TEST(ErrorObserverDiscretisation, RampLagAtSmallOmegaTIsTheContinuousOne)
{
  const double omega_o = 1., c = 0.5, continuous = 2. * c / omega_o;
  const double lag5 = rampLag(omega_o, 1e-5, c), lag6 = rampLag(omega_o, 1e-6, c);
  std::printf("ramp lag of the observer / continuous 2 d_dot / omega_o: omega_o T = 1e-5: %.6f, 1e-6: %.6f\n",
              lag5 / continuous, lag6 / continuous);
  EXPECT_NEAR(lag5 / continuous, 1., 1e-3);
  EXPECT_NEAR(lag6 / continuous, 1., 1e-3);
  EXPECT_NEAR(lag6 / lag5, 1., 1e-3);
}
