// SPDX-License-Identifier: GPL-3.0-or-later
// L v and L_dot of every feature type against central finite differences along the exact rigid motion of the camera
// (pose moved by the exponential of a constant body twist), at seeded random poses and twists; then the same with the
// desired frame c* moving too: L v + L_cd v*, L_dot and L_cd_dot with both frames moving. The rotation vector is
// sampled up to 179.9 deg, where its interaction matrix is still regular.
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureThetaUSecondOrder.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
// Central differences with h = 1e-5: truncation h^2/6 |s'''| stays below 2e-9 for the sampled ranges (|s'''| < 100)
// and rounding eps |s| / h is about 1e-10; 1e-8 is five times that bound (the largest deviation measured over all
// types is 1.6e-9, for the image point), while any modelling error, of the order of the twist (>= 1e-2 here), is six
// decades above it.
const double h = 1e-5;
const double tolerance = 1e-8;
const unsigned int samples = 100;

// Builds the feature at time t along the motion.
typedef std::function<std::unique_ptr<vpBasicFeatureSecondOrder>(double)> Factory;

struct Deviation {
  double s_dot = 0.; // max |L v - (s(h) - s(-h)) / 2h|
  double L_dot = 0.; // max |L_dot - (L(h) - L(-h)) / 2h|
};

Deviation compare(const Factory &make, const Vector6 &v, unsigned int select)
{
  std::unique_ptr<vpBasicFeatureSecondOrder> f0 = make(0.), fp = make(h), fm = make(-h);
  const Eigen::MatrixXd L = toEigen(f0->interaction(select));
  const Eigen::MatrixXd L_dot = toEigen(f0->interactionDerivative(toVisp(v), select));
  const Eigen::VectorXd s_dot_fd = (toEigenX(fp->get_s(select)) - toEigenX(fm->get_s(select))) / (2. * h);
  const Eigen::MatrixXd L_dot_fd = (toEigen(fp->interaction(select)) - toEigen(fm->interaction(select))) / (2. * h);
  EXPECT_EQ(L.rows(), static_cast<Eigen::Index>(f0->getDimension(select)));
  Deviation d;
  d.s_dot = (L * v - s_dot_fd).cwiseAbs().maxCoeff();
  d.L_dot = (L_dot - L_dot_fd).cwiseAbs().maxCoeff();
  return d;
}

// All components, each single one and each pair, as selection masks of a feature with n components.
std::vector<unsigned int> selections(unsigned int n)
{
  std::vector<unsigned int> out{vpBasicFeature::FEATURE_ALL};
  for (unsigned int mask = 1; mask < (1u << n) - 1; ++mask)
    out.push_back(mask);
  return out;
}

// Runs the comparison over random poses/twists for one feature type; make_case(rng, v) returns the motion's factory.
void checkType(const char *name, unsigned int dim, unsigned int seed,
               const std::function<Factory(Random &, const Vector6 &)> &make_case)
{
  Random rng(seed);
  Deviation worst;
  for (unsigned int k = 0; k < samples; ++k) {
    const Vector6 v = rng.twist(0.5, 1.0);
    const Factory make = make_case(rng, v);
    for (unsigned int select : selections(dim)) {
      const Deviation d = compare(make, v, select);
      EXPECT_LT(d.s_dot, tolerance) << name << " sample " << k << " select 0x" << std::hex << select;
      EXPECT_LT(d.L_dot, tolerance) << name << " sample " << k << " select 0x" << std::hex << select;
      worst.s_dot = std::max(worst.s_dot, d.s_dot);
      worst.L_dot = std::max(worst.L_dot, d.L_dot);
    }
  }
  std::printf("%-22s max |L v - FD| = %.2e   max |L_dot - FD| = %.2e\n", name, worst.s_dot, worst.L_dot);
}

// Rotations are kept below 0.9 pi so that q0 >= 0.15 and the q0 >= 0 sign choice cannot flip within +-h.
const double maxAngle = 0.9 * M_PI;

template <typename Feature, typename Type> Factory build(Type type, std::function<vpHomogeneousMatrix(double)> pose)
{
  return [type, pose](double t) {
    std::unique_ptr<Feature> f(new Feature(type));
    f->buildFrom(pose(t));
    return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
  };
}

// Relative poses along the two motions wMc(t) = wMc exp(v t) and wMc*(t) = wMc* exp(v* t), perturbed on SE(3); with
// v* = 0, c* (or the object, for cMo) is fixed.
std::function<vpHomogeneousMatrix(double)> cdMcAlong(const vpHomogeneousMatrix &cdMc, const Vector6 &v,
                                                     const Vector6 &v_cd)
{
  return [=](double t) { return expTwist(v_cd, t).inverse() * cdMc * expTwist(v, t); };
}
std::function<vpHomogeneousMatrix(double)> cMcdAlong(const vpHomogeneousMatrix &cMcd, const Vector6 &v,
                                                     const Vector6 &v_cd)
{
  return [=](double t) { return expTwist(v, t).inverse() * cMcd * expTwist(v_cd, t); };
}

// A scene point fixed in the world, seen from the moving camera: cP(t) = exp(v t)^-1 cP.
Factory pointAlong(Random &rng, const Vector6 &v)
{
  const double Z = rng.uniform(0.5, 3.);
  vpColVector cP(4);
  cP[0] = rng.uniform(-0.6, 0.6) * Z;
  cP[1] = rng.uniform(-0.6, 0.6) * Z;
  cP[2] = Z;
  cP[3] = 1.;
  return [cP, v](double t) {
    const vpColVector P = expTwist(v, t).inverse() * cP;
    std::unique_ptr<vpFeaturePointSecondOrder> f(new vpFeaturePointSecondOrder);
    f->buildFrom(P[0] / P[2], P[1] / P[2], P[2]);
    return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
  };
}
} // namespace

TEST(FeatureFiniteDifference, QuaternionCdRc)
{
  // The desired frame is fixed: cdMc(t) = cdMc exp(v t).
  checkType("quaternion cdRc", 3, 1, [](Random &rng, const Vector6 &v) {
    return build<vpFeatureQuaternion>(vpFeatureQuaternion::cdRc, cdMcAlong(rng.pose(1., maxAngle), v, Vector6::Zero()));
  });
}

TEST(FeatureFiniteDifference, QuaternionCRcd)
{
  // cMcd(t) = exp(v t)^-1 cMcd; the feature is the quaternion of its rotation cRcd.
  checkType("quaternion cRcd", 3, 2, [](Random &rng, const Vector6 &v) {
    return build<vpFeatureQuaternion>(vpFeatureQuaternion::cRcd, cMcdAlong(rng.pose(1., maxAngle), v, Vector6::Zero()));
  });
}

TEST(FeatureFiniteDifference, TranslationCdMc)
{
  checkType("translation cdMc", 3, 3, [](Random &rng, const Vector6 &v) {
    return build<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cdMc,
                                                  cdMcAlong(rng.pose(1., maxAngle), v, Vector6::Zero()));
  });
}

TEST(FeatureFiniteDifference, TranslationCMcd)
{
  checkType("translation cMcd", 3, 4, [](Random &rng, const Vector6 &v) {
    return build<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cMcd,
                                                  cMcdAlong(rng.pose(1., maxAngle), v, Vector6::Zero()));
  });
}

TEST(FeatureFiniteDifference, TranslationCMo)
{
  // cMo(t) = exp(v t)^-1 cMo: the object is fixed.
  checkType("translation cMo", 3, 5, [](Random &rng, const Vector6 &v) {
    return build<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cMo,
                                                  cMcdAlong(rng.pose(2., maxAngle), v, Vector6::Zero()));
  });
}

TEST(FeatureFiniteDifference, ImagePoint)
{
  checkType("image point", 2, 6, pointAlong);
}

namespace
{
// theta u is continuous up to pi: within +-h the angle moves by at most 2e-5 rad, far from the flip at pi from
// 179.9 deg (1.7e-3 rad away). A quarter of the samples lie in [179, 179.9] deg, a quarter below 0.2 rad (both sides
// of the series threshold at 0.1 rad), the rest anywhere in [0, 179.9] deg.
const double thetaUMaxAngle = vpMath::rad(179.9);
vpHomogeneousMatrix thetaUPose(Random &rng)
{
  const double pick = rng.uniform(0., 1.);
  const double angle = pick < 0.25 ? rng.uniform(vpMath::rad(179.), thetaUMaxAngle)
                                   : (pick < 0.5 ? rng.uniform(0., 0.2) : rng.uniform(0., thetaUMaxAngle));
  return makePose(rotationAbout(rng.unitVector(), angle), rng.vector(1.));
}
} // namespace

TEST(FeatureFiniteDifference, ThetaUCdRc)
{
  checkType("theta-u cdRc", 3, 7, [](Random &rng, const Vector6 &v) {
    return build<vpFeatureThetaUSecondOrder>(vpFeatureThetaUSecondOrder::cdRc,
                                             cdMcAlong(thetaUPose(rng), v, Vector6::Zero()));
  });
}

TEST(FeatureFiniteDifference, ThetaUCRcd)
{
  checkType("theta-u cRcd", 3, 8, [](Random &rng, const Vector6 &v) {
    return build<vpFeatureThetaUSecondOrder>(vpFeatureThetaUSecondOrder::cRcd,
                                             cMcdAlong(thetaUPose(rng), v, Vector6::Zero()));
  });
}

namespace
{
struct TwoFrameDeviation {
  double s_dot = 0.;    // max |L v + L_cd v* - FD of s|
  double L_dot = 0.;    // max |L_dot(v, v*) - FD of L|
  double L_cd_dot = 0.; // max |L_cd_dot(v, v*) - FD of L_cd|
  double L_cd_v = 0.;   // max |L_cd v*|, to show that the motion of c* is exercised
};

// make(t) builds the feature at time t with the camera moving with v and c* with v_cd.
TwoFrameDeviation compareTwoFrames(const Factory &make, const Vector6 &v, const Vector6 &v_cd, unsigned int select)
{
  std::unique_ptr<vpBasicFeatureSecondOrder> f0 = make(0.), fp = make(h), fm = make(-h);
  const Eigen::MatrixXd L = toEigen(f0->interaction(select));
  const Eigen::MatrixXd L_cd = toEigen(f0->interactionDesiredFrame(select));
  const Eigen::MatrixXd L_dot = toEigen(f0->interactionDerivative(toVisp(v), toVisp(v_cd), select));
  const Eigen::MatrixXd L_cd_dot = toEigen(f0->interactionDesiredFrameDerivative(toVisp(v), toVisp(v_cd), select));
  const Eigen::VectorXd s_dot_fd = (toEigenX(fp->get_s(select)) - toEigenX(fm->get_s(select))) / (2. * h);
  const Eigen::MatrixXd L_dot_fd = (toEigen(fp->interaction(select)) - toEigen(fm->interaction(select))) / (2. * h);
  const Eigen::MatrixXd L_cd_dot_fd =
      (toEigen(fp->interactionDesiredFrame(select)) - toEigen(fm->interactionDesiredFrame(select))) / (2. * h);
  TwoFrameDeviation d;
  d.s_dot = (L * v + L_cd * v_cd - s_dot_fd).cwiseAbs().maxCoeff();
  d.L_dot = (L_dot - L_dot_fd).cwiseAbs().maxCoeff();
  d.L_cd_dot = (L_cd_dot - L_cd_dot_fd).cwiseAbs().maxCoeff();
  d.L_cd_v = (L_cd * v_cd).cwiseAbs().maxCoeff();
  return d;
}

// As checkType(), with a random twist of c* as well; make_case(rng, v, v_cd) returns the two-frame motion's factory.
// relative: the feature depends on c*, so L_cd v* must be exercised (> 1e-2); otherwise L_cd must be exactly zero.
void checkTwoFrames(const char *name, unsigned int dim, unsigned int seed, bool relative,
                    const std::function<Factory(Random &, const Vector6 &, const Vector6 &)> &make_case)
{
  Random rng(seed);
  TwoFrameDeviation worst;
  for (unsigned int k = 0; k < samples; ++k) {
    const Vector6 v = rng.twist(0.5, 1.0), v_cd = rng.twist(0.5, 1.0);
    const Factory make = make_case(rng, v, v_cd);
    EXPECT_EQ(make(0.)->dependsOnDesiredFrame(), relative) << name;
    for (unsigned int select : selections(dim)) {
      const TwoFrameDeviation d = compareTwoFrames(make, v, v_cd, select);
      EXPECT_LT(d.s_dot, tolerance) << name << " sample " << k << " select 0x" << std::hex << select;
      EXPECT_LT(d.L_dot, tolerance) << name << " sample " << k << " select 0x" << std::hex << select;
      EXPECT_LT(d.L_cd_dot, tolerance) << name << " sample " << k << " select 0x" << std::hex << select;
      if (!relative) {
        EXPECT_EQ(d.L_cd_v, 0.) << name << ": a scene feature must not depend on c*";
      }
      worst.s_dot = std::max(worst.s_dot, d.s_dot);
      worst.L_dot = std::max(worst.L_dot, d.L_dot);
      worst.L_cd_dot = std::max(worst.L_cd_dot, d.L_cd_dot);
      worst.L_cd_v = std::max(worst.L_cd_v, d.L_cd_v);
    }
  }
  if (relative) {
    EXPECT_GT(worst.L_cd_v, 1e-2) << name << ": the motions do not exercise L_cd";
  }
  std::printf("%-22s c* moving: max |L v + L_cd v* - FD| = %.2e  |L_dot - FD| = %.2e  |L_cd_dot - FD| = %.2e\n", name,
              worst.s_dot, worst.L_dot, worst.L_cd_dot);
}

} // namespace

TEST(FeatureFiniteDifference, DesiredFrameMovingQuaternionCdRc)
{
  checkTwoFrames("quaternion cdRc", 3, 11, true, [](Random &rng, const Vector6 &v, const Vector6 &v_cd) {
    return build<vpFeatureQuaternion>(vpFeatureQuaternion::cdRc, cdMcAlong(rng.pose(1., maxAngle), v, v_cd));
  });
}

TEST(FeatureFiniteDifference, DesiredFrameMovingQuaternionCRcd)
{
  checkTwoFrames("quaternion cRcd", 3, 12, true, [](Random &rng, const Vector6 &v, const Vector6 &v_cd) {
    return build<vpFeatureQuaternion>(vpFeatureQuaternion::cRcd, cMcdAlong(rng.pose(1., maxAngle), v, v_cd));
  });
}

TEST(FeatureFiniteDifference, DesiredFrameMovingThetaUCdRc)
{
  checkTwoFrames("theta-u cdRc", 3, 17, true, [](Random &rng, const Vector6 &v, const Vector6 &v_cd) {
    return build<vpFeatureThetaUSecondOrder>(vpFeatureThetaUSecondOrder::cdRc, cdMcAlong(thetaUPose(rng), v, v_cd));
  });
}

TEST(FeatureFiniteDifference, DesiredFrameMovingThetaUCRcd)
{
  checkTwoFrames("theta-u cRcd", 3, 18, true, [](Random &rng, const Vector6 &v, const Vector6 &v_cd) {
    return build<vpFeatureThetaUSecondOrder>(vpFeatureThetaUSecondOrder::cRcd, cMcdAlong(thetaUPose(rng), v, v_cd));
  });
}

TEST(FeatureFiniteDifference, DesiredFrameMovingTranslationCdMc)
{
  checkTwoFrames("translation cdMc", 3, 13, true, [](Random &rng, const Vector6 &v, const Vector6 &v_cd) {
    return build<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cdMc,
                                                  cdMcAlong(rng.pose(1., maxAngle), v, v_cd));
  });
}

TEST(FeatureFiniteDifference, DesiredFrameMovingTranslationCMcd)
{
  checkTwoFrames("translation cMcd", 3, 14, true, [](Random &rng, const Vector6 &v, const Vector6 &v_cd) {
    return build<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cMcd,
                                                  cMcdAlong(rng.pose(1., maxAngle), v, v_cd));
  });
}

TEST(FeatureFiniteDifference, DesiredFrameMovingTranslationCMo)
{
  // c t_o does not see c*; its desired value c* t_o moves as the same feature with c* as the camera, which the
  // one-frame TranslationCMo test covers.
  checkTwoFrames("translation cMo", 3, 15, false, [](Random &rng, const Vector6 &v, const Vector6 &) {
    return build<vpFeatureTranslationSecondOrder>(vpFeatureTranslationSecondOrder::cMo,
                                                  cMcdAlong(rng.pose(2., maxAngle), v, Vector6::Zero()));
  });
}

TEST(FeatureFiniteDifference, DesiredFrameMovingImagePoint)
{
  checkTwoFrames("image point", 2, 16, false,
                 [](Random &rng, const Vector6 &v, const Vector6 &) { return pointAlong(rng, v); });
}

TEST(FeatureFiniteDifference, ZeroTwistGivesZeroDerivative)
{
  // L_dot is linear in v (17): it must vanish for a camera at rest, for every type.
  vpHomogeneousMatrix M(0.1, -0.2, 0.8, 0.3, -0.2, 0.5);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo);
  vpFeaturePointSecondOrder p;
  vpFeatureThetaUSecondOrder tu(vpFeatureThetaUSecondOrder::cRcd);
  tu.buildFrom(M);
  q.buildFrom(M);
  t.buildFrom(M);
  p.buildFrom(0.1, -0.2, 0.8);
  const vpColVector zero(6, 0.);
  EXPECT_EQ(q.interactionDerivative(zero).frobeniusNorm(), 0.);
  EXPECT_EQ(t.interactionDerivative(zero).frobeniusNorm(), 0.);
  EXPECT_EQ(p.interactionDerivative(zero).frobeniusNorm(), 0.);
  EXPECT_EQ(tu.interactionDerivative(zero).frobeniusNorm(), 0.);
}
