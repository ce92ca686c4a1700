// SPDX-License-Identifier: GPL-3.0-or-later
// The initial posture of a run: the range margin of a posture, the ranking of the inverse-kinematics candidates by
// range margin and conditioning, and placeArm() on an arm whose best-conditioned candidate starts at a joint stop.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/study/runs.h>
#include <visp3/study/scenarios.h>

#include "../../sovs/test/sovsTestSupport.h"

using namespace sovs::study;
using sovs_test::rigidDistance;
using sovs_test::throwsWith;

TEST(PostureChoice, AmongClearCandidatesTheBestConditionedWins)
{
  EXPECT_EQ(choosePosture({0.1, 0.3, 0.2}, {0.2, 0.15, 0.4}, 0.1), 1u);
  // Every candidate clear (no margin asked, as for an arm whose description gives none): the sigma_min-only choice.
  EXPECT_EQ(choosePosture({0.1, 0.3, 0.2}, {0.2, 0.15, 0.4}, 0.), 1u);
  // Of equals, the first.
  EXPECT_EQ(choosePosture({0.3, 0.3}, {0.2, 0.2}, 0.1), 0u);
}

TEST(PostureChoice, ACandidateAtAStopLosesToAClearOne)
{
  // The best conditioned (0.5) and the second (0.4) are within a tenth of a range of a stop.
  EXPECT_EQ(choosePosture({0.5, 0.4, 0.05, 0.2}, {0.01, 0.09, 0.3, 0.12}, 0.1), 3u);
  EXPECT_EQ(choosePosture({0.5, 0.2}, {0.01, 0.1}, 0.1), 1u);
}

TEST(PostureChoice, WithNoClearCandidateTheFarthestFromItsStopsWins)
{
  EXPECT_EQ(choosePosture({0.5, 0.1, 0.3}, {0.01, 0.08, 0.05}, 0.1), 1u);
}

TEST(PostureChoice, RefusesBadCandidateLists)
{
  EXPECT_TRUE(throwsWith<vpException>([] { choosePosture({}, {}, 0.1); }, vpException::dimensionError,
                                      {"choosePosture", "0 conditioning values"}));
  EXPECT_TRUE(throwsWith<vpException>(
      [] {
        choosePosture({0.1, 0.2}, {0.3}, 0.1);
      },
      vpException::dimensionError, {"choosePosture", "2 conditioning values and 1 range margins"}));
  EXPECT_TRUE(throwsWith<vpException>([] { choosePosture({0.1}, {0.3}, 0.5); }, vpException::badValue,
                                      {"choosePosture", "range margin 0.5"}));
  EXPECT_TRUE(throwsWith<vpException>([] { choosePosture({0.1}, {0.3}, -0.1); }, vpException::badValue,
                                      {"choosePosture", "range margin -0.1"}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(throwsWith<vpException>(
      [&] {
        choosePosture({0.1, nan}, {0.3, 0.2}, 0.1);
      },
      vpException::badValue, {"choosePosture", "candidate 1 has sigma_min nan"}));
}

TEST(PostureChoice, RangeMarginIsTheNearestStopAsAFractionOfTheRange)
{
  const vpArmDescription panda = vpArmDescription::named("panda");
  const vpMujocoArmModel model(panda);
  const Eigen::VectorXd &lo = model.getJointLowerLimits(), &hi = model.getJointUpperLimits();
  vpColVector q(model.nq());
  for (unsigned int i = 0; i < model.nq(); ++i)
    q[i] = 0.5 * (lo(i) + hi(i));
  EXPECT_NEAR(rangeMargin(model, q), 0.5, 1e-12);
  // Joint 4, 3 % of its range above its lower stop.
  q[3] = lo(3) + 0.03 * (hi(3) - lo(3));
  EXPECT_NEAR(rangeMargin(model, q), 0.03, 1e-12);
  q[3] = lo(3);
  EXPECT_NEAR(rangeMargin(model, q), 0., 1e-12);
  EXPECT_TRUE(throwsWith<vpException>([&] { rangeMargin(model, vpColVector(6, 0.)); }, vpException::dimensionError,
                                      {"rangeMargin", "6 values", "7 joints"}));
  q[2] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(throwsWith<vpException>([&] { rangeMargin(model, q); }, vpException::badValue,
                                      {"rangeMargin", "joint 3", "inf"}));
}

// On the Panda, the best conditioned of the candidates for the starts of Tables I and II puts a joint within a tenth
// of its range of a stop (joint 4 at Table I's, joint 7 at Table II's); placeArm() reaches the same pose in a
// posture farther from the stops: a clear one when there is one, otherwise the candidate farthest from its stops.
TEST(PostureChoice, PlaceArmKeepsTheJointsAwayFromTheirStops)
{
  const vpArmDescription panda = vpArmDescription::named("panda");
  Options opt;
  opt.model_file = panda.model_file;
  opt.camera_site = panda.camera_site;
  opt.scene_placement = {panda.scene_placement[0], panda.scene_placement[1], panda.scene_placement[2]};
  opt.posture_range_margin = panda.posture_range_margin;
  ASSERT_GT(opt.posture_range_margin, 0.);
  for (const char *name : {"fixed-L1", "real-L1"}) {
    const Scene scene = placedScene(name, opt);
    vpSimulatorMujocoArm plant(panda);
    vpMujocoArmModel &model = plant.getModel();
    vpMujocoArmModel::IkParameters params;
    params.candidates = opt.ik_candidates;
    const std::vector<vpColVector> candidates = model.inverseKinematicsSolutions(scene.bMc0, panda.home, params);
    ASSERT_GT(candidates.size(), 1u) << name;
    double best_margin = 0.;
    for (const vpColVector &c : candidates)
      best_margin = std::max(best_margin, rangeMargin(model, c));
    const vpColVector q_sigma_only = model.inverseKinematics(scene.bMc0, panda.home, params);
    const double sigma_only_margin = rangeMargin(model, q_sigma_only);
    EXPECT_LT(sigma_only_margin, opt.posture_range_margin) << name;

    const vpColVector q = placeArm(plant, scene, opt);
    const double margin = rangeMargin(model, q);
    EXPECT_GT(margin, sigma_only_margin) << name;
    if (best_margin >= opt.posture_range_margin)
      EXPECT_GE(margin, opt.posture_range_margin) << name;
    else
      EXPECT_DOUBLE_EQ(margin, best_margin) << name;
    EXPECT_LT(rigidDistance(model.computeCameraPose(Eigen::Map<const Eigen::VectorXd>(q.data, q.size())), scene.bMc0),
              1e-8)
        << name;
    for (unsigned int i = 0; i < q.size(); ++i)
      EXPECT_DOUBLE_EQ(plant.getJointPositions()[i], q[i]) << name;
    std::cout << name << ": range margin " << sigma_only_margin << " (sigma_min only), " << margin
              << " (chosen), best of the candidates " << best_margin << std::endl;
  }
}
