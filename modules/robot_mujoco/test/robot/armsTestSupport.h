// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the robot_mujoco tests that run on every arm of the data folder: the parameter list, its names and the
// fixtures.
#ifndef armsTestSupport_h
#define armsTestSupport_h

#include <string>

#include <gtest/gtest.h>

#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

namespace arms_test
{
//! The arms of vpArmDescription::names(), as the values of a parametrised test.
inline ::testing::internal::ParamGenerator<std::string> everyArm()
{
  return ::testing::ValuesIn(vpArmDescription::names());
}

//! The test's name suffix: the arm's name.
inline std::string armName(const ::testing::TestParamInfo<std::string> &info)
{
  return info.param;
}

//! The fixture of a test run on every arm: \e arm, the description of the arm the parameter names. A test file names
//! its suite through an alias: `using EveryArm = arms_test::ArmTest;`.
class ArmTest : public ::testing::TestWithParam<std::string>
{
protected:
  const vpArmDescription arm = vpArmDescription::named(GetParam());
};

//! The fixture of a test of the plant on every arm: the arm's description, its model and its plant.
class ArmPlantTest : public ArmTest
{
protected:
  vpMujocoArmModel model{arm};
  vpSimulatorMujocoArm plant{arm};
};
} // namespace arms_test

#endif
