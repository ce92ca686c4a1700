// SPDX-License-Identifier: GPL-3.0-or-later
// Through the installed headers and libraries: a second-order PBVS step (prints the first acceleration command), a
// user's feature overriding error() gives the same error in vpServo and vpServoSecondOrder, the tag pose estimator
// refuses a bad id, and the simulated Gen3 is driven as a plain ViSP robot.
#include <cmath>
#include <iostream>
#include <string>
#include <type_traits>

#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>
#include <visp3/tag_pose/vpTagPoseEstimator.h>
#include <visp3/vs/vpServo.h>

namespace
{
// A user's feature whose error() is not s - s*: the translation error weighted per component.
class WeightedTranslation : public vpFeatureTranslationSecondOrder
{
public:
  WeightedTranslation() : vpFeatureTranslationSecondOrder(vpFeatureTranslationSecondOrder::cdMc) {}
  vpColVector error(const vpBasicFeature &s_star, unsigned int select = FEATURE_ALL) override
  {
    vpColVector e = vpBasicFeature::error(s_star, select);
    for (unsigned int i = 0; i < e.size(); ++i)
      e[i] *= 2. + i;
    return e;
  }
};

// Both tasks take e from the features' error(s*, select), as vpServo::computeError() does.
bool sameErrorInBothTasks(const vpHomogeneousMatrix &cdMc)
{
  WeightedTranslation t, t_star;
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc), q_star(vpFeatureQuaternion::cdRc);
  t.buildFrom(cdMc);
  t_star.buildFrom(vpHomogeneousMatrix());
  q.buildFrom(cdMc);
  q_star.buildFrom(vpHomogeneousMatrix());
  const unsigned int select = vpFeatureTranslationSecondOrder::selectTx() | vpFeatureTranslationSecondOrder::selectTz();
  vpServo fo;
  fo.setServo(vpServo::EYEINHAND_CAMERA);
  fo.setLambda(1.);
  fo.addFeature(t, t_star, select);
  fo.addFeature(q, q_star);
  fo.computeControlLaw();
  vpServoSecondOrder so;
  so.addFeature(t, t_star, select);
  so.addFeature(q, q_star);
  so.setGains(11.56, 6.8);
  so.computeControlLaw(vpColVector(6, 0.));
  const vpColVector e_fo = fo.getError(), e_so = so.getError();
  // Tz is the second selected component: the override weighs it by 3.
  const double tz = cdMc.getTranslationVector()[2];
  if (e_fo.size() != 5 || e_so.size() != 5 || (e_fo - e_so).frobeniusNorm() > 1e-15 ||
      std::fabs(e_so[1] - 3. * tz) > 1e-15) {
    std::cerr << "the overriding error() was not used alike: vpServo e = " << e_fo.t()
              << ", vpServoSecondOrder e = " << e_so.t() << std::endl;
    return false;
  }
  return true;
}
} // namespace

int main()
{
  vpHomogeneousMatrix cdMc(0.1, -0.2, 0.3, 0.2, -0.1, 0.4);
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  t.buildFrom(cdMc);
  q.buildFrom(cdMc);
  vpServoSecondOrder task;
  task.addFeature(t);
  task.addFeature(q);
  task.setGains(11.56, 6.8);
  const vpColVector a = task.computeControlLaw(vpColVector(6, 0.));
  std::cout << "a = " << a.t() << std::endl;
  // At rest, a = -kp L^-1 e: its linear part is -kp c*Rc^T c*t_c.
  const vpColVector expected = -11.56 * (cdMc.getRotationMatrix().t() * vpColVector(cdMc.getTranslationVector()));
  for (unsigned int i = 0; i < 3; ++i)
    if (std::fabs(a[i] - expected[i]) > 1e-9) {
      std::cerr << "unexpected acceleration component " << i << ": " << a[i] << " instead of " << expected[i]
                << std::endl;
      return 1;
    }

  if (!sameErrorInBothTasks(cdMc))
    return 1;

  // The tag pose estimator of its own module: a tag36h11 id beyond 586 is a bad value.
  try {
    vpTagPoseEstimator estimator(0.06, 587, vpCameraParameters(600., 600., 320., 240.));
    std::cerr << "vpTagPoseEstimator took the tag id 587" << std::endl;
    return 1;
  } catch (const vpException &e) {
    if (e.getCode() != vpException::badValue) {
      std::cerr << "vpTagPoseEstimator refused the tag id 587 with code " << e.getCode() << std::endl;
      return 1;
    }
  }

  // The installed model file, found from the package's data folder.
  static_assert(std::is_base_of<vpRobot, vpSimulatorMujocoArm>::value, "vpSimulatorMujocoArm must be a vpRobot");
  vpSimulatorMujocoArm arm(vpArmDescription::gen3());
  arm.setPosition(vpRobot::JOINT_STATE, arm.getModel().getKeyframe(vpArmDescription::gen3().home_keyframe));
  vpRobot &robot = arm;
  arm.setSamplingTime(0.1);
  vpColVector v(6, 0.);
  v[2] = 0.05;
  robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  vpColVector d;
  robot.getDisplacement(vpRobot::JOINT_STATE, d);
  if (robot.getRobotState() != vpRobot::STATE_VELOCITY_CONTROL || d.frobeniusNorm() <= 0.) {
    std::cerr << "the arm did not move as a vpRobot in velocity control" << std::endl;
    return 1;
  }
  return 0;
}
