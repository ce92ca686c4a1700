// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/scenarios.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include <visp3/core/vpException.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <visp3/study/study.h>

namespace sovs::study
{
vpHomogeneousMatrix renderedTagInMarker()
{
  return vpHomogeneousMatrix(0., 0., 0., M_PI, 0., 0.);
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
  const bool tracking = scenario == "tracking-L2" || scenario == "tracking-L1";
  if (scenario == "fixed-L1" || scenario == "fixed-L2" || scenario == "fixed-ibvs" || tracking) {
    s = vpPaperScene::tableI(tracking);
  } else if (scenario == "real-L1" || scenario == "real-L2") {
    s = vpPaperScene::tableII(vpSimulatedTagCamera::getGen3ColorCamera720p(), real_tag_size);
  } else if (scenario.rfind(large_rotation_prefix, 0) == 0) {
    const std::string angle_text = scenario.substr(std::strlen(large_rotation_prefix));
    char *end = nullptr;
    const double angle = std::strtod(angle_text.c_str(), &end);
    if (angle_text.empty() || *end != '\0' || !(angle > 0. && angle < 180.))
      throw vpException(vpException::badValue,
                        "scenario '%s': the initial rotation must be a number of degrees in (0, 180), got '%s'",
                        scenario.c_str(), angle_text.c_str());
    s = vpPaperScene::tableI();
    s.bMc0 = largeRotationStart(angle);
  } else {
    throw vpException(vpException::badValue,
                      "unknown scenario '%s' (expected fixed-L1, fixed-L2, fixed-ibvs, tracking-L2, tracking-L1, "
                      "real-L1, real-L2 or large-rotation-A with A in (0, 180) deg)",
                      scenario.c_str());
  }
  s.name = scenario;
  return s;
}

vpHomogeneousMatrix scenePlacement(const std::vector<double> &p)
{
  if (p.size() != 3 && p.size() != 6)
    throw vpException(vpException::dimensionError,
                      "scenePlacement: the scene placement has %u values, not x y z (m) or x y z (m) rx ry rz (deg)",
                      static_cast<unsigned int>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p[i]))
      throw vpException(vpException::badValue, "scenePlacement: value %u of the scene placement is %g",
                        static_cast<unsigned int>(i + 1), p[i]);
  if (p.size() == 3)
    return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]), vpRotationMatrix());
  return vpPaperScene::pose(p[0], p[1], p[2], p[3], p[4], p[5]);
}

Scene placedScene(const std::string &scenario, const Options &opt)
{
  Scene s = makeScene(scenario);
  const bool section_iii = scenario.rfind("real-", 0) != 0;
  const std::vector<double> &p =
      section_iii && !opt.scene_placement_section_iii.empty() ? opt.scene_placement_section_iii : opt.scene_placement;
  const vpHomogeneousMatrix M = scenePlacement(p);
  if (std::all_of(p.begin(), p.end(), [](double v) { return v == 0.; }))
    return s;
  return s.placed(M);
}
} // namespace sovs::study
