// SPDX-License-Identifier: GPL-3.0-or-later
// sovs::dataPath() and its SOVS_DATA_PATH override, and vpArmDescription::gen3() against the model file.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <visp3/core/vpException.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>

#include "../../../sovs/test/sovsTestSupport.h"

namespace
{
// Sets SOVS_DATA_PATH for one test and restores what it was.
class DataPathOverride
{
public:
  explicit DataPathOverride(const char *value)
  {
    const char *before = std::getenv("SOVS_DATA_PATH");
    had = before != nullptr;
    if (had)
      old = before;
    if (value)
      setenv("SOVS_DATA_PATH", value, 1);
    else
      unsetenv("SOVS_DATA_PATH");
  }
  ~DataPathOverride()
  {
    if (had)
      setenv("SOVS_DATA_PATH", old.c_str(), 1);
    else
      unsetenv("SOVS_DATA_PATH");
  }

private:
  bool had = false;
  std::string old;
};
} // namespace

TEST(ArmDescription, DataPathDefaultsToTheBuildTimeFolder)
{
  const DataPathOverride none(nullptr);
  EXPECT_EQ(sovs::dataPath(), std::string(SOVS_DATA_DIR));
  const DataPathOverride empty("");
  EXPECT_EQ(sovs::dataPath(), std::string(SOVS_DATA_DIR));
}

TEST(ArmDescription, EnvironmentOverridesTheDataPath)
{
  const std::string folder = testing::TempDir() + "sovs-data-path-test";
  ::mkdir(folder.c_str(), 0755);
  const DataPathOverride here(folder.c_str());
  EXPECT_EQ(sovs::dataPath(), folder);
  EXPECT_EQ(vpArmDescription::gen3().model_file, folder + "/" + vpArmDescription::gen3ModelName());
  // The model is then looked for there: an empty folder has none, and the model's loader says so.
  EXPECT_TRUE(sovs_test::throwsWith<vpException>(
      [&] { vpMujocoArmModel model(vpArmDescription::gen3().model_file, vpArmDescription::gen3().camera_site); },
      vpException::ioError, {folder + "/" + vpArmDescription::gen3ModelName()}));
  ::rmdir(folder.c_str());
}

TEST(ArmDescription, AMissingFolderIsAClearError)
{
  const std::string missing = "/nonexistent/sovs-data";
  const DataPathOverride bad(missing.c_str());
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([] { sovs::dataPath(); }, vpException::ioError,
                                         {"sovs::dataPath", "SOVS_DATA_PATH", missing, "not a readable folder"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([] { vpArmDescription::gen3(); }, vpException::ioError, {missing}));
  // A file is not a folder either.
  const std::string file = std::string(SOVS_DATA_DIR) + "/" + vpArmDescription::gen3ModelName();
  const DataPathOverride not_a_folder(file.c_str());
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([] { sovs::dataPath(); }, vpException::ioError, {file}));
}

TEST(ArmDescription, Gen3NamesAreThoseOfTheModelFile)
{
  const DataPathOverride none(nullptr);
  const vpArmDescription gen3 = vpArmDescription::gen3();
  EXPECT_EQ(gen3.model_file, std::string(SOVS_DATA_DIR) + "/" + vpArmDescription::gen3ModelName());
  // Every name resolves in the file: the model loads with the camera site, the numeric and the keyframe exist.
  vpMujocoArmModel model(gen3.model_file, gen3.camera_site);
  ASSERT_EQ(model.nq(), 7u);
  const vpColVector hard = model.getNumeric(gen3.hard_velocity_limits);
  ASSERT_EQ(hard.size(), 7u);
  for (unsigned int i = 0; i < 7; ++i)
    EXPECT_GT(hard[i], 0.0) << "joint " << i;
  const vpColVector home = model.getKeyframe(gen3.home_keyframe);
  ASSERT_EQ(home.size(), 7u);
  for (unsigned int i = 0; i < 7; ++i) {
    EXPECT_GE(home[i], model.getJointLowerLimits()(i));
    EXPECT_LE(home[i], model.getJointUpperLimits()(i));
  }
  // The camera moves with the arm: the home posture puts it elsewhere than the zero posture.
  model.update(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7));
  const vpHomogeneousMatrix fMc_zero = model.get_fMc();
  model.update(home, vpColVector(7, 0.0));
  EXPECT_GT((model.get_fMc().getTranslationVector() - fMc_zero.getTranslationVector()).frobeniusNorm(), 0.01);
}
