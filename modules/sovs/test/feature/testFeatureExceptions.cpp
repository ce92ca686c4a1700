// Bad inputs to the features are refused with a coded vpFeatureException whose message names the offending value.
#include <limits>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/visual_features/vpFeatureException.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();
const int badInit = vpFeatureException::badInitializationError;
} // namespace

TEST(FeatureExceptions, NonFiniteValues)
{
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo);
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.set_t(NaN, 0., 1.); }, badInit, {"tx", "nan"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.set_t(0., 0., -Inf); }, badInit, {"tz", "-inf"}));
  vpHomogeneousMatrix M;
  M[1][3] = Inf;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.buildFrom(M); }, badInit, {"ty", "inf"}));
  M[1][3] = 0.;
  M[0][1] = NaN;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.buildFrom(M); }, badInit, {"(0, 1)", "nan"}));

  vpFeatureQuaternion q;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.buildFrom(M); }, badInit, {"(0, 1)", "nan"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.buildFrom(1., NaN, 0., 0.); }, badInit, {"not finite", "nan"}));

  vpFeaturePointSecondOrder p;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.buildFrom(Inf, 0., 1.); }, badInit, {"x", "inf"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.set_y(NaN); }, badInit, {"y", "nan"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.set_Z(NaN); }, badInit, {"Z", "nan"}));
}

TEST(FeatureExceptions, RotationThatIsNotOrthonormal)
{
  vpHomogeneousMatrix scaled;
  scaled[0][0] = 1.1;
  vpHomogeneousMatrix reflection;
  reflection[2][2] = -1.; // orthogonal, but det = -1
  vpRotationMatrix sheared;
  sheared[0][1] = 1e-3; // off by more than the 1e-6 the features accept

  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.buildFrom(scaled); }, badInit, {"not a rotation", "0.21"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.buildFrom(scaled); }, badInit, {"not a rotation", "0.21"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.buildFrom(reflection); }, badInit, {"det = -1"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.buildFrom(reflection); }, badInit, {"det = -1"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.buildFrom(sheared); }, badInit, {"not a rotation", "0.001"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.buildFrom(vpTranslationVector(0, 0, 1), sheared); }, badInit,
                                             {"not a rotation"}));
  // A rotation within rounding of orthonormal is accepted.
  vpRotationMatrix nearly;
  nearly[0][1] = 1e-9;
  EXPECT_NO_THROW(q.buildFrom(nearly));
}

TEST(FeatureExceptions, NonUnitQuaternion)
{
  vpFeatureQuaternion q;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.buildFrom(1., 1., 0., 0.); }, badInit, {"norm 1.414213"}));
  EXPECT_TRUE(
      throwsWith<vpFeatureException>([&] { q.buildFrom(vpQuaternionVector(0., 0., 0., 0.)); }, badInit, {"norm 0"}));
  EXPECT_NO_THROW(q.buildFrom(-1., 0., 0., 0.));
  // -q is the same rotation: q0 >= 0 is kept.
  EXPECT_EQ(q.get_q0(), 1.);
}

TEST(FeatureExceptions, DepthNotPositive)
{
  vpFeaturePointSecondOrder p;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.buildFrom(0.1, 0.2, 0.); }, badInit, {"Z = 0 m"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.buildFrom(0.1, 0.2, -1.5); }, badInit, {"Z = -1.5 m"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.set_Z(-1e-9); }, badInit, {"Z = -1e-09 m"}));
}

TEST(FeatureExceptions, TwistThatIsNotSixLongOrNotFinite)
{
  vpFeatureQuaternion q;
  q.buildFrom(vpHomogeneousMatrix(0, 0, 0, 0.1, 0.2, 0.3));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.interactionDerivative(vpColVector(5, 0.)); },
                                             vpFeatureException::sizeMismatchError, {"6", "got 5"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.interactionDerivative(vpColVector(7, 0.)); },
                                             vpFeatureException::sizeMismatchError, {"got 7"}));
  vpColVector v(6, 0.);
  v[4] = NaN;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.interactionDerivative(v); }, badInit, {"component 4", "nan"}));
}

TEST(FeatureExceptions, UsedBeforeBuildFrom)
{
  const int notInit = vpFeatureException::notInitializedError;
  const vpColVector v(6, 0.);
  vpFeatureQuaternion q;
  vpFeatureTranslationSecondOrder t;
  vpFeaturePointSecondOrder p;
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.interaction(); }, notInit, {"vpFeatureQuaternion", "buildFrom"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { q.interactionDerivative(v); }, notInit, {"vpFeatureQuaternion"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { t.interaction(); }, notInit,
                                             {"vpFeatureTranslationSecondOrder", "buildFrom"}));
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.interaction(); }, notInit, {"vpFeaturePointSecondOrder"}));
  // Half-built: the depth is part of L.
  p.set_x(0.1);
  p.set_y(0.2);
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.interaction(); }, notInit, {"vpFeaturePointSecondOrder"}));
  p.set_Z(1.);
  EXPECT_NO_THROW(p.interaction());
  // init() forgets the values again.
  p.init();
  EXPECT_FALSE(p.isInitialized());
  EXPECT_TRUE(throwsWith<vpFeatureException>([&] { p.interaction(); }, notInit, {"vpFeaturePointSecondOrder"}));
}
