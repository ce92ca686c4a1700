// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the robot_mujoco tests: the Gen3 model file and its home posture.
#ifndef gen3TestSupport_h
#define gen3TestSupport_h

#include <initializer_list>
#include <string>
#include <utility>

#include <visp3/core/vpColVector.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>

namespace gen3_test
{
inline std::string modelFile()
{
  return vpArmDescription::gen3().model_file;
}

// The home keyframe of the model file (menagerie's posture in front of the robot), where IK starts.
inline vpColVector homePosture()
{
  static const vpColVector home =
      vpMujocoArmModel(vpArmDescription::gen3()).getKeyframe(vpArmDescription::gen3().home_keyframe);
  return home;
}

// A vector of the Gen3's 7 joints, zero but for the (joint, value) entries given.
inline vpColVector joints(std::initializer_list<std::pair<unsigned int, double>> entries)
{
  vpColVector x(7, 0.0);
  for (const std::pair<unsigned int, double> &e : entries)
    x[e.first] = e.second;
  return x;
}
} // namespace gen3_test

#endif
