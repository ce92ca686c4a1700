// SPDX-License-Identifier: GPL-3.0-or-later
// sovs::dataPath() and its SOVS_DATA_PATH override, vpArmDescription::gen3() against the model file, and
// vpArmDescription::fromFile() on the arms of the data folder and on small MJCF files written here: what it reads,
// the defaults it records, and the error of each missing or unsupported element.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <visp3/core/vpException.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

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

// The parts of a small MJCF arm: two hinges from the root body "base" to the site "tool_camera", and a gripper
// finger (a slide joint on a branch of its own) that is not the arm's. Each test swaps in what it needs.
struct SmallArm {
  std::string custom = "<numeric name=\"sovs_velocity_limit\" data=\"1 2\"/>"
                       "<numeric name=\"sovs_velocity_limit_hard\" data=\"3 4\"/>";
  std::string sites = "<site name=\"tool_camera\" pos=\"0 0 0.3\"/><site name=\"tcp\" pos=\"0 0 0.35\"/>";
  std::string keyframe = "<key name=\"home\" qpos=\"0.1 0.2 0.01\"/>";
  std::string actuators = "<motor name=\"m1\" joint=\"j1\" ctrlrange=\"-10 10\"/>"
                          "<motor name=\"m2\" joint=\"j2\" gear=\"2\" ctrlrange=\"-5 5\" forcerange=\"-4 4\"/>"
                          "<position name=\"finger_servo\" joint=\"finger\" kp=\"50\"/>";
  std::string joint_default = "damping=\"0.5\" frictionloss=\"0.25\"";

  std::string xml() const
  {
    return "<mujoco model=\"small\"><compiler angle=\"radian\" autolimits=\"true\"/>"
           "<option><flag contact=\"disable\"/></option><custom>" +
           custom + "</custom><default><joint " + joint_default +
           "/></default><worldbody><body name=\"base\"><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 "
           "0.01\"/><body name=\"link1\" pos=\"0 0 0.1\"><joint name=\"j1\" axis=\"0 0 1\"/><inertial pos=\"0 0 "
           "0.1\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/><body name=\"finger_link\" pos=\"0.05 0 0\"><joint "
           "name=\"finger\" type=\"slide\" axis=\"1 0 0\" range=\"0 0.04\"/><inertial pos=\"0 0 0\" mass=\"0.1\" "
           "diaginertia=\"0.001 0.001 0.001\"/></body><body name=\"link2\" pos=\"0 0 0.2\"><joint name=\"j2\" "
           "axis=\"0 1 0\" range=\"-2 2\"/><inertial pos=\"0 0 0.1\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>" +
           sites + "</body></body></body></worldbody><keyframe>" + keyframe + "</keyframe><actuator>" + actuators +
           "</actuator></mujoco>";
  }
  // Writes the file into the test's temporary folder and returns its path.
  std::string write(const std::string &name) const
  {
    const std::string path = testing::TempDir() + "sovs-arm-" + name + ".xml";
    std::ofstream(path) << xml();
    return path;
  }
  // Success if vpArmDescription::fromFile() (with \e camera_site unless empty) refuses the file written as \e name
  // with \e code, its message naming the function, the file and each of \e parts.
  ::testing::AssertionResult refused(const std::string &name, int code, std::vector<std::string> parts,
                                     const std::string &camera_site = "") const
  {
    const std::string path = write(name);
    parts.insert(parts.begin(), {"vpArmDescription::fromFile", path});
    return sovs_test::throwsWith<vpException>([&] { vpArmDescription::fromFile(path, camera_site); }, code, parts);
  }
};

bool hasDefault(const vpArmDescription &arm, const std::string &part)
{
  for (const std::string &d : arm.defaults_taken)
    if (d.find(part) != std::string::npos)
      return true;
  return false;
}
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

// The Gen3's description from its file gives exactly the names that gen3() gives without reading it, and the file's
// figures: the programs that still take gen3() and those that read the file see the same arm.
TEST(ArmDescription, Gen3FromTheFileIsGen3)
{
  const DataPathOverride none(nullptr);
  const vpArmDescription names = vpArmDescription::gen3();
  const vpArmDescription arm = vpArmDescription::named("gen3");
  EXPECT_EQ(arm.model_file, names.model_file);
  EXPECT_EQ(arm.camera_site, names.camera_site);
  EXPECT_EQ(arm.hard_velocity_limits, names.hard_velocity_limits);
  EXPECT_EQ(arm.home_keyframe, names.home_keyframe);
  EXPECT_EQ(arm.base_body, "base_link");
  ASSERT_EQ(arm.nq(), 7u);
  vpMujocoArmModel model(names);
  for (unsigned int i = 0; i < 7; ++i) {
    EXPECT_EQ(arm.joints[i], "joint_" + std::to_string(i + 1));
    EXPECT_EQ(arm.joints[i], model.getJointName(i));
    EXPECT_EQ(arm.home[i], model.getKeyframe(names.home_keyframe)[i]);
    EXPECT_EQ(arm.hard_speed_limits[i], model.getNumeric(names.hard_velocity_limits)[i]);
    EXPECT_EQ(arm.nominal_speed_limits[i], model.getVelocityLimits()(i));
    EXPECT_EQ(arm.torque_limits[i], model.getTorqueLimits()(i));
    EXPECT_EQ(arm.viscous_friction[i], model.getViscousFriction()(i));
    EXPECT_EQ(arm.coulomb_friction[i], model.getCoulombFriction()(i));
  }
  EXPECT_EQ(arm.torque_limits[0], 105.0);
  EXPECT_EQ(arm.torque_limits[6], 52.0);
  // The Gen3's file carries no higher-order limits and no camera text: the defaults say so.
  EXPECT_EQ(arm.acceleration_limits.size(), 0u);
  EXPECT_TRUE(hasDefault(arm, "sovs_acceleration_limit"));
  EXPECT_TRUE(hasDefault(arm, "the only site whose name contains \"camera\""));
  EXPECT_FALSE(hasDefault(arm, "home posture"));
  EXPECT_FALSE(hasDefault(arm, "speed limits"));
}

TEST(ArmDescription, ReadsTheSmallArm)
{
  const std::string file = SmallArm().write("complete");
  const vpArmDescription arm = vpArmDescription::fromFile(file);
  EXPECT_EQ(arm.model_file, file);
  EXPECT_EQ(arm.camera_site, "tool_camera");
  EXPECT_EQ(arm.base_body, "base");
  // The finger is on a branch of its own: not an arm joint, and its position servo is left alone.
  ASSERT_EQ(arm.nq(), 2u);
  EXPECT_EQ(arm.joints[0], "j1");
  EXPECT_EQ(arm.joints[1], "j2");
  EXPECT_EQ(arm.home_keyframe, "home");
  EXPECT_DOUBLE_EQ(arm.home[0], 0.1);
  EXPECT_DOUBLE_EQ(arm.home[1], 0.01); // the keyframe's third value: j2 comes after the finger in qpos
  EXPECT_EQ(arm.velocityLimits("nominal")[1], 2.0);
  EXPECT_EQ(arm.velocityLimits("hard")[0], 3.0);
  EXPECT_FALSE(std::isfinite(arm.velocityLimits("none")[0]));
  EXPECT_EQ(arm.hard_velocity_limits, "sovs_velocity_limit_hard");
  // Motor 1: 10 N m. Motor 2: gear 2 times min(5, force range 4).
  EXPECT_DOUBLE_EQ(arm.torque_limits[0], 10.0);
  EXPECT_DOUBLE_EQ(arm.torque_limits[1], 8.0);
  EXPECT_DOUBLE_EQ(arm.viscous_friction[1], 0.5);
  EXPECT_DOUBLE_EQ(arm.coulomb_friction[0], 0.25);
  // The model and the plant take the same two joints and torque limits.
  vpSimulatorMujocoArm plant(arm);
  ASSERT_EQ(plant.nq(), 2u);
  EXPECT_DOUBLE_EQ(plant.getTorqueLimits()[1], 8.0);
  EXPECT_EQ(plant.getModel().getJointName(1), "j2");
  plant.setJointPositions(arm.home);
  EXPECT_DOUBLE_EQ(plant.getJointPositions()[1], 0.01);
}

TEST(ArmDescription, HigherOrderLimitsAndCustomTexts)
{
  SmallArm small;
  small.custom += "<numeric name=\"sovs_acceleration_limit\" data=\"15 7.5\"/>"
                  "<numeric name=\"sovs_jerk_limit\" data=\"7500 3750\"/>"
                  "<numeric name=\"sovs_torque_rate_limit\" data=\"1000 1000\"/>"
                  "<numeric name=\"sovs_scene_placement\" data=\"0 0 -0.5\"/>"
                  "<numeric name=\"sovs_posture_range_margin\" data=\"0.1\"/>"
                  "<text name=\"sovs_display_name\" data=\"Small arm\"/>"
                  "<text name=\"sovs_camera_site\" data=\"tcp\"/><text name=\"sovs_home_keyframe\" data=\"ready\"/>";
  small.keyframe += "<key name=\"ready\" qpos=\"0.5 0 -0.5\"/>";
  const vpArmDescription arm = vpArmDescription::fromFile(small.write("texts"));
  EXPECT_EQ(arm.camera_site, "tcp");
  EXPECT_EQ(arm.home_keyframe, "ready");
  EXPECT_EQ(arm.display_name, "Small arm");
  EXPECT_DOUBLE_EQ(arm.home[1], -0.5);
  EXPECT_DOUBLE_EQ(arm.acceleration_limits[1], 7.5);
  EXPECT_DOUBLE_EQ(arm.jerk_limits[0], 7500.0);
  EXPECT_DOUBLE_EQ(arm.torque_rate_limits[1], 1000.0);
  EXPECT_FALSE(hasDefault(arm, "sovs_"));
  // The argument names the site over the file's text.
  EXPECT_EQ(vpArmDescription::fromFile(small.write("texts"), "tool_camera").camera_site, "tool_camera");
}

// A file with no sovs-specific element still describes an arm: every default taken is recorded.
TEST(ArmDescription, AFileWithoutSovsElementsTakesTheDefaults)
{
  SmallArm plain;
  plain.custom = "";
  plain.keyframe = "";
  plain.actuators = "";
  plain.joint_default = "";
  const vpArmDescription arm = vpArmDescription::fromFile(plain.write("plain"));
  EXPECT_TRUE(arm.home_keyframe.empty());
  EXPECT_TRUE(arm.hard_velocity_limits.empty());
  EXPECT_EQ(arm.home[0], 0.0);
  EXPECT_FALSE(std::isfinite(arm.torque_limits[0]));
  for (const char *part : {"camera site \"tool_camera\"", "speed limits: none", "home posture: the file's qpos0",
                           "torque limits: none on j1, j2", "sovs_jerk_limit: none", "friction: none"})
    EXPECT_TRUE(hasDefault(arm, part)) << part;
  EXPECT_EQ(arm.defaults_taken.size(), 11u);
  EXPECT_TRUE(hasDefault(arm, "display name: the file's name"));
  EXPECT_EQ(arm.display_name, "sovs-arm-plain.xml");
  EXPECT_TRUE(hasDefault(arm, "scene placement: none"));
}

TEST(ArmDescription, ScenePlacementIsReadAndChecked)
{
  SmallArm placed;
  placed.custom = "<numeric name=\"sovs_scene_placement\" data=\"0.25 -0.5 0.125\"/>";
  const vpArmDescription arm = vpArmDescription::fromFile(placed.write("placed"));
  ASSERT_EQ(arm.scene_placement.size(), 6u);
  EXPECT_EQ(arm.scene_placement[0], 0.25);
  EXPECT_EQ(arm.scene_placement[1], -0.5);
  EXPECT_EQ(arm.scene_placement[2], 0.125);
  EXPECT_EQ(arm.scene_placement[3] * arm.scene_placement[3] + arm.scene_placement[4] * arm.scene_placement[4] +
                arm.scene_placement[5] * arm.scene_placement[5],
            0.);
  EXPECT_EQ((arm.scene_placement_section_iii - arm.scene_placement).frobeniusNorm(), 0.);
  EXPECT_FALSE(hasDefault(arm, "scene placement"));
  // Six values: the rotation too; the section III placement read on its own.
  SmallArm rotated;
  rotated.custom = "<numeric name=\"sovs_scene_placement\" data=\"0.25 -0.5 0.125 10 -20 30\"/>"
                   "<numeric name=\"sovs_scene_placement_section_iii\" data=\"0.4 0 1.4 180 0 90\"/>";
  const vpArmDescription turned = vpArmDescription::fromFile(rotated.write("placed-rotated"));
  ASSERT_EQ(turned.scene_placement.size(), 6u);
  EXPECT_EQ(turned.scene_placement[4], -20.);
  EXPECT_EQ(turned.scene_placement[5], 30.);
  ASSERT_EQ(turned.scene_placement_section_iii.size(), 6u);
  EXPECT_EQ(turned.scene_placement_section_iii[2], 1.4);
  EXPECT_EQ(turned.scene_placement_section_iii[3], 180.);
  SmallArm two;
  two.custom = "<numeric name=\"sovs_scene_placement\" data=\"0.25 -0.5\"/>";
  EXPECT_TRUE(
      two.refused("placement-two", vpException::dimensionError,
                  {"sovs_scene_placement", "2 values", "x y z (m)", "rx ry rz (deg)", "sovs-arm-placement-two"}));
  SmallArm seven;
  seven.custom = "<numeric name=\"sovs_scene_placement_section_iii\" data=\"0 0 0 0 0 0 1\"/>";
  EXPECT_TRUE(seven.refused("placement-seven", vpException::dimensionError,
                            {"sovs_scene_placement_section_iii", "7 values", "sovs-arm-placement-seven"}));
  SmallArm undefined;
  undefined.custom = "<numeric name=\"sovs_scene_placement_section_iii\" data=\"0 0 0 0 nan 0\"/>";
  EXPECT_TRUE(undefined.refused("placement-nan", vpException::badValue,
                                {"sovs_scene_placement_section_iii", "nan (value 5)", "sovs-arm-placement-nan"}));
}

// The posture range margin: read from the file, 0 (a default taken) without it, refused outside [0, 0.5) or with
// more than one value.
TEST(ArmDescription, PostureRangeMarginIsReadAndChecked)
{
  SmallArm kept;
  kept.custom = "<numeric name=\"sovs_posture_range_margin\" data=\"0.15\"/>";
  const vpArmDescription arm = vpArmDescription::fromFile(kept.write("posture-margin"));
  EXPECT_EQ(arm.posture_range_margin, 0.15);
  EXPECT_FALSE(hasDefault(arm, "posture range margin"));
  SmallArm plain;
  plain.custom = "";
  const vpArmDescription none = vpArmDescription::fromFile(plain.write("posture-margin-none"));
  EXPECT_EQ(none.posture_range_margin, 0.);
  EXPECT_TRUE(hasDefault(none, "posture range margin: 0"));
  for (const char *data : {"0.5", "-0.1", "0.1 0.2"}) {
    SmallArm bad;
    bad.custom = std::string("<numeric name=\"sovs_posture_range_margin\" data=\"") + data + "\"/>";
    const std::string file = bad.write("posture-margin-bad");
    EXPECT_TRUE(sovs_test::throwsWith<vpException>(
        [&] { vpArmDescription::fromFile(file); }, vpException::badValue,
        {"vpArmDescription::fromFile", file, "sovs_posture_range_margin", "[0, 0.5)"}))
        << data;
  }
}

TEST(ArmDescription, AMissingCameraSiteSaysHowToName)
{
  // Each file by its sites (or its camera text), the camera site asked for, and what the message must say.
  struct Refused {
    const char *name, *sites, *custom, *camera_site;
    std::vector<std::string> parts;
  };
  const char *tcp_only = "<site name=\"tcp\" pos=\"0 0 0.35\"/>";
  const char *two_cameras = "<site name=\"camera_left\"/><site name=\"camera_right\"/>";
  const SmallArm plain;
  const std::vector<Refused> cases = {
      {"no-camera", tcp_only, nullptr, "", {"0 sites", "--camera-site NAME", "<text name=\"sovs_camera_site\""}},
      {"two-cameras", two_cameras, nullptr, "", {"2 sites", "camera_left, camera_right", "--camera-site"}},
      {"two-cameras",
       two_cameras,
       nullptr,
       "camera_middle",
       {"no site \"camera_middle\"", "camera_left, camera_right"}},
      {"wrong-camera-text",
       nullptr,
       "<text name=\"sovs_camera_site\" data=\"lens\"/>",
       "",
       {"sovs_camera_site", "\"lens\"", "--camera-site NAME"}}};
  for (const Refused &c : cases) {
    SmallArm arm;
    arm.sites = c.sites ? c.sites : plain.sites;
    arm.custom = c.custom ? c.custom : plain.custom;
    EXPECT_TRUE(arm.refused(c.name, vpException::badValue, c.parts, c.camera_site)) << c.name << " " << c.camera_site;
  }
  // A camera on the world body does not move with the arm.
  SmallArm fixed;
  fixed.sites = "";
  const std::string xml = fixed.xml();
  const std::string world_site =
      xml.substr(0, xml.find("</worldbody>")) + "<site name=\"camera_world\"/>" + xml.substr(xml.find("</worldbody>"));
  const std::string file4 = testing::TempDir() + "sovs-arm-world-camera.xml";
  std::ofstream(file4) << world_site;
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { vpArmDescription::fromFile(file4); }, vpException::badValue,
                                                 {file4, "camera_world", "fixed to the world body"}));
}

TEST(ArmDescription, AMissingLimitSetSaysHowToAddIt)
{
  SmallArm nominal_only;
  nominal_only.custom = "<numeric name=\"sovs_velocity_limit\" data=\"1 2\"/>";
  const std::string file = nominal_only.write("nominal-only");
  const vpArmDescription arm = vpArmDescription::fromFile(file);
  // The programs' default, the hard set, falls back to the nominal one, and the description records it.
  EXPECT_TRUE(hasDefault(arm, "hard speed limits: the nominal set sovs_velocity_limit (no custom numeric "
                              "sovs_velocity_limit_hard)"));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.velocityLimits("hard"); }, vpException::badValue,
                                                 {"vpArmDescription::velocityLimits", file, "\"hard\"",
                                                  "<numeric name=\"sovs_velocity_limit_hard\"",
                                                  "(nominal, none; --velocity-limits"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { arm.velocityLimits("fast"); }, vpException::badValue,
                                                 {"unknown speed-limit set \"fast\""}));
  // The model's own lookup of a missing numeric names the file and the fix too.
  vpMujocoArmModel model(arm);
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { model.getNumeric("sovs_velocity_limit_hard"); },
                                                 vpException::badValue,
                                                 {file, "<custom><numeric name=\"sovs_velocity_limit_hard\""}));
  // A limit numeric must have one value per arm joint (the finger is not one).
  SmallArm three;
  three.custom = "<numeric name=\"sovs_jerk_limit\" data=\"1 2 3\"/>";
  EXPECT_TRUE(three.refused("three-values", vpException::dimensionError, {"sovs_jerk_limit", "3 values", "2 joints"}));
}

TEST(ArmDescription, AMissingKeyframeSaysHowToAddIt)
{
  SmallArm small;
  small.custom = "<text name=\"sovs_home_keyframe\" data=\"ready\"/>";
  EXPECT_TRUE(small.refused("missing-keyframe", vpException::badValue,
                            {"sovs_home_keyframe", "\"ready\"", "<keyframe><key name=\"ready\""}));
  small.custom = "";
  small.keyframe = "";
  const std::string file2 = small.write("no-keyframe");
  vpMujocoArmModel model(file2, "tool_camera");
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { model.getKeyframe("home"); }, vpException::badValue,
                                                 {"vpMujocoArmModel::getKeyframe", file2, "<key name=\"home\""}));
}

TEST(ArmDescription, ServoActuatorsAreRefused)
{
  SmallArm position;
  position.actuators = "<position name=\"servo_1\" joint=\"j1\" kp=\"100\" ctrlrange=\"-3 3\"/>";
  const std::string file = position.write("position-servo");
  for (const char *where : {"vpArmDescription::fromFile", "vpMujocoArmModel"}) {
    EXPECT_TRUE(sovs_test::throwsWith<vpException>(
        [&] {
          if (std::string(where) == "vpMujocoArmModel")
            vpMujocoArmModel model(file, "tool_camera");
          else
            vpArmDescription::fromFile(file);
        },
        vpException::badValue,
        {where, file, "\"servo_1\"", "\"j1\"", "position servo (<position>)", "<motor joint=\"j1\""}));
  }
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { vpSimulatorMujocoArm plant(file, "tool_camera"); },
                                                 vpException::badValue, {file, "servo_1"}));
  SmallArm velocity;
  velocity.actuators = "<velocity name=\"servo_2\" joint=\"j2\" kv=\"10\"/>";
  EXPECT_TRUE(velocity.refused("velocity-servo", vpException::badValue,
                               {"\"servo_2\"", "velocity servo (<velocity>)", "<motor"}));
}

TEST(ArmDescription, NamesAndRobotOption)
{
  const DataPathOverride none(nullptr);
  EXPECT_EQ(vpArmDescription::names(), (std::vector<std::string>{"gen3", "ur5e", "panda"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([] { vpArmDescription::named("ur10"); }, vpException::badValue,
                                                 {"vpArmDescription::named", "\"ur10\"", "gen3, ur5e, panda"}));
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([] { vpArmDescription::fromRobotOption("/nonexistent/arm.xml"); },
                                                 vpException::badValue,
                                                 {"/nonexistent/arm.xml", "neither an arm name (gen3, ur5e, panda)"}));
  const std::string file = SmallArm().write("option");
  EXPECT_EQ(vpArmDescription::fromRobotOption(file).nq(), 2u);
  EXPECT_EQ(vpArmDescription::fromRobotOption("gen3").model_file, vpArmDescription::gen3().model_file);
  // A file that MuJoCo cannot compile is an ioError naming it.
  const std::string broken = testing::TempDir() + "sovs-arm-broken.xml";
  std::ofstream(broken) << "<mujoco><worldbody><body></mujoco>";
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { vpArmDescription::fromRobotOption(broken); },
                                                 vpException::ioError, {broken}));
}
