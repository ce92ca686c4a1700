// SPDX-License-Identifier: GPL-3.0-or-later
// A lost tag or a jumping pose must never replace the last good pose handed to the controller.
#include <visp3/tag_pose/vpTagPoseEstimator.h>

#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>

namespace
{
const double period = 0.05; // s, the paper's 20 Hz vision rate

// Tag seen from 0.35 m, tilted by rx about x: near the Table II desired view.
vpHomogeneousMatrix view(double rx, double tx = 0.0)
{
  return vpHomogeneousMatrix(tx, 0.05, 0.35, vpMath::rad(rx), vpMath::rad(5.0), 0.0);
}

double rotationBetween(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  return vpThetaUVector((a.inverse() * b).getRotationMatrix()).getTheta();
}

void expectSame(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  for (unsigned int i = 0; i < 4; ++i) {
    for (unsigned int j = 0; j < 4; ++j) {
      EXPECT_DOUBLE_EQ(a[i][j], b[i][j]) << "element " << i << "," << j;
    }
  }
}

// f() must throw a vpException of the given code whose message contains value.
void expectMessage(const std::function<void()> &f, int code, const std::string &value)
{
  try {
    f();
    FAIL() << "no exception, expected one naming " << value;
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), code);
    EXPECT_NE(std::string(e.getMessage()).find(value), std::string::npos) << e.getMessage();
  }
}
} // namespace

// The rendered Gen3 wrist camera and an estimator of its tag, with the image they share.
class vpTagPoseEstimatorGuard : public ::testing::Test
{
protected:
  vpSimulatedTagCamera camera;
  vpTagPoseEstimator estimator{camera.getTagSize(), camera.getTagId(), camera.getCameraParameters()};
  vpImage<unsigned char> I;
};

TEST_F(vpTagPoseEstimatorGuard, LostTagKeepsLastPose)
{
  camera.acquire(I, view(10.0));
  ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  const vpHomogeneousMatrix good = estimator.get_cMo();

  const vpHomogeneousMatrix outOfView(1.5, 0.0, 0.35, 0.0, 0.0, 0.0);
  ASSERT_FALSE(camera.isTagInView(outOfView));
  camera.acquire(I, outOfView);
  EXPECT_NO_THROW(EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_LOST));
  EXPECT_EQ(estimator.getStatus(), vpTagPoseEstimator::TAG_LOST);
  EXPECT_TRUE(estimator.hasPose());
  expectSame(estimator.get_cMo(), good);

  // Another tag36h11 id in view is not ours.
  vpSimulatedTagCamera other(camera.getCameraParameters(), 1280, 720, camera.getTagSize(), 7);
  other.acquire(I, view(10.0));
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_LOST);
  expectSame(estimator.get_cMo(), good);

  vpTagPoseEstimator fresh(camera.getTagSize(), camera.getTagId(), camera.getCameraParameters());
  camera.acquire(I, outOfView);
  EXPECT_EQ(fresh.track(I), vpTagPoseEstimator::TAG_LOST);
  EXPECT_FALSE(fresh.hasPose());
}

TEST_F(vpTagPoseEstimatorGuard, SmoothMotionAcceptedFlipRejected)
{
  // 1 s at 20 Hz, the tilt going from 30 to 20 deg (0.5 deg per frame) and a 2 cm slide.
  double rx = 30.0;
  for (int k = 0; k < 20; ++k) {
    rx = 30.0 - 0.5 * k;
    camera.acquire(I, view(rx, 0.001 * k));
    ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED) << "frame " << k << " t " << k * period;
  }
  const vpHomogeneousMatrix good = estimator.get_cMo();

  // The planar ambiguity mirrors the tilt: a 2 x 20 deg jump in one frame.
  camera.acquire(I, view(-rx, 0.02));
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_REJECTED_JUMP);
  expectSame(estimator.get_cMo(), good);
  EXPECT_GT(rotationBetween(good, estimator.getMeasured_cMo()), vpMath::rad(30.0));
  EXPECT_EQ(estimator.getNbConsecutiveRejections(), 1u);

  // A translation jump is refused as well.
  camera.acquire(I, view(rx, 0.12));
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_REJECTED_JUMP);
  expectSame(estimator.get_cMo(), good);

  camera.acquire(I, view(rx - 0.5, 0.02));
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  EXPECT_EQ(estimator.getNbConsecutiveRejections(), 0u);
  EXPECT_LT(rotationBetween(good, estimator.get_cMo()), vpMath::rad(1.0));
}

TEST_F(vpTagPoseEstimatorGuard, ThresholdsAreParameters)
{
  camera.acquire(I, view(20.0));
  ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);

  // 6 deg in one frame: accepted by the default 10 deg, refused by 3 deg.
  camera.acquire(I, view(14.0));
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  estimator.setJumpThresholds(vpMath::rad(3.0), 0.05);
  camera.acquire(I, view(8.0));
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_REJECTED_JUMP);
}

TEST_F(vpTagPoseEstimatorGuard, LostFramesWidenTheTest)
{
  camera.acquire(I, view(30.0));
  ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  // Out of sight for 3 frames while the camera turns 25 deg: the allowance is 4 x 10 deg.
  const vpHomogeneousMatrix outOfView(1.5, 0.0, 0.35, 0.0, 0.0, 0.0);
  camera.acquire(I, outOfView);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_LOST);
  }
  camera.acquire(I, view(5.0));
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
}

TEST_F(vpTagPoseEstimatorGuard, RelocksAfterConsecutiveRejections)
{
  estimator.setMaxConsecutiveRejections(3);
  camera.acquire(I, view(25.0));
  ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  camera.acquire(I, view(-25.0));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_REJECTED_JUMP) << "frame " << k;
  }
  EXPECT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  EXPECT_LT(rotationBetween(estimator.get_cMo(), view(-25.0)), vpMath::rad(0.5));
}

TEST_F(vpTagPoseEstimatorGuard, NoisyBlurredImageStaysAccurate)
{
  camera.setBlur(0.8);
  camera.setNoise(3.0, 42);
  for (double rx : {0.0, 15.0, 30.0}) {
    const vpHomogeneousMatrix cMo = view(rx);
    camera.acquire(I, cMo);
    estimator.reset();
    ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
    EXPECT_LE((estimator.get_cMo().getTranslationVector() - cMo.getTranslationVector()).frobeniusNorm(), 0.003);
    EXPECT_LE(rotationBetween(estimator.get_cMo(), cMo), vpMath::rad(0.5)) << "rx " << rx;
  }
}

TEST_F(vpTagPoseEstimatorGuard, BadInputsThrowWithTheValue)
{
  const vpCameraParameters cam = vpSimulatedTagCamera::getGen3ColorCamera720p();
  expectMessage([&] { vpTagPoseEstimator(0.0, 0, cam); }, vpException::badValue, "0 m");
  expectMessage([&] { vpTagPoseEstimator(-0.1, 0, cam); }, vpException::badValue, "-0.1");
  expectMessage([&] { vpTagPoseEstimator(std::numeric_limits<double>::quiet_NaN(), 0, cam); }, vpException::badValue,
                "nan");
  expectMessage([&] { vpTagPoseEstimator(0.06, -2, cam); }, vpException::badValue, "-2");

  expectMessage([&] { estimator.track(vpImage<unsigned char>()); }, vpException::dimensionError, "0x0");
  expectMessage([&] { estimator.setJumpThresholds(0.0, 0.05); }, vpException::badValue, "0 rad");
  expectMessage([&] { estimator.setJumpThresholds(0.1, std::numeric_limits<double>::quiet_NaN()); },
                vpException::badValue, "nan m");
  expectMessage([&] { estimator.setQuadDecimate(0.5f); }, vpException::badValue, "0.5");
  expectMessage([&] { estimator.setNbThreads(0); }, vpException::badValue, "0 threads");
}

// apriltag reads past its buffers on an image without one 4x4 tile after decimation (a SEGV on 1x1 and 3x3 images),
// asserts on a NaN focal length and mirrors the pose for a negative one: all are refused before detection.
TEST_F(vpTagPoseEstimatorGuard, ImageSizeAndIntrinsicsCheckedBeforeDetection)
{
  const vpCameraParameters cam = vpSimulatedTagCamera::getGen3ColorCamera720p();
  EXPECT_EQ(estimator.getMinImageSide(), 8u);
  for (const unsigned int side : {1u, 3u, 7u}) {
    const std::string size = std::to_string(side) + "x" + std::to_string(side);
    expectMessage([&] { estimator.track(vpImage<unsigned char>(side, side, 0)); }, vpException::dimensionError, size);
  }
  expectMessage([&] { estimator.track(vpImage<unsigned char>(720, 7, 0)); }, vpException::dimensionError, "7x720");
  vpImage<unsigned char> smallest(8, 8, 255);
  EXPECT_EQ(estimator.track(smallest), vpTagPoseEstimator::TAG_LOST);
  estimator.setQuadDecimate(3.0f);
  expectMessage([&] { estimator.track(vpImage<unsigned char>(11, 11, 0)); }, vpException::dimensionError, "12x12");
  expectMessage([&] { estimator.setQuadDecimate(17.0f); }, vpException::badValue, "17");
  expectMessage([&] { estimator.setPoseEstimationMethod(static_cast<vpDetectorAprilTag::vpPoseEstimationMethod>(6)); },
                vpException::badValue, "6");

  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(nan, 1298., 620., 238.)); }, vpException::badValue,
                "px = nan");
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(-1297., 1298., 620., 238.)); },
                vpException::badValue, "px = -1297");
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(1297., -5., 620., 238.)); }, vpException::badValue,
                "py = -5");
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(1297., 1298., inf, 238.)); },
                vpException::badValue, "(inf, 238)");
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(1297., 1298., 620., 238., 0.1, -0.1)); },
                vpException::badValue, "distortion");
  // Any id of the family, not only those vpAprilTagTexture can draw: a real camera sees printed tags.
  EXPECT_NO_THROW(vpTagPoseEstimator(0.06, 586, cam));
  expectMessage([&] { vpTagPoseEstimator(0.06, 587, cam); }, vpException::badValue, "587");
  // Found by fuzzing: a focal length below one pixel put the tag behind the camera, a 1e-300 m tag made the pose's SVD
  // abort.
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(0.5, 76.8, 31.5, 31.5)); }, vpException::badValue,
                "px = 0.5");
  expectMessage([&] { vpTagPoseEstimator(1e-300, 0, cam); }, vpException::badValue, "1e-300 m");
  // Also found by fuzzing: apriltag's orthogonal iteration aborts on a focal length of 1e6 px or a principal point
  // 5e5 px away, and pixels 1e5 times higher than wide put the tag behind the camera.
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(1e6, 1e6, 620., 238.)); }, vpException::badValue,
                "px = 1e+06");
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(1297., 1298., 5e5, 238.)); },
                vpException::badValue, "(500000, 238)");
  expectMessage([&] { vpTagPoseEstimator(0.06, 0, vpCameraParameters(1., 1e5, 620., 238.)); }, vpException::badValue,
                "factor of 4");
}

TEST_F(vpTagPoseEstimatorGuard, NewIntrinsicsOrTagSizeAreCheckedAndForgetThePose)
{
  camera.acquire(I, view(10.0));
  ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  EXPECT_THROW(estimator.setCameraParameters(vpCameraParameters(-1297., 1298., 620., 238.)), vpException);
  EXPECT_THROW(estimator.setTagSize(std::numeric_limits<double>::infinity()), vpException);
  EXPECT_TRUE(estimator.hasPose());

  // Twice the tag size, twice the distance: a jump the guard would refuse, accepted as a first pose.
  estimator.setTagSize(2. * camera.getTagSize());
  EXPECT_FALSE(estimator.hasPose());
  ASSERT_EQ(estimator.track(I), vpTagPoseEstimator::TAG_DETECTED);
  EXPECT_NEAR(estimator.get_cMo()[2][3], 2. * view(10.0)[2][3], 0.002);
  estimator.setCameraParameters(camera.getCameraParameters());
  EXPECT_FALSE(estimator.hasPose());
}
