#include <visp3/sovs/vpPaperScene.h>

#include <algorithm>
#include <cmath>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRzyxVector.h>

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
