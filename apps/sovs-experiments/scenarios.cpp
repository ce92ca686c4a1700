#include "scenarios.h"

#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRzyxVector.h>

#include "study.h"

namespace study
{
vpHomogeneousMatrix paperPose(double x, double y, double z, double tx, double ty, double tz)
{
  const vpRotationMatrix R(vpRzyxVector(vpMath::rad(tz), vpMath::rad(ty), vpMath::rad(tx)));
  return vpHomogeneousMatrix(vpTranslationVector(x, y, z), R);
}

void toPaperPose(const vpHomogeneousMatrix &M, double p[6])
{
  const vpRzyxVector r(M.getRotationMatrix());
  p[0] = M[0][3];
  p[1] = M[1][3];
  p[2] = M[2][3];
  p[3] = vpMath::deg(r[2]);
  p[4] = vpMath::deg(r[1]);
  p[5] = vpMath::deg(r[0]);
}

vpCameraParameters paperCamera()
{
  return vpCameraParameters(1297., 1298., 620.9, 238.2);
}

vpCameraParameters gen3Camera()
{
  return vpCameraParameters(1297.672904, 1298.631344, 620.914026, 238.280325);
}

vpHomogeneousMatrix renderedTagInMarker()
{
  return vpHomogeneousMatrix(0., 0., 0., M_PI, 0., 0.);
}

double quinticPhase(double t, double tf)
{
  const double tau = std::min(1., std::max(0., t / tf));
  return 2. * M_PI * tau * tau * tau * (10. - 15. * tau + 6. * tau * tau);
}

vpHomogeneousMatrix Scene::bMcd(double t) const
{
  if (!tracking)
    return bMcd0;
  double p0[6];
  toPaperPose(bMcd0, p0);
  const double p = quinticPhase(t, tf);
  const double sp = std::sin(p);
  // (30)-(31): the position on a circle in the base frame, the orientation angles swinging with sin p.
  return paperPose(p0[0] + lambda * sp, p0[1] + lambda * (std::cos(p) - 1.), p0[2] + lambda * sp,
                   p0[3] + alpha_deg * sp, p0[4] + alpha_deg * sp, p0[5] + beta_deg * sp);
}

void Scene::desiredObjectTranslation(double t, vpColVector &s, vpColVector &s_dot, vpColVector &s_ddot) const
{
  auto at = [&](double ti) { return vpColVector((bMcd(ti).inverse() * bMo).getTranslationVector()); };
  s = at(t);
  if (!tracking) {
    s_dot = vpColVector(3, 0.);
    s_ddot = vpColVector(3, 0.);
    return;
  }
  // Five-point central differences of the analytic trajectory: truncation O(h^4), about 1e-10 here.
  const double h = 1e-3;
  const vpColVector m2 = at(t - 2 * h), m1 = at(t - h), p1 = at(t + h), p2 = at(t + 2 * h);
  s_dot = (m2 - 8. * m1 + 8. * p1 - p2) / (12. * h);
  s_ddot = (-1. * m2 + 16. * m1 - 30. * s + 16. * p1 - p2) / (12. * h * h);
}

std::array<vpColVector, 4> Scene::corners() const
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

Scene makeScene(const std::string &scenario)
{
  Scene s;
  s.name = scenario;
  if (scenario == "fixed-L1" || scenario == "fixed-L2" || scenario == "fixed-ibvs" || scenario == "tracking-L2") {
    // Table I; the object 2.5 m above the base, its x axis turned by 180 degrees.
    s.bMo = paperPose(0., 0., 2.5, 180., 0., 0.);
    s.bMc0 = paperPose(-0.406, 0.206, 0.700, -15., 0., -50.);
    s.bMcd0 = paperPose(0.106, 0.006, 1.000, 0., 15., 20.);
    s.marker_side = 0.2;
    s.cam = paperCamera();
    if (scenario == "tracking-L2") {
      // The camera starts on the trajectory, at rest, so the error measures tracking alone.
      s.tracking = true;
      s.bMc0 = s.bMcd0;
    }
  } else if (scenario == "real-L1" || scenario == "real-L2") {
    // Table II and the marker of section IV.
    s.bMo = paperPose(0.39, 0.10, -0.01, 0., 0., 180.);
    s.bMc0 = paperPose(0.426, -0.180, 0.189, 156., -21., 149.);
    s.bMcd0 = paperPose(0.372, 0.183, 0.340, 180., 0., 90.);
    s.marker_side = real_tag_size;
    s.cam = gen3Camera();
  } else {
    throw vpException(vpException::badValue,
                      "unknown scenario '%s' (expected fixed-L1, fixed-L2, fixed-ibvs, tracking-L2, real-L1 or "
                      "real-L2)",
                      scenario.c_str());
  }
  return s;
}
} // namespace study
