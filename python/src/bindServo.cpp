// SPDX-License-Identifier: GPL-3.0-or-later
// The tasks and what surrounds them: ViSP's vpServo (for the first-order baselines), vpServoSecondOrder, the velocity
// integrator, the first-order acceleration baselines, the pose filter, the error observer, the paper's scenes and the
// velocity-level PBVS of section IV with its joint velocity output.
#include <visp3/sovs/vpCameraVelocityIntegrator.h>
#include <visp3/sovs/vpConstrainedVelocityCommand.h>
#include <visp3/sovs/vpErrorObserver.h>
#include <visp3/sovs/vpPBVSVelocityController.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpPoseFilter.h>
#include <visp3/sovs/vpServoFirstOrderAcceleration.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include <chrono>

#include "sovsPython.h"

namespace py = pybind11;
using py::arg;

namespace sovs::python
{
namespace
{
const unsigned int ALL = vpBasicFeature::FEATURE_ALL;

void bindVispServo(py::module_ &m)
{
  py::class_<vpServo> c(
      m, "Servo",
      "ViSP's first-order task vpServo, enough of it for the baselines (ServoFirstOrderAcceleration). "
      "It keeps the features it is given: they live at least as long as the task.");
  py::enum_<vpServo::vpServoType>(c, "vpServoType")
      .value("NONE", vpServo::NONE)
      .value("EYEINHAND_CAMERA", vpServo::EYEINHAND_CAMERA)
      .export_values();
  py::enum_<vpServo::vpServoIteractionMatrixType>(c, "vpServoIteractionMatrixType")
      .value("CURRENT", vpServo::CURRENT)
      .value("DESIRED", vpServo::DESIRED)
      .value("MEAN", vpServo::MEAN)
      .export_values();
  c.def(py::init<>())
      .def("setServo", &vpServo::setServo, arg("servo_type"))
      .def(
          "setInteractionMatrixType",
          [](vpServo &s, vpServo::vpServoIteractionMatrixType t) { s.setInteractionMatrixType(t); }, arg("type"))
      .def(
          "setLambda", [](vpServo &s, double lambda) { s.setLambda(lambda); }, arg("lambda_"), "Constant gain (1/s).")
      .def("setMu", &vpServo::setMu, arg("mu"))
      .def("addFeature", py::overload_cast<vpBasicFeature &, unsigned int>(&vpServo::addFeature), arg("s"),
           arg("select") = ALL, py::keep_alive<1, 2>(), "Adds s with s* = 0.")
      .def("addFeature", py::overload_cast<vpBasicFeature &, vpBasicFeature &, unsigned int>(&vpServo::addFeature),
           arg("s"), arg("s_star"), arg("select") = ALL, py::keep_alive<1, 2>(), py::keep_alive<1, 3>())
      .def("computeControlLaw", py::overload_cast<>(&vpServo::computeControlLaw), "Camera twist (25).")
      .def("computeControlLaw", py::overload_cast<double>(&vpServo::computeControlLaw), arg("t"),
           "Camera twist with ViSP's exponential decay, at time t (s).")
      .def("getError", &vpServo::getError)
      .def("getTaskRank", &vpServo::getTaskRank);
}

void bindSecondOrder(py::module_ &m)
{
  using S = vpServoSecondOrder;
  py::class_<S> c(
      m, "ServoSecondOrder",
      "The second-order task (vpServoSecondOrder): the camera acceleration a = L^+ (-kp e - kd e_dot - "
      "L_dot v) - [v x w; 0] + feed-forward, eq. (20). It keeps the features it is given (they live at least "
      "as long as the task). Twists in, accelerations out are 6-vectors in the camera frame (SI units); "
      "the twist given is copied into a vpColVector, the acceleration returned is the C++ vector itself.");
  py::enum_<S::vpErrorDerivativeType>(c, "vpErrorDerivativeType")
      .value("ERROR_DERIVATIVE_LV", S::ERROR_DERIVATIVE_LV)
      .value("ERROR_DERIVATIVE_LV_MINUS_SDOT", S::ERROR_DERIVATIVE_LV_MINUS_SDOT)
      .value("ERROR_DERIVATIVE_FINITE_DIFFERENCE", S::ERROR_DERIVATIVE_FINITE_DIFFERENCE)
      .value("ERROR_DERIVATIVE_FROM_MOTION", S::ERROR_DERIVATIVE_FROM_MOTION)
      .value("ERROR_DERIVATIVE_OBSERVER", S::ERROR_DERIVATIVE_OBSERVER)
      .export_values();
  c.def(py::init<>())
      .def("addFeature", py::overload_cast<vpBasicFeatureSecondOrder &, unsigned int>(&S::addFeature), arg("s"),
           arg("select") = ALL, py::keep_alive<1, 2>(), "Adds s with s* = 0.")
      .def("addFeature",
           py::overload_cast<vpBasicFeatureSecondOrder &, vpBasicFeatureSecondOrder &, unsigned int>(&S::addFeature),
           arg("s"), arg("s_star"), arg("select") = ALL, py::keep_alive<1, 2>(), py::keep_alive<1, 3>(),
           "Adds s with its desired value s_star.")
      .def("setInteractionMatrixType", &S::setInteractionMatrixType, arg("type"))
      .def("setGains", &S::setGains, arg("kp"), arg("kd"), "Gains kp (1/s^2) and kd (1/s), both > 0.")
      .def("setErrorDerivative", &S::setErrorDerivative, arg("type"), arg("dt") = 0.,
           "How e_dot is estimated; dt (s) is the period of the finite difference and the observer.")
      .def("setDesiredCameraMotion", &S::setDesiredCameraMotion, arg("v_star"), arg("a_star"),
           "Twist and classical acceleration of the desired camera frame, in it.")
      .def("setObserverBandwidth", &S::setObserverBandwidth, arg("omega_o"))
      .def("setDesiredFeatureRate", &S::setDesiredFeatureRate, arg("s_star_dot"))
      .def("setDesiredFeatureAcceleration", &S::setDesiredFeatureAcceleration, arg("s_star_ddot"))
      .def("setPseudoInverseThreshold", &S::setPseudoInverseThreshold, arg("threshold"))
      .def("resetErrorDerivative", &S::resetErrorDerivative)
      .def("computeControlLaw", py::overload_cast<const vpColVector &>(&S::computeControlLaw), arg("v"),
           "Camera acceleration (m/s^2, rad/s^2) for the current camera twist v, eq. (20).")
      .def("getDimension", &S::getDimension)
      .def("getError", &S::getError)
      .def("getErrorDerivative", &S::getErrorDerivative)
      .def("getObserverDisturbance", &S::getObserverDisturbance)
      .def("getDesiredMotionFeedForward", &S::getDesiredMotionFeedForward)
      .def("hasDesiredCameraMotion", &S::hasDesiredCameraMotion)
      .def("getObserverBandwidth", &S::getObserverBandwidth)
      .def("getInteractionMatrix", &S::getInteractionMatrix)
      .def("getInteractionMatrixEstimate", &S::getInteractionMatrixEstimate)
      .def("getInteractionMatrixDerivative", &S::getInteractionMatrixDerivative)
      .def("getPseudoInverse", &S::getPseudoInverse)
      .def("getRank", &S::getRank)
      .def("getKp", &S::getKp)
      .def("getKd", &S::getKd)
      .def("getErrorDerivativeType", &S::getErrorDerivativeType)
      .def("getInteractionMatrixType", &S::getInteractionMatrixType);
}

void bindIntegrator(py::module_ &m)
{
  using I = vpCameraVelocityIntegrator;
  py::class_<I>(m, "CameraVelocityIntegrator",
                "Integrates the classical camera acceleration into the next camera twist command, v_dot = a + "
                "[v x w; 0], by Heun's method (vpCameraVelocityIntegrator). The twists returned are copies.")
      .def(py::init<>(), "Starts at rest.")
      .def(py::init<const vpColVector &>(), arg("v0"))
      .def("integrate", &I::integrate, arg("a"), arg("dt"), "Advances the twist by one period dt (s); returns it.")
      .def("reset", py::overload_cast<const vpColVector &>(&I::reset), arg("v0"))
      .def("reset", py::overload_cast<>(&I::reset))
      .def("getVelocity", &I::getVelocity);
}

void bindFirstOrder(py::module_ &m)
{
  using F = vpServoFirstOrderAcceleration;
  py::class_<F> c(m, "ServoFirstOrderAcceleration",
                  "The paper's first-order baselines FO (27) and FOFF (28): the twist of a sovs.Servo tracked by a "
                  "first-order filter, returned as a classical camera acceleration (vpServoFirstOrderAcceleration). "
                  "It keeps the task it is given.");
  py::enum_<F::vpDecayForm>(c, "vpDecayForm")
      .value("VISP_DECAY", F::VISP_DECAY)
      .value("PAPER_DECAY", F::PAPER_DECAY)
      .export_values();
  c.def(py::init<vpServo &, double>(), arg("task"), arg("gamma") = 8.0, py::keep_alive<1, 2>())
      .def("setGamma", &F::setGamma, arg("gamma"))
      .def("setFeedForward", &F::setFeedForward, arg("enable"), arg("dt") = 0.)
      .def("setDesiredFeatureRate", &F::setDesiredFeatureRate, arg("s_star_dot"))
      .def("setDecayForm", &F::setDecayForm, arg("form"), arg("mu") = 0.)
      .def("getDecayForm", &F::getDecayForm)
      .def("reset", &F::reset)
      .def("computeControlLaw", py::overload_cast<const vpColVector &>(&F::computeControlLaw), arg("v_c"),
           "(25) then (27) or (28).")
      .def("computeControlLaw", py::overload_cast<const vpColVector &, double>(&F::computeControlLaw), arg("v_c"),
           arg("t"), "(26) at time t (s), then (27) or (28).")
      .def("getVelocity", &F::getVelocity)
      .def("getFeedForward", &F::getFeedForward)
      .def("getGamma", &F::getGamma)
      .def("hasFeedForward", &F::hasFeedForward);
}

void bindPoseFilter(py::module_ &m)
{
  using P = vpPoseFilter;
  py::class_<P> c(m, "PoseFilter",
                  "Filters the measured object pose cMo between the camera's own motion and the measurements "
                  "(vpPoseFilter). Poses are 4x4 arrays; those returned are copies.");
  py::enum_<P::vpObjectMotionModel>(c, "vpObjectMotionModel")
      .value("STATIC_OBJECT", P::STATIC_OBJECT)
      .value("CONSTANT_VELOCITY_OBJECT", P::CONSTANT_VELOCITY_OBJECT)
      .export_values();
  c.def(py::init<P::vpObjectMotionModel>(), arg("model") = P::STATIC_OBJECT)
      .def("setMeasurementNoise", &P::setMeasurementNoise, arg("sigma_t"), arg("sigma_r"))
      .def("setProcessNoise", &P::setProcessNoise, arg("q_t"), arg("q_r"))
      .def("setObjectAccelerationNoise", &P::setObjectAccelerationNoise, arg("s_t"), arg("s_r"))
      .def("setObjectMotionModel", &P::setObjectMotionModel, arg("model"))
      .def("predict", &P::predict, arg("v"), arg("a"), arg("dt"),
           "Moves the estimate by the camera twist v and acceleration a over dt (s).")
      .def("correct", &P::correct, arg("cMo"), "Takes a measured pose; returns the filtered one.")
      .def("reset", &P::reset)
      .def("isInitialized", &P::isInitialized)
      .def("get_cMo", &P::get_cMo)
      .def("getObjectVelocity", &P::getObjectVelocity)
      .def("getTranslationGain", &P::getTranslationGain)
      .def("getRotationGain", &P::getRotationGain)
      .def("getObjectMotionModel", &P::getObjectMotionModel);
}

void bindObserver(py::module_ &m)
{
  using O = vpErrorObserver;
  py::class_<O>(m, "ErrorObserver",
                "A discrete observer of the error, its rate and a constant disturbance (vpErrorObserver). Float64 "
                "vectors in are read without a copy; the estimates out are read-only views of the observer's state, "
                "which its next call changes (copy them to keep them).")
      .def(py::init<double, double>(), arg("omega_o") = 15., arg("T") = 0.05)
      .def_static("gain", &O::gain, arg("omega_o"), arg("T"))
      .def("setBandwidth", &O::setBandwidth, arg("omega_o"))
      .def("setPeriod", &O::setPeriod, arg("T"))
      .def("getBandwidth", &O::getBandwidth)
      .def("getPeriod", &O::getPeriod)
      .def("getGain", &O::getGain, view)
      .def("initialize", py::overload_cast<const Ref &, const Ref &>(&O::initialize), arg("e"), arg("e_dot"))
      .def("update", py::overload_cast<const Ref &>(&O::update), arg("e"))
      .def("setInput", &O::setInput, arg("u"))
      .def("reset", &O::reset)
      .def("isInitialized", &O::isInitialized)
      .def("size", &O::size)
      .def("getError", &O::getError, view)
      .def("getErrorDerivative", &O::getErrorDerivative, view)
      .def("getDisturbance", &O::getDisturbance, view)
      .def("getInnovation", &O::getInnovation, view)
      .def("getInput", &O::getInput, view);
}

void bindPBVSVelocityController(py::module_ &m)
{
  using P = vpPBVSVelocityController;
  py::class_<P> c(m, "PBVSVelocityController",
                  "Section IV's PBVS for a robot that takes velocity commands (vpPBVSVelocityController): FO (25) or "
                  "SO (20) integrated, from a measured cMo that may be missing; optionally the joint velocity command "
                  "of a ConstrainedVelocityCommand. Poses are 4x4 arrays; the commands out are new arrays.");
  py::enum_<P::vpLawType>(c, "vpLawType")
      .value("FIRST_ORDER", P::FIRST_ORDER)
      .value("SECOND_ORDER", P::SECOND_ORDER)
      .export_values();
  py::enum_<P::vpTranslationType>(c, "vpTranslationType")
      .value("TRANSLATION_CDMC", P::TRANSLATION_CDMC)
      .value("TRANSLATION_CMO", P::TRANSLATION_CMO)
      .export_values();
  c.def(py::init<P::vpLawType, P::vpTranslationType, const vpHomogeneousMatrix &>(), arg("law"), arg("translation"),
        arg("cdMo"))
      .def("setGains", &P::setGains, arg("kp"), arg("kd") = 0.)
      .def("setErrorDerivative", &P::setErrorDerivative, arg("type"), arg("dt") = 0.)
      .def("setStopTimeConstant", &P::setStopTimeConstant, arg("tau"))
      .def("setDesiredPose", &P::setDesiredPose, arg("cdMo"))
      .def("setPoseFilter", &P::setPoseFilter, arg("enable"))
      .def(
          "update",
          [](P &p, const vpHomogeneousMatrix &cMo, const vpColVector &v, double dt) { return p.update(cMo, v, dt); },
          arg("cMo"), arg("v_measured"), arg("dt"), "One period with a measurement: the camera velocity command.")
      .def(
          "updateWithoutMeasurement", [](P &p, double dt) { return p.updateWithoutMeasurement(dt); }, arg("dt"),
          "One period without a measurement: the command decays towards zero.")
      .def("setConstrainedCommand", &P::setConstrainedCommand, arg("command"), py::keep_alive<1, 2>(),
           "The ConstrainedVelocityCommand of computeJointVelocity() (kept alive by this object; None to remove it).")
      .def(
          "computeJointVelocity", [](P &p, const vpColVector &q) { return p.computeJointVelocity(q); }, arg("q"),
          "The joint velocity command (rad/s) of the last update's twist at the measured joint positions q.")
      .def(
          "computeJointVelocity",
          [](P &p, const vpColVector &q, const vpColVector &v_sent) { return p.computeJointVelocity(q, v_sent); },
          arg("q"), arg("v_sent"), "The same for a twist v_sent other than getVelocity(), e.g. a saturated one.")
      .def("setJointVelocity", &P::setJointVelocity, arg("dq"))
      .def("getJointVelocity", [](const P &p) { return p.getJointVelocity(); })
      .def("getVelocity", [](const P &p) { return p.getVelocity(); })
      .def("getError", [](const P &p) { return p.getError(); })
      .def("getAcceleration", [](const P &p) { return p.getAcceleration(); })
      .def("isBraking", &P::isBraking)
      .def("getLawType", &P::getLawType);
}

void bindScene(py::module_ &m)
{
  using P = vpPaperScene;
  py::class_<P>(m, "PaperScene", "The paper's scenes (vpPaperScene): the poses of Tables I and II, in the base frame.")
      .def_static("tableI_bMo", &P::tableI_bMo)
      .def_static("tableI_bMc0", &P::tableI_bMc0)
      .def_static("tableI_bMcd", &P::tableI_bMcd)
      .def_static("tableII_bMo", &P::tableII_bMo)
      .def_static("tableII_bMc0", &P::tableII_bMc0)
      .def_static("tableII_bMcd", &P::tableII_bMcd)
      .def_static("pose", &P::pose, arg("x"), arg("y"), arg("z"), arg("tx_deg"), arg("ty_deg"), arg("tz_deg"),
                  "The pose (x, y, z) m, R = Rz Ry Rx of the angles (degrees).");
}
} // namespace

void bindServo(py::module_ &m)
{
  bindVispServo(m);
  bindSecondOrder(m);
  bindIntegrator(m);
  bindFirstOrder(m);
  bindPoseFilter(m);
  bindObserver(m);
  bindScene(m);
  bindPBVSVelocityController(m);
  // The C++ side of python/benchmark: n calls of the control law timed in C++, in the calling process.
  m.def(
      "_timeControlLaw",
      [](vpServoSecondOrder &task, const vpColVector &v, unsigned int n, bool by_value) {
        vpColVector a(6);
        const auto start = std::chrono::steady_clock::now();
        for (unsigned int i = 0; i < n; ++i) {
          if (by_value)
            a = task.computeControlLaw(v);
          else
            task.computeControlLaw(v, a);
        }
        const std::chrono::duration<double> d = std::chrono::steady_clock::now() - start;
        return d.count() / n;
      },
      arg("task"), arg("v"), arg("n"), arg("by_value") = true, py::call_guard<py::gil_scoped_release>(),
      "Seconds per call of task.computeControlLaw(v), timed in C++ over n calls (for python/benchmark).");
}
} // namespace sovs::python
