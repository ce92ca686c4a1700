// SPDX-License-Identifier: GPL-3.0-or-later
// The robots: ViSP's vpRobot frames and vpSimulatorCamera (the free-flying camera of tutorial 01), the arm model
// interface vpArmModel, vpComputedTorque with its limits modes, vpConstrainedJointMapping and
// vpConstrainedVelocityCommand.
#include <vector>

#include <visp3/core/vpPoint.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#include <visp3/sovs/vpConstrainedVelocityCommand.h>

#include "sovsPython.h"

namespace py = pybind11;
using py::arg;

namespace sovs::python
{
namespace
{
// The visibility rows' methods that vpConstrainedJointMapping and vpConstrainedVelocityCommand share, bound on \e c
// of the Python class \e name: the target's points from an (N, 3) array.
template <typename C> void bindVisibilityRows(py::class_<C> &c, const std::string &name)
{
  c.def("setVisibility", &C::setVisibility, arg("cam"), arg("width"), arg("height"), arg("margin") = 20.0,
        arg("k0") = 100.0, arg("k1") = 20.0)
      .def("clearVisibility", &C::clearVisibility)
      .def(
          "setObjectPoints",
          [name](C &self, const vpMatrix &oX) {
            if (oX.getCols() != 3)
              throw vpException(vpException::dimensionError,
                                "%s.setObjectPoints: oX must be an (N, 3) array, got %u columns", name.c_str(),
                                oX.getCols());
            std::vector<vpPoint> points;
            for (unsigned int i = 0; i < oX.getRows(); ++i)
              points.emplace_back(oX[i][0], oX[i][1], oX[i][2]);
            self.setObjectPoints(points);
          },
          arg("oX"), "The target's points: an (N, 3) array of their coordinates in the object frame (m), copied.")
      .def("setObjectPose", &C::setObjectPose, arg("fMo"));
}

void bindVispRobot(py::module_ &m)
{
  py::class_<vpRobot> r(m, "Robot", "ViSP's vpRobot: its frames and states, and the velocity command.");
  py::enum_<vpRobot::vpControlFrameType>(r, "vpControlFrameType")
      .value("REFERENCE_FRAME", vpRobot::REFERENCE_FRAME)
      .value("JOINT_STATE", vpRobot::JOINT_STATE)
      .value("END_EFFECTOR_FRAME", vpRobot::END_EFFECTOR_FRAME)
      .value("CAMERA_FRAME", vpRobot::CAMERA_FRAME)
      .value("MIXT_FRAME", vpRobot::MIXT_FRAME)
      .export_values();
  py::enum_<vpRobot::vpRobotStateType>(r, "vpRobotStateType")
      .value("STATE_STOP", vpRobot::STATE_STOP)
      .value("STATE_VELOCITY_CONTROL", vpRobot::STATE_VELOCITY_CONTROL)
      .value("STATE_POSITION_CONTROL", vpRobot::STATE_POSITION_CONTROL)
      .value("STATE_ACCELERATION_CONTROL", vpRobot::STATE_ACCELERATION_CONTROL)
      .value("STATE_FORCE_TORQUE_CONTROL", vpRobot::STATE_FORCE_TORQUE_CONTROL)
      .export_values();
  r.def("setVelocity", &vpRobot::setVelocity, arg("frame"), arg("vel"), "Velocity command in the given frame.")
      .def("setRobotState", &vpRobot::setRobotState, arg("state"))
      .def("getRobotState", &vpRobot::getRobotState);

  py::class_<vpSimulatorCamera, vpRobot>(m, "SimulatorCamera",
                                         "ViSP's free-flying camera vpSimulatorCamera: a camera twist integrated over "
                                         "the sampling time, saturated at the maximum velocities.")
      .def(py::init<>())
      .def(
          "setSamplingTime", [](vpSimulatorCamera &s, double dt) { s.setSamplingTime(dt); }, arg("dt"))
      .def(
          "setMaxRotationVelocity", [](vpSimulatorCamera &s, double w) { s.setMaxRotationVelocity(w); }, arg("w_max"),
          "rad/s")
      .def(
          "setMaxTranslationVelocity", [](vpSimulatorCamera &s, double v) { s.setMaxTranslationVelocity(v); },
          arg("v_max"), "m/s")
      .def(
          "setPosition", [](vpSimulatorCamera &s, const vpHomogeneousMatrix &wMc) { s.setPosition(wMc); }, arg("wMc"),
          "Camera pose in the world frame (4x4).")
      .def(
          "getPosition", [](const vpSimulatorCamera &s) { return s.getPosition(); }, "Camera pose wMc (4x4).");
}

void bindArmModel(py::module_ &m)
{
  using A = vpArmModel;
  py::class_<A>(m, "ArmModel",
                "What computed torque needs of an arm (vpArmModel), after update(q, dq): the camera pose and Jacobian, "
                "the acceleration drift, M, h and friction. Joint vectors in (float64) are read without a copy; "
                "matrices and vectors out are read-only views of the model's state, changed by the next update().")
      .def("nq", &A::nq)
      .def(
          "update", [](A &a, const Ref &q, const Ref &dq) { a.update(q, dq); }, arg("q"), arg("dq"))
      .def("get_fMc", &A::get_fMc)
      .def(
          "get_cJc", [](const A &a) -> const A::Matrix6X & { return a.get_cJc(); }, view)
      .def(
          "get_c_a_drift", [](const A &a) -> const A::Vector6 & { return a.get_c_a_drift(); }, view)
      .def(
          "get_M", [](const A &a) -> const Eigen::MatrixXd & { return a.get_M(); }, view)
      .def(
          "get_h", [](const A &a) -> const Eigen::VectorXd & { return a.get_h(); }, view)
      .def(
          "get_friction", [](const A &a) -> const Eigen::VectorXd & { return a.get_friction(); }, view);
}

void bindComputedTorque(py::module_ &m)
{
  using C = vpComputedTorque;
  py::class_<C> ct(m, "ComputedTorque",
                   "Computed torque (21)-(24) (vpComputedTorque): the camera acceleration to joint accelerations and "
                   "torques, with the null-space terms and the limit-aware scaling. It keeps the model it is given. "
                   "Joint vectors in are read without a copy; the torque out is a new array; state getters are views.");
  py::enum_<C::LimitsMode>(ct, "LimitsMode")
      .value("limitsNone", C::limitsNone)
      .value("limitsScale", C::limitsScale)
      .value("limitsQP", C::limitsQP)
      .export_values();
  ct.def(py::init<vpArmModel &>(), arg("model"), py::keep_alive<1, 2>())
      .def("setLimitsMode", &C::setLimitsMode, arg("mode"),
           "limitsNone, limitsScale (the limit-aware scaling of setLimits()) or limitsQP (the mapping of "
           "setConstrainedMapping()).")
      .def("getLimitsMode", &C::getLimitsMode)
      .def("setConstrainedMapping", &C::setConstrainedMapping, arg("mapping"), py::keep_alive<1, 2>(),
           "The ConstrainedJointMapping of the limitsQP mode (kept alive by this object; None to remove it).")
      .def("setNullSpaceDamping", &C::setNullSpaceDamping, arg("k_null"))
      .def("setRestPosture", py::overload_cast<const Ref &, double>(&C::setRestPosture), arg("q_rest"),
           arg("k_posture"))
      .def("setManipulabilityGain", &C::setManipulabilityGain, arg("k_manipulability"))
      .def("setJointCentring", py::overload_cast<const Ref &, const Ref &, double>(&C::setJointCentring), arg("q_min"),
           arg("q_max"), arg("k_centring"))
      .def("setDamping", &C::setDamping, arg("lambda_"))
      .def("setLimits", py::overload_cast<const Ref &, const Ref &, double>(&C::setLimits), arg("dq_max"),
           arg("tau_max"), arg("dt"), "Limit-aware mode: the acceleration is scaled to keep |dq| and |tau| within.")
      .def("clearLimits", &C::clearLimits)
      .def(
          "compute",
          [](C &c, const vpColVector &q, const vpColVector &dq, const vpColVector &a) { return c.compute(q, dq, a); },
          arg("q"), arg("dq"), arg("a"), "Updates the model at (q, dq); joint torques (N m) for the acceleration a.")
      .def(
          "computeFromUpdatedModel",
          [](C &c, const vpColVector &q, const vpColVector &dq, const vpColVector &a) {
            return c.computeFromUpdatedModel(q, dq, a);
          },
          arg("q"), arg("dq"), arg("a"), "As compute(), the model already updated at (q, dq).")
      .def(
          "getJointAcceleration", [](const C &c) -> const Eigen::VectorXd & { return c.getJointAcceleration(); }, view)
      .def(
          "getCameraVelocity", [](const C &c) -> const vpArmModel::Vector6 & { return c.getCameraVelocity(); }, view)
      .def("getSmallestSingularValue", &C::getSmallestSingularValue)
      .def(
          "getManipulabilityGradient",
          [](const C &c) -> const Eigen::VectorXd & { return c.getManipulabilityGradient(); }, view)
      .def("getLastScale", &C::getLastScale)
      .def("getScaledSteps", &C::getScaledSteps);
}
void bindConstrainedJointMapping(py::module_ &m)
{
  using Q = vpConstrainedJointMapping;
  py::class_<Q> q(m, "ConstrainedJointMapping",
                  "The constrained joint mapping (vpConstrainedJointMapping): the joint acceleration closest to the "
                  "unconstrained one within the torque, torque-rate, speed, range and acceleration limits and the "
                  "second-order visibility barrier, by a small QP. Joint vectors in are read without a copy; the "
                  "torque out is a new array; state getters are views.");
  py::enum_<Q::Status>(q, "Status")
      .value("unconstrained", Q::unconstrained)
      .value("constrained", Q::constrained)
      .value("relaxed", Q::relaxed)
      .value("fallback", Q::fallback)
      .export_values();
  q.def(py::init<vpArmModel &, double>(), arg("model"), arg("dt"), py::keep_alive<1, 2>())
      .def("setTorqueLimits", &Q::setTorqueLimits, arg("tau_max"))
      .def("setTorqueRateLimits", &Q::setTorqueRateLimits, arg("dtau_max"))
      .def("setJointLimits", &Q::setJointLimits, arg("q_min"), arg("q_max"), arg("dq_max"))
      .def("setAccelerationLimits", &Q::setAccelerationLimits, arg("ddq_max"))
      .def("setMinimumDepth", &Q::setMinimumDepth, arg("Z_min"))
      .def("setCostWeights", &Q::setCostWeights, arg("epsilon"), arg("w_visibility"), arg("w_hard"))
      .def("setLastTorque", &Q::setLastTorque, arg("tau"))
      .def(
          "compute",
          [](Q &c, const vpColVector &qq, const vpColVector &dq, const vpColVector &ddq_ref) {
            return c.compute(qq, dq, ddq_ref);
          },
          arg("q"), arg("dq"), arg("ddq_ref"),
          "The torque (N m) of the constrained step; the model must be updated at (q, dq), as "
          "ComputedTorque.compute() does.")
      .def(
          "getJointAcceleration", [](const Q &c) -> const Eigen::VectorXd & { return c.getJointAcceleration(); }, view)
      .def(
          "getTorque", [](const Q &c) -> const Eigen::VectorXd & { return c.getTorque(); }, view)
      .def(
          "getAccelerationLowerBound",
          [](const Q &c) -> const Eigen::VectorXd & { return c.getAccelerationLowerBound(); }, view)
      .def(
          "getAccelerationUpperBound",
          [](const Q &c) -> const Eigen::VectorXd & { return c.getAccelerationUpperBound(); }, view)
      .def("getStatus", &Q::getStatus)
      .def("getVisibilitySlack", &Q::getVisibilitySlack)
      .def("getActiveRows", &Q::getActiveRows)
      .def("getBorderDistance", &Q::getBorderDistance)
      .def("getSmallestBorderDistance", &Q::getSmallestBorderDistance)
      .def("getConstrainedSteps", &Q::getConstrainedSteps)
      .def("getRelaxedSteps", &Q::getRelaxedSteps)
      .def("getFallbackSteps", &Q::getFallbackSteps)
      .def("resetCounters", &Q::resetCounters);
  bindVisibilityRows(q, "ConstrainedJointMapping");
}

void bindConstrainedVelocityCommand(py::module_ &m)
{
  using V = vpConstrainedVelocityCommand;
  py::class_<V> command(
      m, "ConstrainedVelocityCommand",
      "The joint velocity command of a velocity interface (vpConstrainedVelocityCommand): dq+ = dq + dt ddq, "
      "ddq the constrained joint mapping's closest to (J^+ v - dq) / dt within the speed, range and "
      "acceleration limits and the visibility barrier; no torque rows. Joint vectors in are read without a "
      "copy; the command out is a new array; state getters are views.");
  command.def(py::init<vpArmModel &, double>(), arg("model"), arg("dt"), py::keep_alive<1, 2>())
      .def("nq", &V::nq)
      .def("getPeriod", &V::getPeriod)
      .def("setDamping", &V::setDamping, arg("lambda_"))
      .def("setJointLimits", &V::setJointLimits, arg("q_min"), arg("q_max"), arg("dq_max"))
      .def("setAccelerationLimits", &V::setAccelerationLimits, arg("ddq_max"))
      .def("setCostWeights", &V::setCostWeights, arg("epsilon"), arg("w_visibility"), arg("w_hard"))
      .def(
          "compute",
          [](V &c, const vpColVector &q, const vpColVector &dq, const vpColVector &v) { return c.compute(q, dq, v); },
          arg("q"), arg("dq"), arg("v"),
          "The next joint velocity command (rad/s) at the measured q from the previous command dq, for the camera "
          "twist v; updates the model at (q, dq).")
      .def(
          "getJointVelocity", [](const V &c) -> const Eigen::VectorXd & { return c.getJointVelocity(); }, view)
      .def(
          "getReferenceVelocity", [](const V &c) -> const Eigen::VectorXd & { return c.getReferenceVelocity(); }, view)
      .def(
          "getCameraVelocity", [](const V &c) -> const vpArmModel::Vector6 & { return c.getCameraVelocity(); }, view)
      .def("getStatus", &V::getStatus)
      .def("getSmallestBorderDistance", &V::getSmallestBorderDistance)
      .def("getConstrainedSteps", &V::getConstrainedSteps)
      .def("getRelaxedSteps", &V::getRelaxedSteps)
      .def("getFallbackSteps", &V::getFallbackSteps)
      .def("resetCounters", &V::resetCounters);
  bindVisibilityRows(command, "ConstrainedVelocityCommand");
}
} // namespace

void bindRobot(py::module_ &m)
{
  bindVispRobot(m);
  bindArmModel(m);
  bindComputedTorque(m);
  bindConstrainedJointMapping(m);
  bindConstrainedVelocityCommand(m);
}
} // namespace sovs::python
