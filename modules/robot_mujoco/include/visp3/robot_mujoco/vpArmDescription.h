// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpArmDescription.h
  \brief What identifies a simulated arm (its model file, camera site, limits and home posture), and sovs' data
  folder.
*/
#ifndef vpArmDescription_h
#define vpArmDescription_h

#include <string>

#include <visp3/core/vpConfig.h>

namespace sovs
{
/*!
  The folder of sovs' data (the arm's MJCF model and its meshes): the environment variable \c SOVS_DATA_PATH when
  it is set and not empty, in the manner of ViSP's \c VISP_INPUT_IMAGE_PATH, else the folder fixed at build time
  (the source tree's \c data/). The path is returned as given, without a trailing separator added.
  \exception vpException::ioError : \c SOVS_DATA_PATH names something that is not a readable folder; the message
  names it.
*/
VISP_EXPORT std::string dataPath();
} // namespace sovs

/*!
  \struct vpArmDescription
  \ingroup group_robot_mujoco

  \brief The names that tie a program to one simulated arm: the MJCF model file, the site of the camera optical
  frame, the custom numeric holding the hard speed limits and the keyframe of the home posture.

  The figures themselves (masses, ranges, limits, the home posture) live in the model file; this struct only says
  where to find them, so that no program spells the file or its names itself. gen3() describes the Kinova Gen3 of
  \c data/kinova_gen3.xml, found through sovs::dataPath().

  \code
  const vpArmDescription gen3 = vpArmDescription::gen3();
  vpSimulatorMujocoArm robot(gen3.model_file, gen3.camera_site);
  robot.setVelocityLimits(robot.getModel().getNumeric(gen3.hard_velocity_limits)); // the drive's hard limits
  robot.setJointPositions(robot.getModel().getKeyframe(gen3.home_keyframe));
  \endcode
*/
struct VISP_EXPORT vpArmDescription {
  std::string model_file;           //!< Path of the MJCF file.
  std::string camera_site;          //!< MJCF site whose frame is the camera optical frame (ViSP convention).
  std::string hard_velocity_limits; //!< MJCF custom numeric of the hard joint speed limits (rad/s).
  std::string home_keyframe;        //!< MJCF keyframe of the home posture, where inverse kinematics starts.

  //! File name of the Gen3 model inside sovs::dataPath().
  static const char *gen3ModelName();
  //! The Gen3's camera site, for code that names it before the data folder is known (gen3().camera_site).
  static const char *gen3CameraSite();
  /*!
    The Kinova Gen3 (7 DoF, with its wrist camera) of the model in sovs::dataPath().
    \exception vpException::ioError : As sovs::dataPath().
  */
  static vpArmDescription gen3();
};

#endif
