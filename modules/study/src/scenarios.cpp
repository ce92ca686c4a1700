// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/scenarios.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include <visp3/core/vpMath.h>

#include <visp3/core/vpException.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <visp3/study/study.h>

namespace sovs::study
{
vpHomogeneousMatrix renderedTagInMarker()
{
  return vpHomogeneousMatrix(0., 0., 0., M_PI, 0., 0.);
}

vpHomogeneousMatrix Scene::bMcd(double t) const
{
  if (!tracking)
    return bMcd0;
  return vpPaperScene::trackingPose(bMcd0, t, tf, lambda, alpha_deg, beta_deg);
}

void Scene::desiredCameraMotion(double t, vpColVector &v_star, vpColVector &a_star) const
{
  if (!tracking) {
    v_star = vpColVector(6, 0.);
    a_star = vpColVector(6, 0.);
    return;
  }
  vpPaperScene::trackingMotion(bMcd0, t, v_star, a_star, tf, lambda, alpha_deg, beta_deg);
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

vpHomogeneousMatrix largeRotationStart(double angle_deg)
{
  const vpHomogeneousMatrix bMcd = vpPaperScene::tableI_bMcd();
  vpHomogeneousMatrix cdMc(0., 0., 0., 0., 0., vpMath::rad(angle_deg));
  const vpTranslationVector cdtc = (bMcd.inverse() * vpPaperScene::tableI_bMc0()).getTranslationVector();
  for (unsigned int i = 0; i < 3; ++i)
    cdMc[i][3] = cdtc[i];
  return bMcd * cdMc;
}

Scene makeScene(const std::string &scenario)
{
  Scene s;
  s.name = scenario;
  const bool tracking = scenario == "tracking-L2" || scenario == "tracking-L1";
  if (scenario == "fixed-L1" || scenario == "fixed-L2" || scenario == "fixed-ibvs" || tracking) {
    s.bMo = vpPaperScene::tableI_bMo();
    s.bMc0 = vpPaperScene::tableI_bMc0();
    s.bMcd0 = vpPaperScene::tableI_bMcd();
    s.marker_side = 0.2;
    s.cam = vpPaperScene::simulationCamera();
    if (tracking) {
      // The camera starts on the trajectory, at rest, so the error measures tracking alone.
      s.tracking = true;
      s.bMc0 = s.bMcd0;
    }
  } else if (scenario == "real-L1" || scenario == "real-L2") {
    s.bMo = vpPaperScene::tableII_bMo();
    s.bMc0 = vpPaperScene::tableII_bMc0();
    s.bMcd0 = vpPaperScene::tableII_bMcd();
    s.marker_side = real_tag_size;
    s.cam = vpSimulatedTagCamera::getGen3ColorCamera720p();
  } else if (scenario.rfind(large_rotation_prefix, 0) == 0) {
    const std::string angle_text = scenario.substr(std::strlen(large_rotation_prefix));
    char *end = nullptr;
    const double angle = std::strtod(angle_text.c_str(), &end);
    if (angle_text.empty() || *end != '\0' || !(angle > 0. && angle < 180.))
      throw vpException(vpException::badValue,
                        "scenario '%s': the initial rotation must be a number of degrees in (0, 180), got '%s'",
                        scenario.c_str(), angle_text.c_str());
    s.bMo = vpPaperScene::tableI_bMo();
    s.bMcd0 = vpPaperScene::tableI_bMcd();
    s.bMc0 = largeRotationStart(angle);
    s.marker_side = 0.2;
    s.cam = vpPaperScene::simulationCamera();
  } else {
    throw vpException(vpException::badValue,
                      "unknown scenario '%s' (expected fixed-L1, fixed-L2, fixed-ibvs, tracking-L2, tracking-L1, "
                      "real-L1, real-L2 or large-rotation-A with A in (0, 180) deg)",
                      scenario.c_str());
  }
  return s;
}
} // namespace sovs::study
