// SPDX-License-Identifier: GPL-3.0-or-later
// Pose measured from the rendered image against the true pose, over the working range of the wrist camera.
#include <visp3/tag_pose/vpTagPoseEstimator.h>

#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>

#include "../../vision_sim/test/tagViewSupport.h"

namespace
{
struct Errors {
  double tMax = 0.0, tSum = 0.0, rMax = 0.0, rSum = 0.0; // m, rad
  unsigned int n = 0, lost = 0;
  void add(double t, double r)
  {
    tMax = std::max(tMax, t);
    rMax = std::max(rMax, r);
    tSum += t;
    rSum += r;
    ++n;
  }
};
const double distances[] = {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
const double tilts[][2] = {{0, 0}, {40, 0}, {0, 40}, {-40, 0}, {20, 20}, {-30, 15}, {25, -35}};
const double spins[] = {0.0, 45.0, 170.0};

// Runs the sweep, one fresh estimator state per view so the jump guard plays no part, and fills one entry per
// distance.
std::vector<Errors> sweep(vpSimulatedTagCamera &camera, vpTagPoseEstimator &estimator)
{
  std::vector<Errors> perDistance;
  vpImage<unsigned char> I;
  for (double z : distances) {
    Errors e;
    for (const auto &tilt : tilts) {
      for (double rz : spins) {
        const vpHomogeneousMatrix cMo = viewFromImageCentre(camera, z, tilt[0], tilt[1], rz);
        camera.acquire(I, cMo);
        estimator.reset();
        if (estimator.track(I) != vpTagPoseEstimator::TAG_DETECTED) {
          ++e.lost;
          continue;
        }
        const vpHomogeneousMatrix cMo_est = estimator.get_cMo();
        const double t = (cMo_est.getTranslationVector() - cMo.getTranslationVector()).frobeniusNorm();
        const double r = vpThetaUVector((cMo.inverse() * cMo_est).getRotationMatrix()).getTheta();
        e.add(t, r);
      }
    }
    perDistance.push_back(e);
  }
  return perDistance;
}

Errors total(const std::vector<Errors> &perDistance)
{
  Errors all;
  for (const Errors &e : perDistance) {
    all.tMax = std::max(all.tMax, e.tMax);
    all.rMax = std::max(all.rMax, e.rMax);
    all.tSum += e.tSum;
    all.rSum += e.rSum;
    all.n += e.n;
    all.lost += e.lost;
  }
  return all;
}
} // namespace

TEST(vpTagPoseEstimator, AccuracyOverDistanceAndTilt)
{
  vpSimulatedTagCamera camera;
  vpTagPoseEstimator estimator(camera.getTagSize(), camera.getTagId(), camera.getCameraParameters());
  const std::vector<Errors> perDistance = sweep(camera, estimator);

  std::printf("tag %.3f m | z [m] | t max [mm] | t mean [mm] | rot max [deg] | rot mean [deg] | lost\n",
              camera.getTagSize());
  for (size_t k = 0; k < perDistance.size(); ++k) {
    const Errors &e = perDistance[k];
    std::printf("          | %5.2f | %10.3f | %11.3f | %13.3f | %14.3f | %u/%u\n", distances[k], 1e3 * e.tMax,
                1e3 * e.tSum / std::max(1u, e.n), vpMath::deg(e.rMax), vpMath::deg(e.rSum / std::max(1u, e.n)), e.lost,
                e.n + e.lost);
  }
  for (size_t k = 0; k < perDistance.size(); ++k) {
    EXPECT_EQ(perDistance[k].lost, 0u) << "z " << distances[k];
    EXPECT_LE(perDistance[k].tMax, 0.003) << "z " << distances[k];
    EXPECT_LE(perDistance[k].rMax, vpMath::rad(0.5)) << "z " << distances[k];
  }
}

// Prints the comparison quoted in vpTagPoseEstimator's documentation and checks that the default configuration is
// the most accurate of those measured.
TEST(vpTagPoseEstimator, CompareMethods)
{
  struct Config {
    std::string name;
    vpDetectorAprilTag::vpPoseEstimationMethod method;
    bool halfPixel;
    bool edges;
  };
  const Config configs[] = {
      {"HOMOGRAPHY", vpDetectorAprilTag::HOMOGRAPHY, false, false},
      {"HOMOGRAPHY_VIRTUAL_VS", vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS, false, false},
      {"HOMOGRAPHY_ORTHOGONAL_ITERATION", vpDetectorAprilTag::HOMOGRAPHY_ORTHOGONAL_ITERATION, false, false},
      {"BEST_RESIDUAL_VIRTUAL_VS", vpDetectorAprilTag::BEST_RESIDUAL_VIRTUAL_VS, false, false},
      {"H_VIRTUAL_VS + half-pixel", vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS, true, false},
      {"H_VIRTUAL_VS + half-pixel + edges", vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS, true, true},
  };
  vpSimulatedTagCamera camera;
  std::vector<Errors> results;
  for (const Config &c : configs) {
    vpTagPoseEstimator estimator(camera.getTagSize(), camera.getTagId(), camera.getCameraParameters());
    estimator.setPoseEstimationMethod(c.method);
    estimator.setHalfPixelCorrection(c.halfPixel);
    estimator.setEdgeRefinement(c.edges);
    results.push_back(total(sweep(camera, estimator)));
    const Errors &e = results.back();
    std::printf("| %-34s | %10.3f | %11.3f | %13.3f | %14.3f | lost %u\n", c.name.c_str(), 1e3 * e.tMax,
                1e3 * e.tSum / std::max(1u, e.n), vpMath::deg(e.rMax), vpMath::deg(e.rSum / std::max(1u, e.n)), e.lost);
  }
  const Errors &chosen = results.back();
  for (const Errors &e : results) {
    EXPECT_LE(chosen.tMax, e.tMax + 1e-4);
    EXPECT_LE(chosen.rMax, e.rMax + vpMath::rad(0.02));
  }
}
