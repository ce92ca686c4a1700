// L v and L_dot of every feature type against central finite differences along the exact rigid motion of the camera
// (pose moved by the exponential of a constant body twist), at seeded random poses and twists.
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
// Central differences with h = 1e-5: truncation h^2/6 |s'''| stays below 1e-9 for the sampled ranges (|s'''| < 100)
// and rounding eps |s| / h is about 1e-10, so 1e-7 leaves two decades of margin while any modelling error, of the
// order of the twist (>= 1e-2 here), is five decades above it.
const double h = 1e-5;
const double tolerance = 1e-7;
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
} // namespace

TEST(FeatureFiniteDifference, QuaternionCdRc)
{
  // The desired frame is fixed: cdMc(t) = cdMc exp(v t).
  checkType("quaternion cdRc", 3, 1, [](Random &rng, const Vector6 &v) -> Factory {
    const vpHomogeneousMatrix cdMc = rng.pose(1., maxAngle);
    return [cdMc, v](double t) {
      std::unique_ptr<vpFeatureQuaternion> f(new vpFeatureQuaternion(vpFeatureQuaternion::cdRc));
      f->buildFrom(cdMc * expTwist(v, t));
      return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
    };
  });
}

TEST(FeatureFiniteDifference, QuaternionCRcd)
{
  // cMcd(t) = exp(v t)^-1 cMcd; the feature is the quaternion of its rotation cRcd.
  checkType("quaternion cRcd", 3, 2, [](Random &rng, const Vector6 &v) -> Factory {
    const vpHomogeneousMatrix cMcd = rng.pose(1., maxAngle);
    return [cMcd, v](double t) {
      std::unique_ptr<vpFeatureQuaternion> f(new vpFeatureQuaternion(vpFeatureQuaternion::cRcd));
      f->buildFrom(expTwist(v, t).inverse() * cMcd);
      return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
    };
  });
}

TEST(FeatureFiniteDifference, TranslationCdMc)
{
  checkType("translation cdMc", 3, 3, [](Random &rng, const Vector6 &v) -> Factory {
    const vpHomogeneousMatrix cdMc = rng.pose(1., maxAngle);
    return [cdMc, v](double t) {
      std::unique_ptr<vpFeatureTranslationSecondOrder> f(
          new vpFeatureTranslationSecondOrder(vpFeatureTranslationSecondOrder::cdMc));
      f->buildFrom(cdMc * expTwist(v, t));
      return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
    };
  });
}

TEST(FeatureFiniteDifference, TranslationCMcd)
{
  checkType("translation cMcd", 3, 4, [](Random &rng, const Vector6 &v) -> Factory {
    const vpHomogeneousMatrix cMcd = rng.pose(1., maxAngle);
    return [cMcd, v](double t) {
      std::unique_ptr<vpFeatureTranslationSecondOrder> f(
          new vpFeatureTranslationSecondOrder(vpFeatureTranslationSecondOrder::cMcd));
      f->buildFrom(expTwist(v, t).inverse() * cMcd);
      return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
    };
  });
}

TEST(FeatureFiniteDifference, TranslationCMo)
{
  checkType("translation cMo", 3, 5, [](Random &rng, const Vector6 &v) -> Factory {
    const vpHomogeneousMatrix cMo = rng.pose(2., maxAngle);
    return [cMo, v](double t) {
      std::unique_ptr<vpFeatureTranslationSecondOrder> f(
          new vpFeatureTranslationSecondOrder(vpFeatureTranslationSecondOrder::cMo));
      f->buildFrom(expTwist(v, t).inverse() * cMo);
      return std::unique_ptr<vpBasicFeatureSecondOrder>(std::move(f));
    };
  });
}

TEST(FeatureFiniteDifference, ImagePoint)
{
  // A scene point fixed in the world, seen from the moving camera: cP(t) = exp(v t)^-1 cP.
  checkType("image point", 2, 6, [](Random &rng, const Vector6 &v) -> Factory {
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
  });
}

TEST(FeatureFiniteDifference, ZeroTwistGivesZeroDerivative)
{
  // L_dot is linear in v (17): it must vanish for a camera at rest, for every type.
  vpHomogeneousMatrix M(0.1, -0.2, 0.8, 0.3, -0.2, 0.5);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo);
  vpFeaturePointSecondOrder p;
  q.buildFrom(M);
  t.buildFrom(M);
  p.buildFrom(0.1, -0.2, 0.8);
  const vpColVector zero(6, 0.);
  EXPECT_EQ(q.interactionDerivative(zero).frobeniusNorm(), 0.);
  EXPECT_EQ(t.interactionDerivative(zero).frobeniusNorm(), 0.);
  EXPECT_EQ(p.interactionDerivative(zero).frobeniusNorm(), 0.);
}
