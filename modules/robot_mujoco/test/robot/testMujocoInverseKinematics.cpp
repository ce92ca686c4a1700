/*
  Inverse kinematics of the Gen3 camera to the poses of the paper's Table I (simulation) and Table II (real robot).
*/
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRzyxVector.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>

#include "gen3TestSupport.h"

namespace
{
const std::string arm_file = std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
const char *camera_site = "camera_color_optical";

struct PaperPose {
  const char *name;
  double x, y, z, theta_x, theta_y, theta_z; // m, deg
};

// Camera poses in the base frame, R = Rz(theta_z) Ry(theta_y) Rx(theta_x).
const PaperPose paper_poses[] = {
    {"Table I initial", -0.406, 0.206, 0.700, -15.0, 0.0, -50.0},
    {"Table I final", 0.106, 0.006, 1.000, 0.0, 15.0, 20.0},
    {"Table II initial", 0.426, -0.180, 0.189, 156.0, -21.0, 149.0},
    {"Table II final", 0.372, 0.183, 0.340, 180.0, 0.0, 90.0},
};

vpHomogeneousMatrix toPose(const PaperPose &p)
{
  const vpRzyxVector rzyx(vpMath::rad(p.theta_z), vpMath::rad(p.theta_y), vpMath::rad(p.theta_x));
  return vpHomogeneousMatrix(vpTranslationVector(p.x, p.y, p.z), vpRotationMatrix(rzyx));
}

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
  const vpHomogeneousMatrix fMc_des = toPose(p);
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

TEST(vpMujocoArmModelIk, UnreachablePoseThrowsWithTheResidual)
{
  vpMujocoArmModel model(arm_file, camera_site);
  vpMujocoArmModel::IkParameters params;
  params.restarts = 5;
  const vpHomogeneousMatrix far_away(vpTranslationVector(2.0, 0.0, 0.5), vpRotationMatrix());
  try {
    model.inverseKinematics(far_away, gen3_test::homePosture(), params);
    FAIL() << "a pose 2 m away must not be reached";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::fatalError);
    EXPECT_NE(std::string(e.getMessage()).find("best residual"), std::string::npos) << e.getMessage();
  }
  EXPECT_THROW(model.inverseKinematics(far_away, vpColVector(6, 0.0)), vpException);
}
