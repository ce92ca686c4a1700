// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <visp3/sovs/vpCameraVelocityIntegrator.h>

namespace
{
void checkTwist(const vpColVector &x, const char *name)
{
  if (x.size() != 6)
    throw vpException(vpException::dimensionError, "vpCameraVelocityIntegrator: %s must have 6 values, got %u", name,
                      x.size());
  for (unsigned int i = 0; i < 6; ++i)
    if (!std::isfinite(x[i]))
      throw vpException(vpException::badValue, "vpCameraVelocityIntegrator: %s[%u] is not finite (%g)", name, i, x[i]);
}

// Rate of the body twist for the classical acceleration a: v_dot = a + [v x w; 0].
void twistRate(const double *v, const vpColVector &a, double *rate)
{
  rate[0] = a[0] + v[1] * v[5] - v[2] * v[4];
  rate[1] = a[1] + v[2] * v[3] - v[0] * v[5];
  rate[2] = a[2] + v[0] * v[4] - v[1] * v[3];
  rate[3] = a[3];
  rate[4] = a[4];
  rate[5] = a[5];
}
} // namespace

vpCameraVelocityIntegrator::vpCameraVelocityIntegrator() : v(6, 0.) {}

vpCameraVelocityIntegrator::vpCameraVelocityIntegrator(const vpColVector &v0) : v(6, 0.)
{
  reset(v0);
}

void vpCameraVelocityIntegrator::reset(const vpColVector &v0)
{
  checkTwist(v0, "v0");
  v = v0;
}

void vpCameraVelocityIntegrator::reset()
{
  v = 0.;
}

const vpColVector &vpCameraVelocityIntegrator::integrate(const vpColVector &a, double dt)
{
  checkTwist(a, "a");
  if (!std::isfinite(dt) || dt <= 0.)
    throw vpException(vpException::badValue, "vpCameraVelocityIntegrator: dt = %g s must be > 0", dt);
  // Heun's method on v_dot = a + [v x w; 0] with a held over the period.
  double k1[6], k2[6], v1[6];
  twistRate(v.data, a, k1);
  for (unsigned int i = 0; i < 6; ++i)
    v1[i] = v[i] + dt * k1[i];
  twistRate(v1, a, k2);
  for (unsigned int i = 0; i < 6; ++i)
    v[i] += 0.5 * dt * (k1[i] + k2[i]);
  return v;
}
