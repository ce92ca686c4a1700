// SPDX-License-Identifier: GPL-3.0-or-later
// The second-order model (16): along an analytic camera motion with varying twist and known classical acceleration,
// the numerical s_ddot equals L (a + [v x w; 0]) + L_dot v for every feature type, and with the desired frame moving
// as well, the terms of its twist and acceleration complete it.
#include <cstdio>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
// Five-point second difference with h = 5e-3: truncation h^4/90 |s^(6)| < 1e-8 for the sampled motions
// (|s^(6)| < 1e3) and rounding about 5 * 10 eps |s| / h^2 < 1e-8, so 1e-6 is safe. The Coriolis term
// L [v x w; 0] that (16) adds, and L_dot v, are checked below to reach 1e-2, so dropping either would fail (orientation
// features do not see the linear velocity: their Coriolis term is identically zero).
const double h = 5e-3;
const double tolerance = 1e-6;
const unsigned int samples = 100;

// Builds the feature from the camera pose in the world at time t.
typedef std::function<std::unique_ptr<vpBasicFeatureSecondOrder>(const vpHomogeneousMatrix &wMc)> Builder;

void checkModel(const char *name, unsigned int seed, const std::function<Builder(Random &)> &make_builder)
{
  Random rng(seed);
  double worst = 0., worst_first = 0., largest_coriolis = 0., largest_L_dot_v = 0., largest_linear_L = 0.;
  for (unsigned int k = 0; k < samples; ++k) {
    const AnalyticMotion motion = AnalyticMotion::random(rng, rng.pose(0.5, M_PI / 3.));
    const Builder build = make_builder(rng);
    Eigen::VectorXd s[5];
    for (int i = 0; i < 5; ++i)
      s[i] = toEigenX(build(motion.wMc((i - 2) * h))->get_s());
    const Eigen::VectorXd s_dot_fd = (s[0] - 8. * s[1] + 8. * s[3] - s[4]) / (12. * h);
    const Eigen::VectorXd s_ddot_fd = (-s[0] + 16. * s[1] - 30. * s[2] + 16. * s[3] - s[4]) / (12. * h * h);

    const Vector6 v = motion.twist(0.), a = motion.acceleration(0.);
    std::unique_ptr<vpBasicFeatureSecondOrder> f = build(motion.wMc(0.));
    const Eigen::MatrixXd L = toEigen(f->interaction());
    const Eigen::MatrixXd L_dot = toEigen(f->interactionDerivative(toVisp(v)));
    const Eigen::VectorXd s_ddot = L * twistRate(v, a) + L_dot * v;

    const double dev = (s_ddot - s_ddot_fd).cwiseAbs().maxCoeff();
    const double dev_first = (L * v - s_dot_fd).cwiseAbs().maxCoeff();
    EXPECT_LT(dev, tolerance) << name << " sample " << k;
    EXPECT_LT(dev_first, tolerance) << name << " sample " << k;
    worst = std::max(worst, dev);
    worst_first = std::max(worst_first, dev_first);
    largest_coriolis = std::max(largest_coriolis, (L * (twistRate(v, a) - a)).cwiseAbs().maxCoeff());
    largest_L_dot_v = std::max(largest_L_dot_v, (L_dot * v).cwiseAbs().maxCoeff());
    largest_linear_L = std::max(largest_linear_L, L.leftCols(3).cwiseAbs().maxCoeff());
  }
  if (largest_linear_L > 0.) {
    EXPECT_GT(largest_coriolis, 1e-2) << name << ": the motions do not exercise the [v x w; 0] term";
  }
  EXPECT_GT(largest_L_dot_v, 1e-2) << name << ": the motions do not exercise the L_dot v term";
  std::printf("%-22s max |s_ddot(16) - FD| = %.2e   max |L v - FD| = %.2e   (max |L [v x w; 0]| = %.2f)\n", name, worst,
              worst_first, largest_coriolis);
}

// A feature of the pose of the camera relative to a frame x fixed in the world at a random wMx (c* or the object):
// built from xMc (camera_in_x: cdRc, cdMc) or from cMx.
template <typename Feature, typename Type>
std::function<Builder(Random &)> relativeTo(Type type, double distance, double max_angle, bool camera_in_x)
{
  return [=](Random &rng) -> Builder {
    const vpHomogeneousMatrix wMx = rng.pose(distance, max_angle);
    return [=](const vpHomogeneousMatrix &wMc) {
      std::unique_ptr<Feature> f(new Feature(type));
      f->buildFrom(camera_in_x ? wMx.inverse() * wMc : wMc.inverse() * wMx);
      return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
    };
  };
}
} // namespace

TEST(SecondOrderModel, QuaternionCdRc)
{
  checkModel("quaternion cdRc", 11, relativeTo<vpFeatureQuaternion>(vpFeatureQuaternion::cdRc, 0.5, M_PI / 3., true));
}

TEST(SecondOrderModel, QuaternionCRcd)
{
  checkModel("quaternion cRcd", 12, relativeTo<vpFeatureQuaternion>(vpFeatureQuaternion::cRcd, 0.5, M_PI / 3., false));
}

TEST(SecondOrderModel, TranslationCdMc)
{
  checkModel("translation cdMc", 13,
             relativeTo<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cdMc, 0.5, M_PI / 3., true));
}

TEST(SecondOrderModel, TranslationCMcd)
{
  checkModel("translation cMcd", 14,
             relativeTo<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cMcd, 0.5, M_PI / 3., false));
}

TEST(SecondOrderModel, TranslationCMo)
{
  checkModel("translation cMo", 15,
             relativeTo<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cMo, 1.5, M_PI, false));
}

TEST(SecondOrderModel, ImagePoint)
{
  checkModel("image point", 16, [](Random &) -> Builder {
    return [](const vpHomogeneousMatrix &wMc) {
      // The camera starts within 0.5 m of the world origin; the point sits 2 m ahead of it along the world z axis,
      // so that it stays in front of the camera (rotations < 60 deg keep its depth > 0.5 m).
      vpColVector wP(4);
      wP[0] = 0.1;
      wP[1] = -0.2;
      wP[2] = 2.0;
      wP[3] = 1.;
      const vpColVector cP = wMc.inverse() * wP;
      std::unique_ptr<vpFeaturePointSecondOrder> f(new vpFeaturePointSecondOrder);
      f->buildFrom(cP[0] / cP[2], cP[1] / cP[2], cP[2]);
      return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
    };
  });
}

namespace
{
// Builds the feature from the camera pose and the desired camera pose in the world.
typedef std::function<std::unique_ptr<vpBasicFeatureSecondOrder>(const vpHomogeneousMatrix &wMc,
                                                                 const vpHomogeneousMatrix &wMcd)>
    TwoFrameBuilder;

template <typename Feature, typename Type> TwoFrameBuilder relativeBuilder(Type type, bool from_cdMc)
{
  return [type, from_cdMc](const vpHomogeneousMatrix &wMc, const vpHomogeneousMatrix &wMcd) {
    std::unique_ptr<Feature> f(new Feature(type));
    f->buildFrom(from_cdMc ? wMcd.inverse() * wMc : wMc.inverse() * wMcd);
    return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
  };
}

// The second-order model with both frames moving along analytic motions of varying twist:
// s_ddot = L v_dot + L_dot v + L_cd v*_dot + L_cd_dot v*. These features are bounded (|s| < 2), so the rounding of the
// second difference, 50 eps |s| / h^2, stays below 1e-9 and truncation far below: 1e-8 is ten times that bound and
// four times the largest deviation measured (2.3e-9). The desired frame's terms must reach 1e-2 so that leaving
// either out would fail.
const double two_frame_tolerance = 1e-8;
void checkTwoFrameModel(const char *name, unsigned int seed, const TwoFrameBuilder &build)
{
  Random rng(seed);
  double worst = 0., largest_cd = 0.;
  for (unsigned int k = 0; k < samples; ++k) {
    const AnalyticMotion camera = AnalyticMotion::random(rng, rng.pose(0.5, M_PI / 3.));
    const AnalyticMotion desired = AnalyticMotion::random(rng, rng.pose(0.5, M_PI / 3.));
    Eigen::VectorXd s[5];
    for (int i = 0; i < 5; ++i)
      s[i] = toEigenX(build(camera.wMc((i - 2) * h), desired.wMc((i - 2) * h))->get_s());
    const Eigen::VectorXd s_ddot_fd = (-s[0] + 16. * s[1] - 30. * s[2] + 16. * s[3] - s[4]) / (12. * h * h);

    const Vector6 v = camera.twist(0.), a = camera.acceleration(0.);
    const Vector6 v_cd = desired.twist(0.), a_cd = desired.acceleration(0.);
    std::unique_ptr<vpBasicFeatureSecondOrder> f = build(camera.wMc(0.), desired.wMc(0.));
    const Eigen::MatrixXd L = toEigen(f->interaction());
    const Eigen::MatrixXd L_dot = toEigen(f->interactionDerivative(toVisp(v), toVisp(v_cd)));
    const Eigen::MatrixXd L_cd = toEigen(f->interactionDesiredFrame());
    const Eigen::MatrixXd L_cd_dot = toEigen(f->interactionDesiredFrameDerivative(toVisp(v), toVisp(v_cd)));
    const Eigen::VectorXd cd_terms = L_cd * twistRate(v_cd, a_cd) + L_cd_dot * v_cd;
    const Eigen::VectorXd s_ddot = L * twistRate(v, a) + L_dot * v + cd_terms;

    const double dev = (s_ddot - s_ddot_fd).cwiseAbs().maxCoeff();
    EXPECT_LT(dev, two_frame_tolerance) << name << " sample " << k;
    worst = std::max(worst, dev);
    largest_cd = std::max(largest_cd, cd_terms.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest_cd, 1e-2) << name << ": the motions do not exercise the desired frame's terms";
  std::printf("%-22s c* moving: max |s_ddot - FD| = %.2e   (max |L_cd v*_dot + L_cd_dot v*| = %.2f)\n", name, worst,
              largest_cd);
}
} // namespace

TEST(SecondOrderModel, DesiredFrameMovingRelativeFeatures)
{
  checkTwoFrameModel("quaternion cdRc", 21, relativeBuilder<vpFeatureQuaternion>(vpFeatureQuaternion::cdRc, true));
  checkTwoFrameModel("quaternion cRcd", 22, relativeBuilder<vpFeatureQuaternion>(vpFeatureQuaternion::cRcd, false));
  checkTwoFrameModel("translation cdMc", 23,
                     relativeBuilder<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cdMc, true));
  checkTwoFrameModel("translation cMcd", 24,
                     relativeBuilder<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cMcd, false));
}
