// SPDX-License-Identifier: GPL-3.0-or-later
/*
  Inverse kinematics of the Gen3 camera to the poses of the paper's Table I (simulation) and Table II (real robot).
*/
#include <cmath>
#include <string>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/sovs/vpPaperScene.h>

#include "../../../sovs/test/sovsTestSupport.h"
#include "gen3TestSupport.h"

namespace
{
const std::string arm_file = vpArmDescription::gen3().model_file;
const char *camera_site = vpArmDescription::gen3CameraSite();

struct PaperPose {
  const char *name;
  vpHomogeneousMatrix (*bMc)();
};

// The camera poses of Tables I and II, in the base frame.
const PaperPose paper_poses[] = {
    {"Table I initial", vpPaperScene::tableI_bMc0},
    {"Table I final", vpPaperScene::tableI_bMcd},
    {"Table II initial", vpPaperScene::tableII_bMc0},
    {"Table II final", vpPaperScene::tableII_bMcd},
};

} // namespace

class PaperPoseIk : public ::testing::TestWithParam<PaperPose>
{
};

// The brief's tolerance is 1e-6 m / 1e-6 rad; the solver stops at 1e-9, and the check re-evaluates the forward
// kinematics independently of the solver's own residual.
TEST_P(PaperPoseIk, ReachesThePoseInsideTheJointLimits)
{
  const PaperPose &p = GetParam();
  vpMujocoArmModel model(arm_file, camera_site);
  const vpHomogeneousMatrix fMc_des = p.bMc();
  const vpColVector q = model.inverseKinematics(fMc_des, gen3_test::homePosture());
  const Eigen::Map<const Eigen::VectorXd> q_e(q.data, 7);
  const vpHomogeneousMatrix cMcd = model.computeCameraPose(q_e).inverse() * fMc_des;
  const double err_t = cMcd.getTranslationVector().frobeniusNorm();
  const double err_r = vpThetaUVector(cMcd.getRotationMatrix()).getTheta();
  EXPECT_LT(err_t, 1e-6);
  EXPECT_LT(err_r, 1e-6);
  for (unsigned int i = 0; i < 7; ++i) {
    EXPECT_GE(q[i], model.getJointLowerLimits()(i)) << "joint " << i + 1;
    EXPECT_LE(q[i], model.getJointUpperLimits()(i)) << "joint " << i + 1;
  }
  std::cout << p.name << ": q (deg) =";
  for (unsigned int i = 0; i < 7; ++i) {
    std::cout << " " << vpMath::deg(q[i]);
  }
  std::cout << "  residual " << err_t << " m, " << err_r << " rad" << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperPoseIk, ::testing::ValuesIn(paper_poses));

namespace
{
double smallestSingularValue(vpMujocoArmModel &model, const vpColVector &q)
{
  vpArmModel::Matrix6X J(6, 7);
  model.computeCameraPose(Eigen::Map<const Eigen::VectorXd>(q.data, 7), &J);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  return svd.singularValues()(5);
}
} // namespace

// With candidates > 1 the search returns the best-conditioned of the postures it found: it reaches the pose as
// well, and its smallest singular value is at least that of the first solution (the home start's).
TEST_P(PaperPoseIk, CandidatesGiveTheBestConditionedPosture)
{
  const PaperPose &p = GetParam();
  vpMujocoArmModel model(arm_file, camera_site);
  const vpHomogeneousMatrix fMc_des = p.bMc();
  const vpColVector q_first = model.inverseKinematics(fMc_des, gen3_test::homePosture());
  vpMujocoArmModel::IkParameters params;
  params.candidates = 20;
  const vpColVector q_best = model.inverseKinematics(fMc_des, gen3_test::homePosture(), params);
  const vpHomogeneousMatrix cMcd =
      model.computeCameraPose(Eigen::Map<const Eigen::VectorXd>(q_best.data, 7)).inverse() * fMc_des;
  EXPECT_LT(cMcd.getTranslationVector().frobeniusNorm(), 1e-6);
  EXPECT_LT(vpThetaUVector(cMcd.getRotationMatrix()).getTheta(), 1e-6);
  const double s_first = smallestSingularValue(model, q_first), s_best = smallestSingularValue(model, q_best);
  std::cout << p.name << ": smallest singular value " << s_first << " (first solution), " << s_best << " (best of 20)"
            << std::endl;
  EXPECT_GE(s_best, s_first - 1e-12);
  // The same parameters give the same posture.
  const vpColVector q_again = model.inverseKinematics(fMc_des, gen3_test::homePosture(), params);
  EXPECT_EQ((q_again - q_best).frobeniusNorm(), 0.0);
}

TEST(vpMujocoArmModelIk, UnreachablePoseThrowsWithTheResidual)
{
  vpMujocoArmModel model(arm_file, camera_site);
  vpMujocoArmModel::IkParameters params;
  params.restarts = 5;
  const vpHomogeneousMatrix far_away(vpTranslationVector(2.0, 0.0, 0.5), vpRotationMatrix());
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([&] { model.inverseKinematics(far_away, gen3_test::homePosture(), params); },
                                         vpException::fatalError, {"best residual"}));
  EXPECT_THROW(model.inverseKinematics(far_away, vpColVector(6, 0.0)), vpException);
}
