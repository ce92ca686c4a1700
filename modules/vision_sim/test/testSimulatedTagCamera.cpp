// SPDX-License-Identifier: GPL-3.0-or-later
// The rendered tag must land where the pinhole model projects it, and the camera must reject bad inputs.
#include <visp3/vision_sim/vpSimulatedTagCamera.h>
#include <visp3/tag_pose/vpTagPoseEstimator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/detection/vpDetectorAprilTag.h>
#include <visp3/robot/vpImageSimulator.h>

#include "tagViewSupport.h"

namespace
{
// Largest distance from a detected corner to the projected corner it is closest to (order independent).
double maxCornerError(const std::vector<vpImagePoint> &detected, const std::vector<vpImagePoint> &projected)
{
  double worst = 0.0;
  for (const vpImagePoint &d : detected) {
    double best = std::numeric_limits<double>::max();
    for (const vpImagePoint &p : projected) {
      best = std::min(best, vpImagePoint::distance(d, p));
    }
    worst = std::max(worst, best);
  }
  return worst;
}
} // namespace

TEST(vpSimulatedTagCamera, RenderedCornersMatchProjection)
{
  vpSimulatedTagCamera camera;
  vpTagPoseEstimator estimator(camera.getTagSize(), camera.getTagId(), camera.getCameraParameters());
  vpImage<unsigned char> I;
  double worst = 0.0;
  for (double z : {0.2, 0.35, 0.5, 0.8}) {
    for (double rx : {0.0, 25.0}) {
      for (double rz : {0.0, 30.0}) {
        const vpHomogeneousMatrix cMo = viewFromImageCentre(camera, z, rx, -0.6 * rx, rz);
        camera.acquire(I, cMo);
        estimator.reset(); // independent views: the jump guard is tested elsewhere
        ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED) << "z " << z << " rx " << rx << " rz " << rz;
        const double err = maxCornerError(estimator.getCorners(), camera.projectTagCorners(cMo));
        std::cout << "z " << z << " rx " << rx << " rz " << rz << " corner error " << err << " px" << std::endl;
        worst = std::max(worst, err);
      }
    }
  }
  // Without the (N-1)/N correction the 80-pixel texture renders 1.25 % too large: 3 px at the corners at 0.2 m.
  EXPECT_LE(worst, 0.5);
}

// The camera renders only the pixels the tag can cover, with one division per pixel where vpImageSimulator has three:
// its image must be vpImageSimulator's over near, far, oblique, rolled and partly out-of-view poses, but for the
// rounding of the texture coordinates, which can move a bilinear weight by one 2^-16 step and a grey level by one.
TEST(vpSimulatedTagCamera, RenderingIsVpImageSimulators)
{
  vpSimulatedTagCamera camera;
  const vpImage<unsigned char> &texture = camera.getTexture().getImage();
  const double N = static_cast<double>(texture.getWidth());
  const double a = 0.5 * camera.getTagSize() * camera.getTexture().getExtentRatio() * (N - 1.0) / N;
  std::vector<vpPoint> X(4);
  X[0].setWorldCoordinates(-a, -a, 0.0);
  X[1].setWorldCoordinates(a, -a, 0.0);
  X[2].setWorldCoordinates(a, a, 0.0);
  X[3].setWorldCoordinates(-a, a, 0.0);
  vpImageSimulator reference(vpImageSimulator::GRAY_SCALED);
  reference.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  reference.init(texture, X);

  vpImage<unsigned char> I, Iref(camera.getHeight(), camera.getWidth());
  unsigned int views = 0;
  unsigned long differ = 0, covered = 0;
  int worst = 0;
  for (double z : {0.12, 0.2, 0.35, 0.8, 1.5}) {
    for (double rx : {0.0, 25.0, 70.0}) {
      for (double rz : {0.0, 30.0, 135.0}) {
        for (double shift : {0.0, 0.6}) { // 0.6: the tag across the image's right and bottom edges
          vpHomogeneousMatrix cMo = viewFromImageCentre(camera, z, rx, -0.6 * rx, rz);
          cMo[0][3] += shift * 0.5 * z;
          cMo[1][3] += shift * 0.45 * z;
          camera.acquire(I, cMo);
          Iref = 128;
          reference.setCameraPosition(cMo);
          reference.getImage(Iref, camera.getCameraParameters());
          for (unsigned int k = 0; k < I.getSize(); ++k) {
            const int d = std::abs(static_cast<int>(I.bitmap[k]) - static_cast<int>(Iref.bitmap[k]));
            worst = std::max(worst, d);
            differ += d != 0 ? 1 : 0;
          }
          ASSERT_LE(worst, 1) << "z " << z << " rx " << rx << " rz " << rz << " shift " << shift;
          for (unsigned int k = 0; k < Iref.getSize(); ++k) {
            covered += Iref.bitmap[k] != 128 ? 1 : 0;
          }
          views += I.getMinValue() != I.getMaxValue() ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GE(views, 70u); // the tag is in the picture in 75 of the 90 views
  std::cout << differ << " of " << covered << " pixels of the tag differ, by at most " << worst << std::endl;
  EXPECT_LE(differ, covered / 10000); // measured: none of the 7.9 million
}

TEST(vpSimulatedTagCamera, TagOutOfViewRendersBackgroundOnly)
{
  vpSimulatedTagCamera camera;
  vpImage<unsigned char> I;
  const vpHomogeneousMatrix behind(0.0, 0.0, -0.4, 0.0, 0.0, 0.0);
  const vpHomogeneousMatrix aside(1.0, 0.0, 0.4, 0.0, 0.0, 0.0);
  const vpHomogeneousMatrix backFacing(0.0, 0.0, 0.4, M_PI, 0.0, 0.0);
  for (const vpHomogeneousMatrix &cMo : {behind, aside, backFacing}) {
    EXPECT_FALSE(camera.isTagInView(cMo));
    camera.acquire(I, cMo);
    EXPECT_EQ(I.getWidth(), 1280u);
    EXPECT_EQ(I.getHeight(), 720u);
    EXPECT_EQ(I.getMinValue(), I.getMaxValue()) << cMo;
  }
  EXPECT_TRUE(camera.isTagInView(vpHomogeneousMatrix(0.0, 0.0, 0.4, 0.0, 0.0, 0.0)));
}

TEST(vpSimulatedTagCamera, NoiseIsSeeded)
{
  vpSimulatedTagCamera a, b;
  a.setNoise(4.0, 7);
  b.setNoise(4.0, 7);
  a.setBlur(0.8);
  b.setBlur(0.8);
  vpImage<unsigned char> Ia, Ib;
  const vpHomogeneousMatrix cMo(0.0, 0.05, 0.4, 0.1, 0.0, 0.0);
  a.acquire(Ia, cMo);
  b.acquire(Ib, cMo);
  EXPECT_TRUE(Ia == Ib);
  b.setNoise(4.0, 8);
  b.acquire(Ib, cMo);
  EXPECT_FALSE(Ia == Ib);
}

TEST(vpSimulatedTagCamera, BadInputsThrowWithTheValue)
{
  const vpCameraParameters cam = vpSimulatedTagCamera::getGen3ColorCamera720p();
  auto expectMessage = [](const std::function<void()> &f, const std::string &value) {
    try {
      f();
      FAIL() << "no exception, expected one naming " << value;
    } catch (const vpException &e) {
      EXPECT_EQ(e.getCode(), vpException::badValue);
      EXPECT_NE(std::string(e.getMessage()).find(value), std::string::npos) << e.getMessage();
    }
  };
  expectMessage([&] { vpSimulatedTagCamera(cam, 1280, 720, 0.0); }, "0 m");
  expectMessage([&] { vpSimulatedTagCamera(cam, 1280, 720, -0.05); }, "-0.05");
  expectMessage([&] { vpSimulatedTagCamera(cam, 1280, 720, std::numeric_limits<double>::quiet_NaN()); }, "nan");
  expectMessage([&] { vpSimulatedTagCamera(cam, 0, 720, 0.06); }, "0x720");
  expectMessage([&] { vpSimulatedTagCamera(cam, 1280, 100000, 0.06); }, "1280x100000");

  vpSimulatedTagCamera camera;
  vpImage<unsigned char> I;
  vpHomogeneousMatrix cMo(0.0, 0.0, 0.4, 0.0, 0.0, 0.0);
  cMo[1][3] = std::numeric_limits<double>::quiet_NaN();
  expectMessage([&] { camera.acquire(I, cMo); }, "cMo[1][3] = nan");
  vpHomogeneousMatrix sheared(0.0, 0.0, 0.4, 0.0, 0.0, 0.0);
  sheared[0][1] = 0.3;
  expectMessage([&] { camera.acquire(I, sheared); }, "not a rigid");
  expectMessage([&] { camera.setNoise(-1.0, 1); }, "-1");
  expectMessage([&] { camera.setBlur(50.0); }, "50");
}
