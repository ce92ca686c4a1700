// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpArmDescription.h
  \brief What identifies a simulated arm (its model file, joints, camera site, limits and home posture), read from
  its MJCF file, and sovs' data folder.
*/
#ifndef vpArmDescription_h
#define vpArmDescription_h

#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpConfig.h>

namespace sovs
{
/*!
  The folder of sovs' data (the arms' MJCF models): the environment variable \c SOVS_DATA_PATH when it is set and
  not empty, in the manner of ViSP's \c VISP_INPUT_IMAGE_PATH, else the folder fixed at build time (the source
  tree's \c data/). The path is returned as given, without a trailing separator added.
  \exception vpException::ioError : \c SOVS_DATA_PATH names something that is not a readable folder; the message
  names it.
*/
VISP_EXPORT std::string dataPath();
} // namespace sovs

/*!
  \struct vpArmDescription
  \ingroup group_robot_mujoco

  \brief A simulated arm as data: the MJCF model file, the arm's joints, the site of the camera optical frame, the
  speed-limit sets, the home posture, the torque and higher-order limits and the friction, all read from the file.

  The figures live in the model file; a description says where they are and what they are, so that no program spells
  a robot's names or numbers. fromFile() reads any MJCF file; named() reads one of the arms of sovs::dataPath()
  (\c gen3, \c ur5e, \c panda); gen3() gives the Gen3's names without reading its file.

  What fromFile() reads, and the default it takes when the file does not say (each default taken is recorded in
  #defaults_taken, so that a report can say which ones were):
  - the camera site: the argument \e camera_site if given, else the site named by the custom text
    \c sovs_camera_site (<tt>\<custom\>\<text name="sovs_camera_site" data="NAME"/\>\</custom\></tt>), else the only
    site whose name contains "camera". Otherwise an error says to pass the name (\c --camera-site \c NAME in the
    programs) or to add the text;
  - the joints: those on the path from the root body (the child of the world that carries the camera) down to the
    camera site, in that order (see vpMujocoArmModel); a gripper's joints are not the arm's;
  - the speed-limit sets (rad/s or m/s, one value per joint): \c nominal, the custom numeric \c sovs_velocity_limit,
    and \c hard, the custom numeric \c sovs_velocity_limit_hard. Default: neither, the joints have no speed limit
    (velocityLimits() then refuses to give a missing set, and says how to add it);
  - the home posture, where inverse kinematics starts: the keyframe named by the custom text \c sovs_home_keyframe,
    else the keyframe \c home; default, the file's \c qpos0 (a text naming a missing keyframe is an error);
  - the torque limits: the motor actuators on each joint, gear times the smaller of the gain times the \c ctrlrange
    bound and the \c forcerange bound; default, no limit. A <tt>\<position\></tt> or <tt>\<velocity\></tt> servo
    on an arm joint is refused, with the fix: a <tt>\<motor\></tt>;
  - the joint acceleration (rad/s²), jerk (rad/s³) and torque-rate (N·m/s) limits: the custom numerics
    \c sovs_acceleration_limit, \c sovs_jerk_limit and \c sovs_torque_rate_limit; default, none (empty vectors);
  - the friction: the joints' \c damping (viscous, N·m·s/rad) and \c frictionloss (Coulomb, N·m); default 0.
  - the display name, which reports give the arm: the custom text \c sovs_display_name; default, the file's name;
  - the scene placement: the custom numeric \c sovs_scene_placement, the rigid transform that carries the paper's
    scenes, given in the Gen3's base frame, into this arm's workspace: x y z (m), a translation, or x y z (m) rx ry
    rz (deg), the translation after the rotation R = Rz(rz) Ry(ry) Rx(rx); the object, the start, the goal and the
    tracking circle move as one body, so the relative motions are kept exactly (sovs::study::placedScene()); default
    none (0 0 0). The custom numeric \c sovs_scene_placement_section_iii, in the same form, places the scenes of
    Table I (section III: the fixed, tracking and large-rotation scenarios) instead; default, the same as the others;
  - the posture range margin: the custom numeric \c sovs_posture_range_margin, the fraction of each joint's range
    that the initial posture of a run keeps between the joint and either stop when its inverse kinematics offers
    such a posture (sovs::study::placeArm()); default 0, the best conditioned posture wherever its joints are.

  \code
  const vpArmDescription arm = vpArmDescription::named("panda");
  vpSimulatorMujocoArm robot(arm);
  robot.setVelocityLimits(arm.velocityLimits("nominal"));
  robot.setJointPositions(arm.home);
  for (const std::string &d : arm.defaults_taken)
    std::cout << "default: " << d << std::endl;
  \endcode
*/
struct VISP_EXPORT vpArmDescription {
  std::string model_file;           //!< Path of the MJCF file.
  std::string camera_site;          //!< MJCF site whose frame is the camera optical frame (ViSP convention).
  std::string hard_velocity_limits; //!< MJCF custom numeric of the hard joint speed limits (rad/s); empty if none.
  std::string home_keyframe;        //!< MJCF keyframe of the home posture; empty when the home is \c qpos0.

  std::string base_body;                   //!< Root body of the arm, the child of the world (fromFile() only).
  std::vector<std::string> joints;         //!< The arm's joints, from the root body to the camera (fromFile() only).
  vpColVector home;                        //!< in [rad] or [m], the home posture (fromFile() only).
  vpColVector nominal_speed_limits;        //!< in [rad/s], the set \c nominal; empty if the file has none.
  vpColVector hard_speed_limits;           //!< in [rad/s], the set \c hard; empty if the file has none.
  vpColVector torque_limits;               //!< in [N·m] or [N], +infinity where no actuator limits the joint.
  vpColVector acceleration_limits;         //!< in [rad/s²], empty if the file has none.
  vpColVector jerk_limits;                 //!< in [rad/s³], empty if the file has none.
  vpColVector torque_rate_limits;          //!< in [N·m/s], empty if the file has none.
  vpColVector viscous_friction;            //!< in [N·m·s/rad], the joints' \c damping.
  vpColVector coulomb_friction;            //!< in [N·m], the joints' \c frictionloss.
  std::string display_name;                //!< The arm's name in reports (fromFile() only).
  vpColVector scene_placement;             //!< x y z [m], rx ry rz [deg] of the scenes' placement (fromFile() only).
  vpColVector scene_placement_section_iii; //!< The same for Table I's scenes; scene_placement when the file has none.
  double posture_range_margin = 0.;        //!< Fraction of the joint ranges kept from the stops, in [0, 0.5).
  std::vector<std::string> defaults_taken; //!< One sentence per default taken, in the order of the list above.

  //! Number of arm joints (fromFile() only; 0 for gen3()).
  unsigned int nq() const { return static_cast<unsigned int>(joints.size()); }

  /*!
    The speed limits of a set: \c nominal or \c hard (the file's), or \c none (+infinity on every joint).
    \exception vpException::badValue : An unknown set, or a set that the file does not carry; the message names the
    file, the custom numeric to add and the sets the file has.
  */
  vpColVector velocityLimits(const std::string &set) const;

  //! File name of the Gen3 model inside sovs::dataPath().
  static const char *gen3ModelName();
  //! The Gen3's camera site, for code that names it before the data folder is known (gen3().camera_site).
  static const char *gen3CameraSite();
  /*!
    The Kinova Gen3's names (7 DoF, with its wrist camera) in sovs::dataPath(), without reading the file: the model
    file, camera site, hard limits numeric and home keyframe, which fromFile() of that file finds too.
    \exception vpException::ioError : As sovs::dataPath().
  */
  static vpArmDescription gen3();

  /*!
    Reads the description of the arm in an MJCF file (see the class description for what is read and the defaults).
    \param path [in] : Path of the MJCF file.
    \param camera_site [in] : Site of the camera optical frame; empty to take the file's (see above).
    \exception vpException::ioError : The file cannot be read or compiled.
    \exception vpException::badValue : No camera site can be found, a custom text names a missing site or keyframe,
    an arm joint is not a hinge or slide, an actuator on an arm joint is a servo, or the posture range margin is not
    one value in [0, 0.5); the message names the file, the element and the fix.
    \exception vpException::dimensionError : A limit numeric does not have one value per arm joint.
  */
  static vpArmDescription fromFile(const std::string &path, const std::string &camera_site = "");

  //! The names of the arms that named() knows: \c gen3, \c ur5e, \c panda.
  static std::vector<std::string> names();
  /*!
    One of the arms of sovs::dataPath(), read with fromFile(): \c gen3 (Kinova Gen3, \c kinova_gen3.xml), \c ur5e
    (Universal Robots UR5e, \c universal_robots_ur5e.xml), \c panda (Franka Emika Panda, \c franka_emika_panda.xml).
    \exception vpException::badValue : An unknown name; the message lists the known ones.
    \exception vpException::ioError : As sovs::dataPath() and fromFile().
  */
  static vpArmDescription named(const std::string &name);
  /*!
    The arm a program's \c --robot option names: one of names(), read with named(), else the path of an MJCF file,
    read with fromFile().
    \param robot [in] : A name of names() or a path.
    \param camera_site [in] : As fromFile().
    \exception vpException::badValue : \e robot is neither a known name nor an existing file; the message lists the
    names.
  */
  static vpArmDescription fromRobotOption(const std::string &robot, const std::string &camera_site = "");
};

#endif
