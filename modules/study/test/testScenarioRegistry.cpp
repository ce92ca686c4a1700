// SPDX-License-Identifier: GPL-3.0-or-later
// The study's scenario registry: each scenario name gives its scene of the paper (vpPaperScene), large-rotation-A
// the start turned by A about the optical axis, and a name it does not know is refused with the name.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/study/scenarios.h>

#include "../../sovs/test/sovsTestSupport.h"

using namespace sovs::study;
using sovs_test::rigidDistance;

TEST(ScenarioRegistry, SectionIIIScenarios)
{
  for (const char *name : {"fixed-L1", "fixed-L2", "fixed-ibvs", "tracking-L1", "tracking-L2"}) {
    const Scene s = makeScene(name);
    EXPECT_EQ(s.name, name);
    const bool tracking = std::string(name).rfind("tracking", 0) == 0;
    EXPECT_EQ(s.tracking, tracking) << name;
    EXPECT_LT(rigidDistance(s.bMo, vpPaperScene::tableI_bMo()), 1e-15) << name;
    EXPECT_LT(rigidDistance(s.bMcd0, vpPaperScene::tableI_bMcd()), 1e-15) << name;
    EXPECT_LT(rigidDistance(s.bMc0, tracking ? vpPaperScene::tableI_bMcd() : vpPaperScene::tableI_bMc0()), 1e-15)
        << name;
    EXPECT_DOUBLE_EQ(s.marker_side, 0.2) << name;
  }
}

TEST(ScenarioRegistry, SectionIVScenarios)
{
  for (const char *name : {"real-L1", "real-L2"}) {
    const Scene s = makeScene(name);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.tracking);
    EXPECT_LT(rigidDistance(s.bMo, vpPaperScene::tableII_bMo()), 1e-15) << name;
    EXPECT_LT(rigidDistance(s.bMc0, vpPaperScene::tableII_bMc0()), 1e-15) << name;
    EXPECT_LT(rigidDistance(s.bMcd0, vpPaperScene::tableII_bMcd()), 1e-15) << name;
    EXPECT_DOUBLE_EQ(s.marker_side, real_tag_size) << name;
  }
}

TEST(ScenarioRegistry, LargeRotationTurnsTheStartAboutTheOpticalAxis)
{
  const vpTranslationVector cdtc0 =
      (vpPaperScene::tableI_bMcd().inverse() * vpPaperScene::tableI_bMc0()).getTranslationVector();
  for (double angle : {0.5, 90., 150., 179.}) {
    const std::string name = "large-rotation-" + std::to_string(angle);
    const Scene s = makeScene(name);
    EXPECT_EQ(s.name, name);
    const vpHomogeneousMatrix cdMc = s.bMcd0.inverse() * s.bMc0;
    const vpThetaUVector tu(cdMc.getRotationMatrix());
    EXPECT_NEAR(vpMath::deg(vpColVector(tu).frobeniusNorm()), angle, 1e-9) << name;
    // About z of c*, the optical axis.
    EXPECT_NEAR(tu[0], 0., 1e-12) << name;
    EXPECT_NEAR(tu[1], 0., 1e-12) << name;
    // Table I's translation error.
    EXPECT_LT((cdMc.getTranslationVector() - cdtc0).frobeniusNorm(), 1e-15) << name;
  }
}

TEST(ScenarioRegistry, RefusesUnknownNamesAndAngles)
{
  struct Bad {
    const char *name, *expected;
  };
  const Bad bad[] = {
      {"bogus", "unknown scenario 'bogus'"},
      {"fixed-l1", "unknown scenario 'fixed-l1'"},
      {"", "unknown scenario ''"},
      {"large-rotation-0", "the initial rotation must be a number of degrees in (0, 180), got '0'"},
      {"large-rotation-180", "got '180'"},
      {"large-rotation-", "got ''"},
      {"large-rotation-90deg", "got '90deg'"},
      {"large-rotation-nan", "got 'nan'"},
  };
  for (const Bad &b : bad) {
    try {
      makeScene(b.name);
      ADD_FAILURE() << "'" << b.name << "' accepted";
    } catch (const vpException &e) {
      EXPECT_EQ(e.getCode(), vpException::badValue) << b.name;
      EXPECT_NE(std::string(e.getMessage()).find(b.expected), std::string::npos) << e.getMessage();
    }
  }
}

TEST(ScenarioRegistry, TheCameraSiteIsInTheArmModel)
{
  const vpMujocoArmModel model(vpArmDescription::gen3().model_file, camera_site);
  EXPECT_EQ(model.nq(), 7u);
}

// The arm's placement moves the object, the start and the desired trajectory as one rigid body: every relative
// pose, the tracking circle's included, is the paper's; no placement leaves the scene as it is.
TEST(ScenarioRegistry, PlacedScenesKeepTheRelativeMotions)
{
  const std::vector<std::vector<double>> placements = {{0.2, 0.2, -0.5}, {0.4, -0.1, 1.4, 180., 10., 90.}};
  for (const std::vector<double> &placement : placements) {
    Options opt;
    opt.scene_placement = placement;
    const vpHomogeneousMatrix P = scenePlacement(placement);
    if (placement.size() == 6) {
      EXPECT_LT(rigidDistance(P, vpPaperScene::pose(0.4, -0.1, 1.4, 180., 10., 90.)), 1e-15);
    }
    for (const char *name : {"fixed-L1", "fixed-L2", "tracking-L1", "tracking-L2", "real-L1", "large-rotation-150"}) {
      const Scene paper = makeScene(name), placed = placedScene(name, opt);
      const std::string what = std::string(name) + " placed by " + std::to_string(placement.size()) + " values";
      EXPECT_LT(rigidDistance(placed.bMo, P * paper.bMo), 1e-12) << what;
      EXPECT_LT(rigidDistance(placed.bMc0, P * paper.bMc0), 1e-12) << what;
      EXPECT_GT(rigidDistance(placed.bMc0, paper.bMc0), 0.5) << what;
      // cMo at the start, cdMc at the start, and cdMo and the twist of c* along the whole trajectory.
      EXPECT_LT(rigidDistance(placed.bMc0.inverse() * placed.bMo, paper.bMc0.inverse() * paper.bMo), 1e-12) << what;
      EXPECT_LT(rigidDistance(placed.bMcd(0.).inverse() * placed.bMc0, paper.bMcd(0.).inverse() * paper.bMc0), 1e-12)
          << what;
      for (double t : {0., 1.3, 2.5, 4.1, 6.}) {
        EXPECT_LT(rigidDistance(placed.bMcd(t).inverse() * placed.bMo, paper.bMcd(t).inverse() * paper.bMo), 1e-12)
            << what << " at t = " << t;
        // The circle (30)-(31) relative to the object: its points and its direction of travel are the paper's.
        const vpHomogeneousMatrix oMcd = placed.bMo.inverse() * placed.bMcd(t),
                                  oMcd_paper = paper.bMo.inverse() * paper.bMcd(t);
        EXPECT_LT(rigidDistance(oMcd, oMcd_paper), 1e-12) << what << " at t = " << t;
        vpColVector v, a, v0, a0;
        placed.desiredCameraMotion(t, v, a);
        paper.desiredCameraMotion(t, v0, a0);
        EXPECT_LT((v - v0).frobeniusNorm() + (a - a0).frobeniusNorm(), 1e-12) << what << " at t = " << t;
        vpColVector s, sd, sdd, s0, sd0, sdd0;
        placed.desiredObjectTranslation(t, s, sd, sdd);
        paper.desiredObjectTranslation(t, s0, sd0, sdd0);
        EXPECT_LT((s - s0).frobeniusNorm() + (sd - sd0).frobeniusNorm(), 1e-9) << what << " at t = " << t;
      }
      if (paper.tracking) {
        // The circle turns with the placement: its displacement at mid-course is P's rotation of the paper's.
        const vpTranslationVector d = placed.bMcd(2.5).getTranslationVector() - placed.bMcd0.getTranslationVector(),
                                  d0 = paper.bMcd(2.5).getTranslationVector() - paper.bMcd0.getTranslationVector();
        EXPECT_LT((vpColVector(d) - P.getRotationMatrix() * vpColVector(d0)).frobeniusNorm(), 1e-12) << what;
      }
    }
  }
  EXPECT_LT(rigidDistance(placedScene("tracking-L2", Options()).bMcd(2.), makeScene("tracking-L2").bMcd(2.)), 1e-15);
}

// The placement of the section III scenes, when given, applies to Table I's scenes only; Table II's keep the other.
TEST(ScenarioRegistry, SectionIIIPlacementAppliesToTableIScenes)
{
  Options opt;
  opt.scene_placement = {0., 0.1, -0.2};
  opt.scene_placement_section_iii = {0.4, 0., 1.4, 180., 0., 90.};
  for (const char *name : {"fixed-L1", "fixed-ibvs", "tracking-L2", "large-rotation-90"})
    EXPECT_LT(rigidDistance(placedScene(name, opt).bMo,
                            scenePlacement(opt.scene_placement_section_iii) * makeScene(name).bMo),
              1e-12)
        << name;
  for (const char *name : {"real-L1", "real-L2"})
    EXPECT_LT(rigidDistance(placedScene(name, opt).bMo, scenePlacement(opt.scene_placement) * makeScene(name).bMo),
              1e-12)
        << name;
}

// A placement of neither 3 nor 6 values, or with a value not finite, is refused with the count or the value.
TEST(ScenarioRegistry, BadPlacementsAreRefused)
{
  auto refused = [](const std::vector<double> &p, int code, const std::string &part) {
    Options opt;
    opt.scene_placement = p;
    try {
      placedScene("fixed-L1", opt);
    } catch (const vpException &e) {
      EXPECT_EQ(e.getCode(), code);
      EXPECT_NE(std::string(e.getMessage()).find(part), std::string::npos) << e.getMessage();
      EXPECT_EQ(std::string(e.getMessage()).rfind("scenePlacement", 0), 0u) << e.getMessage();
      return;
    }
    ADD_FAILURE() << "placement of " << p.size() << " values accepted";
  };
  refused({0.2, 0.2}, vpException::dimensionError, "2 values");
  refused({0., 0., 0., 0., 0., 0., 0.}, vpException::dimensionError, "7 values");
  refused({0., 0., 0., 0., std::nan(""), 0.}, vpException::badValue, "value 5");
  refused({0., INFINITY, 0.}, vpException::badValue, "value 2 of the scene placement is inf");
  Options opt;
  opt.scene_placement_section_iii = {1., 2.};
  EXPECT_THROW(placedScene("fixed-L1", opt), vpException);
  EXPECT_NO_THROW(placedScene("real-L1", opt)); // the section III placement is not the section IV scenes'
}

// vpPaperScene::placed() takes only a rigid transform, and a refused one leaves the scene as it was.
TEST(ScenarioRegistry, PlacedRefusesATransformThatIsNotRigid)
{
  const Scene paper = makeScene("tracking-L1");
  vpHomogeneousMatrix scaled;
  scaled[0][0] = 1.01;
  vpHomogeneousMatrix mirrored;
  mirrored[2][2] = -1.;
  vpHomogeneousMatrix projective;
  projective[3][0] = 0.1;
  vpHomogeneousMatrix undefined;
  undefined[1][3] = std::nan("");
  for (const vpHomogeneousMatrix *M : {&scaled, &mirrored, &projective, &undefined}) {
    Scene s = paper;
    try {
      s = s.placed(*M);
      ADD_FAILURE() << "accepted:\n" << *M;
    } catch (const vpException &e) {
      EXPECT_EQ(e.getCode(), vpException::badValue);
      EXPECT_EQ(std::string(e.getMessage()).rfind("vpPaperScene::placed", 0), 0u) << e.getMessage();
    }
    EXPECT_LT(rigidDistance(s.bMo, paper.bMo) + rigidDistance(s.bMp, vpHomogeneousMatrix()), 1e-15);
  }
}
