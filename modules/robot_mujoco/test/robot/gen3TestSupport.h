// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the robot_mujoco tests: the Gen3 model file and its home posture.
#ifndef gen3TestSupport_h
#define gen3TestSupport_h

#include <string>

#include <visp3/core/vpColVector.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>

namespace gen3_test
{
inline std::string modelFile()
{
  return std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
}

// The "home" keyframe of the model file (menagerie's posture in front of the robot), where IK starts.
inline vpColVector homePosture()
{
  static const vpColVector home = vpMujocoArmModel(modelFile(), "camera_color_optical").getKeyframe("home");
  return home;
}
} // namespace gen3_test

#endif
