// SPDX-License-Identifier: GPL-3.0-or-later
/*
  vpMujocoArmRenderer, headless: the picture shows the arm where it is, moves when the arm moves, is the same for the
  same state, project() lands on what it projects, fitViewpoint() keeps the motion in view, and bad input throws.
*/
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/arm_render/vpMujocoArmRenderer.h>

#include "../../robot_mujoco/test/robot/gen3TestSupport.h"
#include "../../sovs/test/sovsTestSupport.h"

namespace
{
const std::string arm_file = vpArmDescription::gen3().model_file;
const unsigned int width = 320, height = 270;

// Pixels whose colour differs by more than 30 grey levels in a channel: a change of what is drawn, not of shading.
unsigned int changedPixels(const vpImage<vpRGBa> &A, const vpImage<vpRGBa> &B)
{
  unsigned int n = 0;
  for (unsigned int i = 0; i < A.getSize(); ++i) {
    const vpRGBa &a = A.bitmap[i], &b = B.bitmap[i];
    if (std::abs(a.R - b.R) > 30 || std::abs(a.G - b.G) > 30 || std::abs(a.B - b.B) > 30)
      ++n;
  }
  return n;
}

vpColVector turned(vpColVector q, unsigned int joint, double angle)
{
  q[joint] += angle;
  return q;
}
} // namespace

TEST(MujocoArmRenderer, SameStateSamePictureAndAMovedArmChangesIt)
{
  vpMujocoArmRenderer renderer(arm_file, width, height);
  ASSERT_EQ(renderer.nq(), 7u);
  const vpColVector q = gen3_test::homePosture();
  renderer.fitViewpoint({q, turned(q, 1, -0.6)}, {}, vpMath::rad(135), vpMath::rad(-20));
  renderer.addFloor(0., vpColor(150, 150, 150));

  vpImage<vpRGBa> I1, I2, I3;
  renderer.setJointPositions(q);
  renderer.render(I1);
  renderer.render(I2);
  ASSERT_EQ(I1.getWidth(), width);
  ASSERT_EQ(I1.getHeight(), height);
  EXPECT_EQ(changedPixels(I1, I2), 0u) << "the same state must give the same picture";

  renderer.setJointPositions(turned(q, 1, -0.6)); // the shoulder swings the whole arm by 34 deg
  renderer.render(I3);
  // The arm covers a few percent of the picture; swinging it moves most of those pixels.
  EXPECT_GT(changedPixels(I1, I3), width * height / 100) << "moving the arm must change the picture";
}

TEST(MujocoArmRenderer, ProjectLandsOnADecoration)
{
  vpMujocoArmRenderer renderer(arm_file, width, height);
  const vpColVector q = gen3_test::homePosture();
  renderer.setJointPositions(q);
  renderer.setViewpoint(vpTranslationVector(0., 0., 0.6), 3., vpMath::rad(90), vpMath::rad(-30));
  vpImage<vpRGBa> I;

  // A red square facing the camera (its normal along minus the view direction), away from the arm: its centre
  // must project onto red pixels.
  const vpTranslationVector b_p(-0.4, 0., 0.8);
  const vpHomogeneousMatrix bMo(b_p, vpRotationMatrix(vpRxyzVector(vpMath::rad(60), 0., 0.)));
  renderer.addSquare(bMo, 0.1, vpColor::red);
  renderer.render(I);
  vpImagePoint ip;
  ASSERT_TRUE(renderer.project(b_p, ip));
  ASSERT_GT(ip.get_u(), 0.);
  ASSERT_LT(ip.get_u(), width - 1.);
  ASSERT_GT(ip.get_v(), 0.);
  ASSERT_LT(ip.get_v(), height - 1.);
  const vpRGBa c =
      I[static_cast<unsigned int>(std::lround(ip.get_v()))][static_cast<unsigned int>(std::lround(ip.get_u()))];
  EXPECT_GT(c.R, 2 * c.G) << "(" << ip.get_u() << ", " << ip.get_v() << ") is not on the red square";
  EXPECT_GT(c.R, 2 * c.B);

  // A point behind the camera does not project.
  EXPECT_FALSE(renderer.project(vpTranslationVector(0., -10., 5.), ip));
}

TEST(MujocoArmRenderer, FitViewpointKeepsEveryBodyInView)
{
  vpMujocoArmRenderer renderer(arm_file, width, height);
  vpMujocoArmModel model(arm_file, vpArmDescription::gen3CameraSite());
  const vpColVector q0 = gen3_test::homePosture();
  const std::vector<vpColVector> motion = {q0, turned(q0, 0, 1.2), turned(turned(q0, 1, 0.8), 3, 0.5)};
  const vpTranslationVector far_point(0.8, -0.6, 1.5);
  for (double azimuth : {0., 90., 200.}) {
    renderer.fitViewpoint(motion, {far_point}, vpMath::rad(azimuth), vpMath::rad(-25));
    for (const vpColVector &q : motion) {
      Eigen::VectorXd qe(7);
      for (unsigned int i = 0; i < 7; ++i)
        qe(i) = q[i];
      // The camera, at the end of the chain, is the point that moves most.
      const vpTranslationVector b_c = model.computeCameraPose(qe).getTranslationVector();
      for (const vpTranslationVector &b_p : {b_c, far_point}) {
        vpImagePoint ip;
        ASSERT_TRUE(renderer.project(b_p, ip));
        EXPECT_GT(ip.get_u(), 0.) << "azimuth " << azimuth;
        EXPECT_LT(ip.get_u(), width - 1.) << "azimuth " << azimuth;
        EXPECT_GT(ip.get_v(), 0.) << "azimuth " << azimuth;
        EXPECT_LT(ip.get_v(), height - 1.) << "azimuth " << azimuth;
      }
    }
  }
}

TEST(MujocoArmRenderer, TwoRenderersLiveAndDieIndependently)
{
  vpImage<vpRGBa> I1, I2;
  vpMujocoArmRenderer second(arm_file, 64, 48);
  {
    vpMujocoArmRenderer first(arm_file, 64, 48);
    first.render(I1);
  }
  // The first one's end must not take the shared EGL display with it.
  second.render(I2);
  EXPECT_EQ(changedPixels(I1, I2), 0u);
}

TEST(MujocoArmRenderer, BadInputThrows)
{
  EXPECT_THROW(vpMujocoArmRenderer("no-such-file.xml", width, height), vpException);
  EXPECT_THROW(vpMujocoArmRenderer(arm_file, 8, height), vpException);
  vpMujocoArmRenderer renderer(arm_file, width, height);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&]() { renderer.setJointPositions(vpColVector(6, 0.)); },
                                                 vpException::dimensionError, {"6 joint positions, expected 7"}));
  vpColVector q = gen3_test::homePosture();
  q[3] = std::nan("");
  EXPECT_THROW(renderer.setJointPositions(q), vpException);
  EXPECT_THROW(renderer.setViewpoint(vpTranslationVector(0., 0., 0.), 0., 0., 0.), vpException);
  EXPECT_THROW(renderer.fitViewpoint({}, {}, 0., 0.), vpException);
  EXPECT_THROW(renderer.addFrame(vpHomogeneousMatrix(), -0.1), vpException);
  EXPECT_THROW(renderer.addLine(vpTranslationVector(0., 0., 0.), vpTranslationVector(0., 0., 1.), vpColor::red, 0.),
               vpException);
  EXPECT_THROW(renderer.addFloor(std::nan(""), vpColor::gray), vpException);
}
