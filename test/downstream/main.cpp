// Through the installed headers and libraries: a second-order PBVS step (prints the first acceleration command),
// and the simulated Gen3 driven as a plain ViSP robot.
#include <iostream>
#include <string>
#include <type_traits>

#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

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

  // The installed model file, found from the package's data folder.
  static_assert(std::is_base_of<vpRobot, vpSimulatorMujocoArm>::value, "vpSimulatorMujocoArm must be a vpRobot");
  vpSimulatorMujocoArm arm(std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml", "camera_color_optical");
  arm.setPosition(vpRobot::JOINT_STATE, arm.getModel().getKeyframe("home"));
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
