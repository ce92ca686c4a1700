// SPDX-License-Identifier: GPL-3.0-or-later
// A feature that keeps every component gives the task its rows in one block, the others row by row: the same PBVS
// task, once with whole features and once with each feature split into two partial selections (the same rows in the
// same order), must give the same interaction matrices, error, error derivative and acceleration to the bit, at rest
// and with a moving desired frame, with each e-dot estimator that reads them.
#include <gtest/gtest.h>

#include <visp3/core/vpMath.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

namespace
{
const unsigned int X = vpBasicFeature::FEATURE_LINE[0], Y = vpBasicFeature::FEATURE_LINE[1],
                   Z = vpBasicFeature::FEATURE_LINE[2];

struct Pbvs {
  Pbvs(vpFeatureTranslationSecondOrder::vpFeatureTranslationRepresentationType type, bool split)
      : t(type), t_star(type), q(vpFeatureQuaternion::cdRc)
  {
    t_star.buildFrom(vpHomogeneousMatrix(0.1, -0.05, 0.8, 0., 0., 0.));
    if (split) {
      task.addFeature(t, t_star, X | Y);
      task.addFeature(t, t_star, Z);
      task.addFeature(q, X);
      task.addFeature(q, Y | Z);
    } else {
      task.addFeature(t, t_star);
      task.addFeature(q);
    }
    task.setGains(11.56, 6.8);
  }
  vpFeatureTranslationSecondOrder t, t_star;
  vpFeatureQuaternion q;
  vpServoSecondOrder task;
};

void expectSameBits(const vpMatrix &A, const vpMatrix &B, const char *what)
{
  ASSERT_EQ(A.getRows(), B.getRows()) << what;
  ASSERT_EQ(A.getCols(), B.getCols()) << what;
  for (unsigned int i = 0; i < A.getRows(); ++i)
    for (unsigned int j = 0; j < A.getCols(); ++j)
      EXPECT_EQ(A[i][j], B[i][j]) << what << "(" << i << ", " << j << ")";
}

void expectSameBits(const vpColVector &a, const vpColVector &b, const char *what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  for (unsigned int i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
}

// Runs both tasks over a few poses and compares everything the task returns.
void compare(vpFeatureTranslationSecondOrder::vpFeatureTranslationRepresentationType type,
             vpServoSecondOrder::vpErrorDerivativeType edot, bool moving)
{
  Pbvs whole(type, false), split(type, true);
  for (Pbvs *p : {&whole, &split})
    p->task.setErrorDerivative(edot, 0.05);
  vpColVector v(6), v_star(6, 0.), a_star(6, 0.), a_whole(6), a_split(6);
  v_star[0] = 0.04;
  v_star[5] = 0.2;
  a_star[1] = 0.1;
  for (int k = 0; k < 5; ++k) {
    const vpHomogeneousMatrix M(-0.3 + 0.05 * k, 0.2, 0.6 - 0.1 * k, vpMath::rad(10. * k), vpMath::rad(-20.),
                                vpMath::rad(40. + 15. * k));
    for (unsigned int i = 0; i < 6; ++i)
      v[i] = 0.1 * (i + 1) * (k % 2 ? -1. : 1.);
    for (Pbvs *p : {&whole, &split}) {
      p->t.buildFrom(M);
      p->q.buildFrom(M);
      if (moving)
        p->task.setDesiredCameraMotion(v_star, a_star);
    }
    whole.task.computeControlLaw(v, a_whole);
    split.task.computeControlLaw(v, a_split);
    expectSameBits(whole.task.getInteractionMatrix(), split.task.getInteractionMatrix(), "L");
    expectSameBits(whole.task.getInteractionMatrixDerivative(), split.task.getInteractionMatrixDerivative(), "L_dot");
    expectSameBits(whole.task.getError(), split.task.getError(), "e");
    expectSameBits(whole.task.getErrorDerivative(), split.task.getErrorDerivative(), "e_dot");
    expectSameBits(whole.task.getDesiredMotionFeedForward(), split.task.getDesiredMotionFeedForward(), "-d*");
    expectSameBits(a_whole, a_split, "a");
  }
}
} // namespace

TEST(ServoSelectionPaths, WholeFeaturesMatchSplitSelectionsAtRest)
{
  for (auto type : {vpFeatureTranslationSecondOrder::cdMc, vpFeatureTranslationSecondOrder::cMo})
    for (auto edot : {vpServoSecondOrder::ERROR_DERIVATIVE_LV, vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER})
      compare(type, edot, false);
}

TEST(ServoSelectionPaths, WholeFeaturesMatchSplitSelectionsWithMovingDesiredFrame)
{
  for (auto type : {vpFeatureTranslationSecondOrder::cdMc, vpFeatureTranslationSecondOrder::cMcd,
                    vpFeatureTranslationSecondOrder::cMo})
    for (auto edot : {vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION, vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER})
      compare(type, edot, true);
}

// A partial selection keeps the rows of the whole matrix that it names, in order (the row-by-row path against the
// block copy of interaction()).
TEST(ServoSelectionPaths, PartialSelectionsKeepTheRowsOfTheWholeMatrix)
{
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  q.buildFrom(vpHomogeneousMatrix(0., 0., 0., 0.3, -0.2, 0.5));
  EXPECT_EQ(q.getDimension(X), 1u);
  EXPECT_EQ(q.getDimension(Y | Z), 2u);
  EXPECT_EQ(q.getDimension(vpBasicFeature::FEATURE_ALL), 3u);
  // The rows of a partial selection are those of the whole matrix.
  const vpMatrix L = q.interaction(), Lyz = q.interaction(Y | Z);
  for (unsigned int j = 0; j < 6; ++j) {
    EXPECT_EQ(Lyz[0][j], L[1][j]);
    EXPECT_EQ(Lyz[1][j], L[2][j]);
  }
}
