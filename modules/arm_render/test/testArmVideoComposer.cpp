// SPDX-License-Identifier: GPL-3.0-or-later
/*
  vpArmVideoComposer on a track made by hand: the current object points and the plots' current values are drawn
  where the closed forms put them, the camera's view comes from the function given, the frames follow the track, and
  each bad track or call is refused with its code, leaving the composer as it was.
*/
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <visp3/arm_render/vpArmVideoComposer.h>
#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>

#include "../../robot_mujoco/test/robot/gen3TestSupport.h"
#include "../../sovs/test/sovsTestSupport.h"

namespace
{
using sovs_test::throwsWith;

const double not_finite = std::numeric_limits<double>::quiet_NaN();

const vpRGBa current_point(60, 220, 90, 255), position_plot(255, 160, 40, 255), torque_plot(220, 120, 255, 255);

vpArmVideoScene scene(bool rendered_tag)
{
  vpArmVideoScene s;
  s.title = "a run";
  s.description = "made by hand";
  s.bMo = vpHomogeneousMatrix(0.6, 0., 0., 0., 0., 0.);
  const double h = 0.1;
  const double corners[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  for (size_t i = 0; i < 4; ++i) {
    s.o_P[i] = vpColVector(4, 1.);
    s.o_P[i][0] = corners[i][0];
    s.o_P[i][1] = corners[i][1];
    s.o_P[i][2] = 0.;
  }
  s.cam = vpCameraParameters(800., 800., 639.5, 359.5);
  s.rendered_tag = rendered_tag;
  s.view_azimuth = vpMath::rad(300.);
  return s;
}

// Rows at 0, 0.1, ..., 1 s, a frame every other row; the position error falls from 0.1 m to 0, the torque norm rises
// from 0 to 5 N m; the points move by 10 px a frame.
vpArmVideoTrack track(unsigned int nq)
{
  vpArmVideoTrack t;
  for (unsigned int i = 0; i <= 10; ++i) {
    t.time.push_back(0.1 * i);
    t.position_error.push_back(0.1 - 0.01 * i);
    t.rotation_error.push_back(2.);
    t.torque_norm.push_back(0.5 * i);
  }
  const vpColVector q = gen3_test::homePosture();
  EXPECT_EQ(q.size(), nq);
  for (unsigned int k = 0; k <= 5; ++k) {
    t.frame_rows.push_back(2 * k);
    t.q.push_back(q);
    t.bMc.push_back(vpHomogeneousMatrix(0.5, 0., 0.5 - 0.02 * k, M_PI, 0., 0.));
    t.bMcd.push_back(vpHomogeneousMatrix(0.6, 0., 0.4, M_PI, 0., 0.));
    std::array<vpImagePoint, 4> points;
    for (int i = 0; i < 4; ++i)
      points[static_cast<size_t>(i)].set_uv(400. + 200. * (i % 2) + 10. * k, 200. + 200. * (i / 2) + 10. * k);
    t.points.push_back(points);
  }
  return t;
}

unsigned int pixel(double x)
{
  return static_cast<unsigned int>(std::lround(x));
}

// Full-size pixel coordinates in the frame's camera view (640x360 at (640, 90)).
unsigned int viewU(double u)
{
  return pixel(640. + 0.5 * (u + 0.5) - 0.5);
}
unsigned int viewV(double v)
{
  return pixel(90. + 0.5 * (v + 0.5) - 0.5);
}

// vpRGBa's own operator== is not const in ViSP 3.5.
::testing::AssertionResult colour(const vpRGBa &a, const vpRGBa &b)
{
  if (a.R == b.R && a.G == b.G && a.B == b.B && a.A == b.A)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << int(a.R) << ", " << int(a.G) << ", " << int(a.B) << ") instead of ("
                                       << int(b.R) << ", " << int(b.G) << ", " << int(b.B) << ")";
}

bool same(const vpImage<vpRGBa> &A, const vpImage<vpRGBa> &B)
{
  return A.getWidth() == B.getWidth() && A.getHeight() == B.getHeight() &&
         std::equal(A.bitmap, A.bitmap + A.getSize(), B.bitmap,
                    [](const vpRGBa &a, const vpRGBa &b) { return colour(a, b); });
}

class ArmVideoComposer : public ::testing::Test
{
protected:
  vpArmVideoComposer composer{gen3_test::modelFile(), scene(false)};
};
} // namespace

TEST_F(ArmVideoComposer, PointsAndPlotsWhereTheClosedFormsPutThem)
{
  const vpArmVideoTrack t = track(composer.nq());
  composer.setTrack(t);
  ASSERT_EQ(composer.frames(), 6u);
  vpImage<vpRGBa> F;
  for (unsigned int k : {0u, 3u, 5u}) {
    composer.compose(k, F);
    ASSERT_EQ(F.getWidth(), 1280u);
    ASSERT_EQ(F.getHeight(), 720u);
    for (const vpImagePoint &p : t.points[k])
      EXPECT_TRUE(colour(F[viewV(p.get_v())][viewU(p.get_u())], current_point)) << "frame " << k << " point " << p;
    // The position error in mm: 100 at most, axis to 120 (ticks of 20); plot area 58 to 1280/3 - 16 px across,
    // 576 to 694 px down, over 0 to 1 s.
    const double t_k = 0.2 * k, u = 58. + (1280. / 3. - 16. - 58.) * t_k;
    const double v_position = 694. - 118. * 1000. * t.position_error[2 * k] / 120.;
    EXPECT_TRUE(colour(F[pixel(v_position)][pixel(u)], position_plot)) << "frame " << k;
    // The torque norm: 5 at most, axis to 6 (ticks of 2), in the third plot.
    const double u_torque = 2. * 1280. / 3. + 58. + (1280. / 3. - 16. - 58.) * t_k;
    const double v_torque = 694. - 118. * t.torque_norm[2 * k] / 6.;
    EXPECT_TRUE(colour(F[pixel(v_torque)][pixel(u_torque)], torque_plot)) << "frame " << k;
  }
  // The same frame twice is the same picture; another frame is another.
  vpImage<vpRGBa> again, other;
  composer.compose(5, again);
  composer.compose(1, other);
  EXPECT_TRUE(same(F, again));
  EXPECT_FALSE(same(F, other));
}

TEST(ArmVideoComposerView, TheCameraViewComesFromTheFunctionGiven)
{
  vpArmVideoComposer composer(gen3_test::modelFile(), scene(true));
  EXPECT_EQ(composer.cameraViewParameters().get_px(), 400.);
  EXPECT_EQ(composer.cameraViewParameters().get_u0(), 319.5);
  vpHomogeneousMatrix seen;
  bool visible = true;
  unsigned int width = vpArmVideoComposer::cameraViewWidth();
  composer.setCameraView([&](const vpHomogeneousMatrix &cMo, vpImage<vpRGBa> &view) {
    seen = cMo;
    view.resize(vpArmVideoComposer::cameraViewHeight(), width, vpRGBa(10, 20, 200, 255));
    return visible;
  });
  const vpArmVideoTrack t = track(composer.nq());
  composer.setTrack(t);
  vpImage<vpRGBa> F;
  composer.compose(2, F);
  // cMo = bMc^-1 bMo of frame 2, and the view copied in where no point is drawn.
  const vpHomogeneousMatrix expected = t.bMc[2].inverse() * scene(true).bMo;
  for (unsigned int i = 0; i < 16; ++i)
    EXPECT_NEAR(seen.data[i], expected.data[i], 1e-12);
  EXPECT_TRUE(colour(F[100][650], vpRGBa(10, 20, 200, 255)));
  EXPECT_TRUE(colour(F[440][1270], vpRGBa(10, 20, 200, 255)));
  // Nothing to render: the panel's own grey.
  visible = false;
  composer.compose(2, F);
  EXPECT_TRUE(colour(F[100][650], vpRGBa(70, 74, 84, 255)));
  // A view of the wrong size.
  visible = true;
  width = 320;
  EXPECT_TRUE(throwsWith<vpException>([&]() { composer.compose(2, F); }, vpException::dimensionError,
                                      {"vpArmVideoComposer::compose", "320x360", "640x360"}));
}

TEST_F(ArmVideoComposer, BadCallsAreRefused)
{
  vpImage<vpRGBa> F;
  EXPECT_EQ(composer.frames(), 0u);
  EXPECT_TRUE(throwsWith<vpException>([&]() { composer.compose(0, F); }, vpException::notInitialized,
                                      {"vpArmVideoComposer::compose", "setTrack"}));
  composer.setTrack(track(composer.nq()));
  EXPECT_TRUE(throwsWith<vpException>([&]() { composer.compose(6, F); }, vpException::badValue,
                                      {"vpArmVideoComposer::compose", "frame 6 of a video of 6 frames"}));
  EXPECT_THROW(vpArmVideoComposer("/nonexistent.xml", scene(false)), vpException);
}

TEST_F(ArmVideoComposer, BadTracksAreRefusedAndTheTrackKept)
{
  const vpArmVideoTrack good = track(composer.nq());
  composer.setTrack(good);
  vpImage<vpRGBa> before, after;
  composer.compose(4, before);

  auto refused = [&](void (*change)(vpArmVideoTrack &), int code, std::initializer_list<std::string> parts) {
    vpArmVideoTrack t = good;
    change(t);
    return throwsWith<vpException>([&]() { composer.setTrack(t); }, code, parts);
  };
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t = vpArmVideoTrack(); }, vpException::badValue,
                      {"vpArmVideoComposer::setTrack", "0 rows and 0 frames"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.torque_norm.pop_back(); }, vpException::dimensionError,
                      {"torque_norm has 10 values, time 11"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.bMcd.pop_back(); }, vpException::dimensionError,
                      {"bMcd has 5 values, frame_rows 6"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.q[3].resize(6); }, vpException::dimensionError,
                      {"q[3] has 6 values, the arm has 7 joints"}));
  EXPECT_TRUE(
      refused([](vpArmVideoTrack &t) { t.frame_rows[5] = 11; }, vpException::badValue, {"frame_rows[5] = 11", "(10)"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.frame_rows[2] = 1; }, vpException::badValue, {"frame_rows[2] = 1"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.time[4] = 0.; }, vpException::badValue,
                      {"time[4] = 0 is before time[3] = 0.3"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.torque_norm[7] = not_finite; }, vpException::badValue,
                      {"torque_norm[7] = nan is not finite"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.q[2][1] = not_finite; }, vpException::badValue, {"q[2] holds nan"}));
  EXPECT_TRUE(
      refused([](vpArmVideoTrack &t) { t.bMc[1][0][3] = not_finite; }, vpException::badValue, {"bMc[1] holds nan"}));
  EXPECT_TRUE(refused([](vpArmVideoTrack &t) { t.points[0][2].set_u(not_finite); }, vpException::badValue,
                      {"points[0] holds (nan, "}));

  EXPECT_EQ(composer.frames(), 6u);
  composer.compose(4, after);
  EXPECT_TRUE(same(before, after));
}

// The arm's name titles its picture, in a box 250 px wide that widens for a name longer than the Gen3's.
TEST(ArmVideoComposerTitle, TheTitleBoxFitsTheArmsName)
{
  const vpRGBa box(20, 22, 28, 255);
  vpArmVideoScene s = scene(false);
  vpImage<vpRGBa> short_name, long_name;
  s.arm = "Kinova Gen3";
  vpArmVideoComposer gen3(gen3_test::modelFile(), s);
  gen3.setTrack(track(gen3.nq()));
  gen3.compose(0, short_name);
  s.arm = "An arm with a name of thirty-four";
  vpArmVideoComposer other(gen3_test::modelFile(), s);
  other.setTrack(track(other.nq()));
  other.compose(0, long_name);
  // Below the title's text, inside the box: 250 px for "Kinova Gen3 (MuJoCo)" (20 characters), 10 + 12 px a
  // character for a longer title (42 characters: 514 px).
  EXPECT_TRUE(colour(short_name[40][240], box));
  EXPECT_TRUE(colour(long_name[40][240], box));
  EXPECT_FALSE(colour(short_name[40][330], box));
  EXPECT_TRUE(colour(long_name[40][330], box));
  EXPECT_TRUE(colour(long_name[40][505], box));
  EXPECT_FALSE(colour(long_name[40][525], box));
}
