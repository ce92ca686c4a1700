// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the torque-level Gen3 tests (testGen3SecondOrderPD, testGen3Soak): the paper's Table I scene and the
// plant settings of the study, read from vpPaperScene and the model file.
#ifndef gen3PaperScene_h
#define gen3PaperScene_h

#include <string>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/sovs/vpPaperScene.h>

namespace gen3_paper
{
const std::string arm_file = vpArmDescription::gen3().model_file;
const char *const camera_site = vpArmDescription::gen3CameraSite();

// Table I: the object, the camera start and the desired camera pose.
inline vpHomogeneousMatrix bMo()
{
  return vpPaperScene::tableI_bMo();
}
inline vpHomogeneousMatrix bMc0()
{
  return vpPaperScene::tableI_bMc0();
}
inline vpHomogeneousMatrix bMcd()
{
  return vpPaperScene::tableI_bMcd();
}

// Gen3 User Guide hard limits (the model file's sovs_velocity_limit_hard): the URDF's nominal 80 / 70 deg/s would clip
// the Table I motion at the paper's gains (500-700 clamped steps, 14-25 % off the closed form), and the tests would
// measure the clamp, not the law.
inline vpColVector hardSpeedLimits()
{
  return vpMujocoArmModel(arm_file, camera_site).getNumeric(vpArmDescription::gen3().hard_velocity_limits);
}

// The model file's "home" keyframe, where inverse kinematics starts.
inline vpColVector ikGuess()
{
  return vpMujocoArmModel(arm_file, camera_site).getKeyframe(vpArmDescription::gen3().home_keyframe);
}
} // namespace gen3_paper

#endif
