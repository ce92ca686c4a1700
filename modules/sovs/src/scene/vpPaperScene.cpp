// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/sovs/vpPaperScene.h>

#include <algorithm>
#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRzyxVector.h>
#include <visp3/core/vpThetaUVector.h>

vpHomogeneousMatrix vpPaperScene::pose(double x, double y, double z, double tx_deg, double ty_deg, double tz_deg)
{
  const vpRotationMatrix R(vpRzyxVector(vpMath::rad(tz_deg), vpMath::rad(ty_deg), vpMath::rad(tx_deg)));
  return vpHomogeneousMatrix(vpTranslationVector(x, y, z), R);
}

void vpPaperScene::toPose(const vpHomogeneousMatrix &M, double p[6])
{
  const vpRzyxVector r(M.getRotationMatrix());
  p[0] = M[0][3];
  p[1] = M[1][3];
  p[2] = M[2][3];
  p[3] = vpMath::deg(r[2]);
  p[4] = vpMath::deg(r[1]);
  p[5] = vpMath::deg(r[0]);
}

vpHomogeneousMatrix vpPaperScene::tableI_bMo()
{
  return pose(0., 0., 2.5, 180., 0., 0.);
}

vpHomogeneousMatrix vpPaperScene::tableI_bMc0()
{
  return pose(-0.406, 0.206, 0.700, -15., 0., -50.);
}

vpHomogeneousMatrix vpPaperScene::tableI_bMcd()
{
  return pose(0.106, 0.006, 1.000, 0., 15., 20.);
}

vpCameraParameters vpPaperScene::simulationCamera()
{
  return vpCameraParameters(1297., 1298., 620.9, 238.2);
}

vpHomogeneousMatrix vpPaperScene::tableII_bMo()
{
  return pose(0.39, 0.10, -0.01, 0., 0., 180.);
}

vpHomogeneousMatrix vpPaperScene::tableII_bMc0()
{
  return pose(0.426, -0.180, 0.189, 156., -21., 149.);
}

vpHomogeneousMatrix vpPaperScene::tableII_bMcd()
{
  return pose(0.372, 0.183, 0.340, 180., 0., 90.);
}

double vpPaperScene::quinticPhase(double t, double tf)
{
  const double tau = std::min(1., std::max(0., t / tf));
  return 2. * M_PI * tau * tau * tau * (10. - 15. * tau + 6. * tau * tau);
}

vpHomogeneousMatrix vpPaperScene::trackingPose(const vpHomogeneousMatrix &bMcd0, double t, double tf, double lambda,
                                               double alpha_deg, double beta_deg)
{
  double p0[6];
  toPose(bMcd0, p0);
  const double p = quinticPhase(t, tf);
  const double sp = std::sin(p);
  return pose(p0[0] + lambda * sp, p0[1] + lambda * (std::cos(p) - 1.), p0[2] + lambda * sp, p0[3] + alpha_deg * sp,
              p0[4] + alpha_deg * sp, p0[5] + beta_deg * sp);
}

void vpPaperScene::trackingMotion(const vpHomogeneousMatrix &bMcd0, double t, vpColVector &v_star, vpColVector &a_star,
                                  double tf, double lambda, double alpha_deg, double beta_deg)
{
  // The phase and its two derivatives (zero outside [0, tf], where the phase is constant).
  const double tau = std::min(1., std::max(0., t / tf));
  const bool moving = t > 0. && t < tf;
  const double p = quinticPhase(t, tf);
  const double p_d = moving ? 2. * M_PI * 30. * tau * tau * (1. - tau) * (1. - tau) / tf : 0.;
  const double p_dd = moving ? 2. * M_PI * 60. * tau * (1. - tau) * (1. - 2. * tau) / (tf * tf) : 0.;
  const double s = std::sin(p), c = std::cos(p);
  // (30): the position and its derivatives in the base frame.
  const vpColVector p_dot = vpColVector({lambda * c * p_d, -lambda * s * p_d, lambda * c * p_d});
  const double u_dd = -s * p_d * p_d + c * p_dd; // d2/dt2 of sin p
  const vpColVector p_ddot = vpColVector({lambda * u_dd, -lambda * (c * p_d * p_d + s * p_dd), lambda * u_dd});
  // (31): the angles (x, y, z) and their derivatives.
  double p0[6];
  toPose(bMcd0, p0);
  const double k[3] = {vpMath::rad(alpha_deg), vpMath::rad(alpha_deg), vpMath::rad(beta_deg)};
  double th[3], th_d[3], th_dd[3];
  for (int i = 0; i < 3; ++i) {
    th[i] = vpMath::rad(p0[3 + i]) + k[i] * s;
    th_d[i] = k[i] * c * p_d;
    th_dd[i] = k[i] * u_dd;
  }
  const vpRotationMatrix Rx(vpThetaUVector(th[0], 0., 0.)), Ry(vpThetaUVector(0., th[1], 0.));
  const vpRotationMatrix R = vpRotationMatrix(vpThetaUVector(0., 0., th[2])) * Ry * Rx;
  const vpColVector x({1., 0., 0.}), y({0., 1., 0.}), z({0., 0., 1.});
  // omega = E theta_dot, E = [x, Rx^T y, Rx^T Ry^T z]; d/dt Rx^T = -a_dot [x]x Rx^T, d/dt Ry^T = -b_dot [y]x Ry^T.
  const vpColVector e_b = Rx.t() * y, e_c = Rx.t() * (Ry.t() * z);
  const vpColVector e_b_dot = -th_d[0] * vpColVector::crossProd(x, e_b);
  const vpColVector e_c_dot =
      -th_d[0] * vpColVector::crossProd(x, e_c) - th_d[1] * (Rx.t() * vpColVector::crossProd(y, Ry.t() * z));
  const vpColVector w = th_d[0] * x + th_d[1] * e_b + th_d[2] * e_c;
  const vpColVector w_dot = th_dd[0] * x + th_dd[1] * e_b + th_dd[2] * e_c + th_d[1] * e_b_dot + th_d[2] * e_c_dot;
  const vpColVector v = R.t() * p_dot, a_lin = R.t() * p_ddot;
  v_star.resize(6, false);
  a_star.resize(6, false);
  for (unsigned int i = 0; i < 3; ++i) {
    v_star[i] = v[i];
    v_star[i + 3] = w[i];
    a_star[i] = a_lin[i];
    a_star[i + 3] = w_dot[i];
  }
}

vpHomogeneousMatrix vpPaperScene::noisyPose(const vpHomogeneousMatrix &bMc, double sigma_t, double sigma_r,
                                            std::mt19937 &rng)
{
  if (!std::isfinite(sigma_t) || sigma_t < 0.)
    throw vpException(vpException::badValue, "vpPaperScene::noisyPose: sigma_t = %g m must be finite and >= 0",
                      sigma_t);
  if (!std::isfinite(sigma_r) || sigma_r < 0.)
    throw vpException(vpException::badValue, "vpPaperScene::noisyPose: sigma_r = %g rad must be finite and >= 0",
                      sigma_r);
  std::normal_distribution<double> n(0., 1.);
  vpColVector dr(6, 0.);
  for (unsigned int i = 3; i < 6; ++i)
    dr[i] = sigma_r * n(rng);
  vpHomogeneousMatrix M = bMc * vpExponentialMap::direct(dr, 1.);
  for (unsigned int i = 0; i < 3; ++i)
    M[i][3] += sigma_t * n(rng);
  return M;
}

vpPaperScene vpPaperScene::tableI(bool tracking_scene)
{
  vpPaperScene s;
  s.bMo = tableI_bMo();
  s.bMc0 = tableI_bMc0();
  s.bMcd0 = tableI_bMcd();
  s.marker_side = 0.2;
  s.cam = simulationCamera();
  if (tracking_scene) {
    s.tracking = true;
    s.bMc0 = s.bMcd0;
  }
  return s;
}

vpPaperScene vpPaperScene::tableII(const vpCameraParameters &camera, double side)
{
  if (!(std::isfinite(side) && side > 0.))
    throw vpException(vpException::badValue, "vpPaperScene::tableII: the marker side %g m is not finite and positive",
                      side);
  vpPaperScene s;
  s.bMo = tableII_bMo();
  s.bMc0 = tableII_bMc0();
  s.bMcd0 = tableII_bMcd();
  s.marker_side = side;
  s.cam = camera;
  return s;
}

namespace
{
bool isIdentity(const vpHomogeneousMatrix &M)
{
  for (unsigned int i = 0; i < 4; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      if (M[i][j] != (i == j ? 1. : 0.))
        return false;
  return true;
}
} // namespace

vpPaperScene vpPaperScene::placed(const vpHomogeneousMatrix &M) const
{
  for (unsigned int i = 0; i < 4; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      if (!std::isfinite(M[i][j]))
        throw vpException(vpException::badValue, "vpPaperScene::placed: entry (%u, %u) of the placement is %g", i, j,
                          M[i][j]);
  if (M[3][0] != 0. || M[3][1] != 0. || M[3][2] != 0. || M[3][3] != 1.)
    throw vpException(vpException::badValue,
                      "vpPaperScene::placed: the last row of the placement is %g %g %g %g, not 0 0 0 1", M[3][0],
                      M[3][1], M[3][2], M[3][3]);
  const vpHomogeneousMatrix &R = M;
  double off = 0.;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j) {
      double d = 0.;
      for (unsigned int k = 0; k < 3; ++k)
        d += M[k][i] * M[k][j];
      off = std::max(off, std::abs(d - (i == j ? 1. : 0.)));
    }
  const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
                     R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                     R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
  if (off > 1e-9 || std::abs(det - 1.) > 1e-9)
    throw vpException(vpException::badValue,
                      "vpPaperScene::placed: the rotation of the placement is not one (|R^T R - I| = %g, det R = %g)",
                      off, det);
  vpPaperScene s = *this;
  s.bMo = M * bMo;
  s.bMc0 = M * bMc0;
  s.bMcd0 = M * bMcd0;
  s.bMp = M * bMp;
  return s;
}

vpHomogeneousMatrix vpPaperScene::bMcd(double t) const
{
  if (!tracking)
    return bMcd0;
  if (isIdentity(bMp))
    return trackingPose(bMcd0, t, tf, lambda, alpha_deg, beta_deg);
  return bMp * trackingPose(bMp.inverse() * bMcd0, t, tf, lambda, alpha_deg, beta_deg);
}

void vpPaperScene::desiredCameraMotion(double t, vpColVector &v_star, vpColVector &a_star) const
{
  if (!tracking) {
    v_star = vpColVector(6, 0.);
    a_star = vpColVector(6, 0.);
    return;
  }
  // The twist and acceleration in c* do not depend on the placement; the circle's angles are the paper's in p.
  trackingMotion(isIdentity(bMp) ? bMcd0 : bMp.inverse() * bMcd0, t, v_star, a_star, tf, lambda, alpha_deg, beta_deg);
}

void vpPaperScene::desiredObjectTranslation(double t, vpColVector &s, vpColVector &s_dot, vpColVector &s_ddot) const
{
  auto at = [&](double ti) { return vpColVector((bMcd(ti).inverse() * bMo).getTranslationVector()); };
  s = at(t);
  if (!tracking) {
    s_dot = vpColVector(3, 0.);
    s_ddot = vpColVector(3, 0.);
    return;
  }
  const double h = 1e-3;
  const vpColVector m2 = at(t - 2 * h), m1 = at(t - h), p1 = at(t + h), p2 = at(t + 2 * h);
  s_dot = (m2 - 8. * m1 + 8. * p1 - p2) / (12. * h);
  s_ddot = (-1. * m2 + 16. * m1 - 30. * s + 16. * p1 - p2) / (12. * h * h);
}

std::array<vpColVector, 4> vpPaperScene::corners() const
{
  const double h = 0.5 * marker_side;
  std::array<vpColVector, 4> P;
  const double xy[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  for (int i = 0; i < 4; ++i) {
    P[i] = vpColVector(4, 1.);
    P[i][0] = xy[i][0];
    P[i][1] = xy[i][1];
    P[i][2] = 0.;
  }
  return P;
}
