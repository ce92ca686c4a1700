// SPDX-License-Identifier: GPL-3.0-or-later
// The MuJoCo arm: the robot description, vpMujocoArmModel (the controller's model) and vpSimulatorMujocoArm (the
// plant, a ViSP robot in torque or velocity control).
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

#include "sovsPython.h"

namespace py = pybind11;
using py::arg;

namespace sovs::python
{
namespace
{
void bindDescription(py::module_ &m)
{
  m.def("dataPath", &sovs::dataPath, "The folder of the data files: the build's data/, or $SOVS_DATA_PATH.");
  using D = vpArmDescription;
  py::class_<D>(
      m, "ArmDescription",
      "A simulated arm as data (vpArmDescription): the MJCF file, its joints, the camera site, the speed-limit "
      "sets, the home posture, the torque and higher-order limits and the friction, read from the file by "
      "fromFile() or named(); defaults_taken says which defaults were taken. Vectors are new arrays.")
      .def(py::init<>())
      .def_readwrite("model_file", &D::model_file)
      .def_readwrite("camera_site", &D::camera_site)
      .def_readwrite("hard_velocity_limits", &D::hard_velocity_limits)
      .def_readwrite("home_keyframe", &D::home_keyframe)
      .def_readonly("base_body", &D::base_body)
      .def_readonly("joints", &D::joints)
      .def_readonly("home", &D::home, "rad or m")
      .def_readonly("nominal_speed_limits", &D::nominal_speed_limits, "rad/s; empty if the file has none")
      .def_readonly("hard_speed_limits", &D::hard_speed_limits, "rad/s; empty if the file has none")
      .def_readonly("torque_limits", &D::torque_limits, "N m or N; inf where no actuator limits the joint")
      .def_readonly("acceleration_limits", &D::acceleration_limits, "rad/s^2; empty if the file has none")
      .def_readonly("jerk_limits", &D::jerk_limits, "rad/s^3; empty if the file has none")
      .def_readonly("torque_rate_limits", &D::torque_rate_limits, "N m/s; empty if the file has none")
      .def_readonly("viscous_friction", &D::viscous_friction, "N m s/rad")
      .def_readonly("coulomb_friction", &D::coulomb_friction, "N m")
      .def_readonly("defaults_taken", &D::defaults_taken, "One sentence per default that fromFile() took.")
      .def_readonly("display_name", &D::display_name, "The arm's name in reports (fromFile() only).")
      .def_readonly("scene_placement", &D::scene_placement,
                    "x y z (m), rx ry rz (deg, R = Rz Ry Rx) of the study's scene placement (fromFile() only)")
      .def_readonly("scene_placement_section_iii", &D::scene_placement_section_iii,
                    "The same for the scenes of Table I; scene_placement when the file has none")
      .def("nq", &D::nq)
      .def("velocityLimits", &D::velocityLimits, arg("set"), "The set nominal, hard or none (rad/s).")
      .def_static("gen3", &D::gen3, "The Kinova Gen3's names in dataPath(), without reading its file.")
      .def_static("gen3ModelName", &D::gen3ModelName)
      .def_static("gen3CameraSite", &D::gen3CameraSite)
      .def_static("fromFile", &D::fromFile, arg("path"), arg("camera_site") = "",
                  "Reads the arm of an MJCF file; the camera site the file's own unless given.")
      .def_static("names", &D::names, "The arms that named() knows.")
      .def_static("named", &D::named, arg("name"), "One of names(), read from dataPath().")
      .def_static("fromRobotOption", &D::fromRobotOption, arg("robot"), arg("camera_site") = "",
                  "A name of names(), else the path of an MJCF file (the programs' --robot).");
}

void bindModel(py::module_ &m)
{
  using M = vpMujocoArmModel;
  py::class_<M, vpArmModel> c(m, "MujocoArmModel",
                              "A serial arm from an MJCF file (vpMujocoArmModel): kinematics, dynamics, inverse "
                              "kinematics, keyframes and limits. Vectors out by value are new arrays; the limits "
                              "and friction are read-only views.");
  py::class_<M::IkParameters>(c, "IkParameters",
                              "Tolerances (m, rad), iterations and restarts of the inverse kinematics.")
      .def(py::init<>())
      .def_readwrite("tolerance_translation", &M::IkParameters::tolerance_translation)
      .def_readwrite("tolerance_rotation", &M::IkParameters::tolerance_rotation)
      .def_readwrite("max_iterations", &M::IkParameters::max_iterations)
      .def_readwrite("restarts", &M::IkParameters::restarts)
      .def_readwrite("seed", &M::IkParameters::seed)
      .def_readwrite("candidates", &M::IkParameters::candidates)
      .def_readwrite("damping", &M::IkParameters::damping)
      .def_readwrite("max_step", &M::IkParameters::max_step);
  c.def(py::init<const vpArmDescription &>(), arg("arm"))
      .def(py::init<const std::string &, const std::string &>(), arg("mjcf_file"), arg("camera_site"))
      .def(
          "computeCameraPose", [](M &a, const Ref &q) { return a.computeCameraPose(q); }, arg("q"),
          "Camera pose fMc (4x4) at q, without changing the model's state.")
      .def("inverseKinematics",
           py::overload_cast<const vpHomogeneousMatrix &, const vpColVector &, const M::IkParameters &>(
               &M::inverseKinematics),
           arg("fMc_des"), arg("q_guess"), arg("params") = M::IkParameters())
      .def("inverseKinematicsSolutions", &M::inverseKinematicsSolutions, arg("fMc_des"), arg("q_guess"), arg("params"),
           "The distinct solutions found, as a list of joint vectors.")
      .def("setMassScale", &M::setMassScale, arg("scale"))
      .def("setBodyMassScale", &M::setBodyMassScale, arg("body"), arg("scale"))
      .def("setFriction", &M::setFriction, arg("Fv"), arg("Fc"))
      .def("setFrictionScale", &M::setFrictionScale, arg("scale"))
      .def("getViscousFriction", &M::getViscousFriction, view)
      .def("getCoulombFriction", &M::getCoulombFriction, view)
      .def("getJointLowerLimits", &M::getJointLowerLimits, view)
      .def("getJointUpperLimits", &M::getJointUpperLimits, view)
      .def("getVelocityLimits", &M::getVelocityLimits, view)
      .def("getTorqueLimits", &M::getTorqueLimits, view)
      .def("getJointName", &M::getJointName, arg("i"))
      .def("getKeyframe", &M::getKeyframe, arg("name"))
      .def("getNumeric", &M::getNumeric, arg("name"));
}

void bindSimulator(py::module_ &m)
{
  using S = vpSimulatorMujocoArm;
  py::class_<S, vpRobot> c(m, "SimulatorMujocoArm",
                           "The simulated arm (vpSimulatorMujocoArm): MuJoCo under joint torques, joint velocities or "
                           "a camera twist, its torque, speed and joint limits enforced in the physics. Joint "
                           "vectors are 1-D arrays (copied in; new arrays out).");
  py::enum_<S::vpControlMode>(c, "vpControlMode")
      .value("TORQUE_CONTROL", S::TORQUE_CONTROL)
      .value("JOINT_VELOCITY_CONTROL", S::JOINT_VELOCITY_CONTROL)
      .value("CAMERA_VELOCITY_CONTROL", S::CAMERA_VELOCITY_CONTROL)
      .export_values();
  py::enum_<S::vpFrictionMode>(c, "vpFrictionMode")
      .value("FRICTION_EXPLICIT", S::FRICTION_EXPLICIT)
      .value("FRICTION_MUJOCO", S::FRICTION_MUJOCO)
      .export_values();
  py::class_<S::vpLimitStatus>(c, "vpLimitStatus", "What the plant's limits did since the last resetLimitStatus().")
      .def_readonly("torque_active", &S::vpLimitStatus::torque_active)
      .def_readonly("velocity_active", &S::vpLimitStatus::velocity_active)
      .def_readonly("joint_limit_active", &S::vpLimitStatus::joint_limit_active)
      .def_readonly("torque_clamp_steps", &S::vpLimitStatus::torque_clamp_steps)
      .def_readonly("velocity_clamp_steps", &S::vpLimitStatus::velocity_clamp_steps)
      .def_readonly("joint_limit_steps", &S::vpLimitStatus::joint_limit_steps)
      .def_readonly("max_torque_excess", &S::vpLimitStatus::max_torque_excess)
      .def_readonly("max_velocity_excess", &S::vpLimitStatus::max_velocity_excess)
      .def_readonly("max_joint_excess", &S::vpLimitStatus::max_joint_excess)
      .def_readonly("peak_torque_ratio", &S::vpLimitStatus::peak_torque_ratio)
      .def_readonly("peak_velocity_ratio", &S::vpLimitStatus::peak_velocity_ratio);
  c.def(py::init<const vpArmDescription &, const std::string &>(), arg("arm"), arg("effector_site") = "")
      .def("nq", &S::nq)
      .def("setTimeStep", &S::setTimeStep, arg("dt"))
      .def("getTimeStep", &S::getTimeStep)
      .def("getTime", &S::getTime)
      .def("setState", &S::setState, arg("q"), arg("dq"))
      .def("setJointPositions", &S::setJointPositions, arg("q"))
      .def("setJointVelocities", &S::setJointVelocities, arg("dq"))
      .def("getJointPositions", &S::getJointPositions)
      .def("getJointVelocities", &S::getJointVelocities)
      .def("getJointAccelerations", &S::getJointAccelerations)
      .def("getAppliedTorques", &S::getAppliedTorques)
      .def("getLimitTorques", &S::getLimitTorques)
      .def("get_fMc", &S::get_fMc)
      .def("getCameraVelocity", &S::getCameraVelocity, "Camera twist in the camera frame.")
      .def("setTorque", &S::setTorque, arg("tau"), "Joint torques (N m), held; switches to TORQUE_CONTROL.")
      .def("setVelocity", &S::setVelocity, arg("frame"), arg("vel"),
           "Joint velocities (JOINT_STATE) or a camera twist (CAMERA_FRAME), tracked by the joint velocity loop.")
      .def("getControlMode", &S::getControlMode)
      .def("getVelocity", py::overload_cast<const vpRobot::vpControlFrameType>(&S::getVelocity), arg("frame"))
      .def("step", &S::step, arg("steps") = 1, py::call_guard<py::gil_scoped_release>(),
           "Advances the physics by steps time steps (the GIL released).")
      .def("setTorqueLimits", &S::setTorqueLimits, arg("tau_max"))
      .def("setVelocityLimits", &S::setVelocityLimits, arg("dq_max"))
      .def("getTorqueLimits", &S::getTorqueLimits)
      .def("getVelocityLimits", &S::getVelocityLimits)
      .def("setVelocityLoopGain", &S::setVelocityLoopGain, arg("kv"))
      .def("setCameraVelocityDamping", &S::setCameraVelocityDamping, arg("lambda_"))
      .def("setFrictionMode", &S::setFrictionMode, arg("friction_mode"))
      .def("setFriction", &S::setFriction, arg("Fv"), arg("Fc"))
      .def("getLimitStatus", &S::getLimitStatus, py::return_value_policy::copy)
      .def("resetLimitStatus", &S::resetLimitStatus)
      .def("setCameraPose", &S::setCameraPose, arg("fMc"), arg("q_guess"),
           arg("params") = vpMujocoArmModel::IkParameters(),
           "Puts the arm at rest with its camera at fMc (inverse kinematics from q_guess); returns the joints.")
      .def("getModel", py::overload_cast<>(&S::getModel), view, "The plant's own model (owned by the plant).");
}
} // namespace

void bindMujoco(py::module_ &m)
{
  bindDescription(m);
  bindModel(m);
  bindSimulator(m);
}
} // namespace sovs::python
