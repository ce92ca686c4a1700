// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpArmDescription.cpp
  \brief The Gen3's names and sovs' data folder.
*/
#include <visp3/robot_mujoco/vpArmDescription.h>

#include <cstdlib>

#include <sys/stat.h>
#include <unistd.h>

#include <visp3/core/vpException.h>

#ifndef SOVS_DATA_DIR
#error "SOVS_DATA_DIR must name the data folder at build time"
#endif

std::string sovs::dataPath()
{
  const char *env = std::getenv("SOVS_DATA_PATH");
  if (env == nullptr || env[0] == '\0') {
    return SOVS_DATA_DIR;
  }
  struct stat info;
  if (stat(env, &info) != 0 || !S_ISDIR(info.st_mode) || access(env, R_OK | X_OK) != 0) {
    throw vpException(vpException::ioError,
                      "sovs::dataPath: SOVS_DATA_PATH = \"%s\" is not a readable folder (unset it to use \"%s\")", env,
                      SOVS_DATA_DIR);
  }
  return env;
}

const char *vpArmDescription::gen3ModelName()
{
  return "kinova_gen3.xml";
}

const char *vpArmDescription::gen3CameraSite()
{
  return "camera_color_optical";
}

vpArmDescription vpArmDescription::gen3()
{
  vpArmDescription gen3;
  gen3.model_file = sovs::dataPath() + "/" + gen3ModelName();
  gen3.camera_site = gen3CameraSite();
  gen3.hard_velocity_limits = "sovs_velocity_limit_hard";
  gen3.home_keyframe = "home";
  return gen3;
}
