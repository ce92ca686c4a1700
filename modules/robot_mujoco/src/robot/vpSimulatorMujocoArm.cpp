// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpSimulatorMujocoArm.cpp
  \brief Simulated torque- or velocity-controlled arm stepped by MuJoCo.
*/
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <visp3/core/vpException.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpPoseVector.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRxyzVector.h>

#include <visp3/sovs/vpEigenViSP.h>

#include "vpMujocoArmPlant.h"
#include "vpMujocoErrorHandler.h"

namespace
{
using sovs::toVisp;

// A limit vector's values must be > 0.
void checkPositive(const char *where, const char *name, const char *unit, const vpColVector &x)
{
  for (unsigned int i = 0; i < x.size(); ++i) {
    if (x[i] <= 0.0) {
      throw vpException(vpException::badValue, "%s: %s[%u] = %g %s must be > 0", where, name, i, x[i], unit);
    }
  }
}

// Physics steps in a sampling time T > 0 of physics step dt: a whole number, to a relative 1e-9 (what the rounding of
// T = k dt leaves), from 1 to vpSimulatorMujocoArm::max_sampling_steps.
unsigned long long samplingSteps(const char *where, double T, double dt, unsigned long long max_steps)
{
  const double ratio = T / dt;
  if (!(ratio <= static_cast<double>(max_steps)))
    throw vpException(vpException::badValue,
                      "%s: the sampling time T = %g s is %g physics steps of dt = %g s, more than the %llu that one "
                      "setVelocity() may advance",
                      where, T, ratio, dt, max_steps);
  const double steps = std::round(ratio);
  if (steps < 1.0 || std::abs(ratio - steps) > 1e-9 * steps)
    throw vpException(
        vpException::badValue,
        "%s: the sampling time T = %g s is not a whole multiple of the physics step dt = %g s (%.9g steps)", where, T,
        dt, ratio);
  return static_cast<unsigned long long>(steps);
}
} // namespace

vpSimulatorMujocoArm::vpSimulatorMujocoArm(const std::string &mjcf_file, const std::string &camera_site,
                                           const std::string &effector_site)
    : vpRobotSimulator(), model(mjcf_file, camera_site), plant(), loop(model), n(model.nq()), mode(TORQUE_CONTROL)
{
  sovs_mujoco::installHandlers();
  plant.reset(new vpMujocoArmPlant(mjcf_file, model));
  loop.setTorqueLimits(plant->torqueLimits());
  loop.setVelocityLimits(plant->velocityLimits());
  tau_cmd = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));

  // vpRobot: no Cartesian saturation unless asked for, no sampling-time stepping unless asked for, the joint ranges.
  delta_t_ = 0.0;
  nDof = static_cast<int>(n);
  maxTranslationVelocity = std::numeric_limits<double>::infinity();
  maxRotationVelocity = std::numeric_limits<double>::infinity();
  verbose_ = false;
  if (!effector_site.empty()) {
    const mjModel *m = plant->mj_model();
    const int e = mj_name2id(m, mjOBJ_SITE, effector_site.c_str());
    const int c = model.getCameraSiteId();
    if (e < 0 || m->site_bodyid[e] != m->site_bodyid[c]) {
      const std::string what = e < 0 ? "does not exist" : "is not on the camera's body";
      throw vpException(vpException::badValue, "vpSimulatorMujocoArm: the effector site \"%s\" %s",
                        effector_site.c_str(), what.c_str());
    }
    auto sitePose = [&](int id) {
      const double *p = m->site_pos + 3 * id, *qt = m->site_quat + 4 * id;
      return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]),
                                 vpRotationMatrix(vpQuaternionVector(qt[1], qt[2], qt[3], qt[0])));
    };
    eMc = sitePose(e).inverse() * sitePose(c);
  }
  cVe_.buildFrom(eMc.inverse());
  eVc_.buildFrom(eMc);
  q_last_displacement = getJointPositions();
  fMc_last_displacement = get_fMc();
}

vpSimulatorMujocoArm::~vpSimulatorMujocoArm() = default;

double vpSimulatorMujocoArm::getTimeStep() const
{
  return plant->timeStep();
}

double vpSimulatorMujocoArm::getTime() const
{
  return plant->time();
}

const vpSimulatorMujocoArm::vpLimitStatus &vpSimulatorMujocoArm::getLimitStatus() const
{
  return plant->status();
}

const mjModel *vpSimulatorMujocoArm::getMjModel() const
{
  return plant->mj_model();
}

const mjData *vpSimulatorMujocoArm::getMjData() const
{
  return plant->mj_data();
}

void vpSimulatorMujocoArm::checkVector(const char *where, const char *name, const vpColVector &x,
                                       unsigned int size) const
{
  if (x.size() != size) {
    throw vpException(vpException::dimensionError, "vpSimulatorMujocoArm::%s: %s has size %u, expected %u", where, name,
                      x.size(), size);
  }
  for (unsigned int i = 0; i < size; ++i) {
    if (!std::isfinite(x[i])) {
      throw vpException(vpException::badValue, "vpSimulatorMujocoArm::%s: %s[%u] = %g is not finite", where, name, i,
                        x[i]);
    }
  }
}

void vpSimulatorMujocoArm::setTimeStep(double dt)
{
  if (!std::isfinite(dt) || dt <= 0.0) {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::setTimeStep: dt = %g s must be finite and > 0", dt);
  }
  const double kv = loop.getGain();
  if (kv * dt >= 1.0) {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setTimeStep: dt = %g s with the velocity-loop gain kv = %g 1/s gives "
                      "kv dt = %g >= 1, the discrete loop would oscillate",
                      dt, kv, kv * dt);
  }
  const unsigned long long steps =
      delta_t_ > 0.0 ? samplingSteps("vpSimulatorMujocoArm::setTimeStep", delta_t_, dt, max_sampling_steps) : 0;
  plant->setTimeStep(dt);
  sampling_steps = steps;
}

void vpSimulatorMujocoArm::setState(const vpColVector &q_, const vpColVector &dq_)
{
  checkVector("setState", "q", q_, n);
  checkVector("setState", "dq", dq_, n);
  const Eigen::VectorXd &q_min = plant->lowerLimits(), &q_max = plant->upperLimits();
  for (unsigned int i = 0; i < n; ++i) {
    if (q_[i] < q_min(i) || q_[i] > q_max(i)) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setState: q[%u] = %g rad is outside the range [%g, %g] of joint %u", i,
                        q_[i], q_min(i), q_max(i), i + 1);
    }
  }
  plant->setState(Eigen::Map<const Eigen::VectorXd>(q_.data, n), Eigen::Map<const Eigen::VectorXd>(dq_.data, n));
  mode = TORQUE_CONTROL;
  tau_cmd.setZero();
}

void vpSimulatorMujocoArm::setJointPositions(const vpColVector &q_)
{
  setState(q_, vpColVector(n, 0.0));
}

void vpSimulatorMujocoArm::setJointVelocities(const vpColVector &dq_)
{
  checkVector("setJointVelocities", "dq", dq_, n);
  plant->setVelocities(Eigen::Map<const Eigen::VectorXd>(dq_.data, n));
}

vpColVector vpSimulatorMujocoArm::getJointPositions() const
{
  return toVisp(plant->q());
}

vpColVector vpSimulatorMujocoArm::getJointVelocities() const
{
  return toVisp(plant->dq());
}

vpColVector vpSimulatorMujocoArm::getJointAccelerations() const
{
  return toVisp(plant->accelerations());
}

vpColVector vpSimulatorMujocoArm::getAppliedTorques() const
{
  return toVisp(plant->appliedTorques());
}

vpColVector vpSimulatorMujocoArm::getLimitTorques() const
{
  return toVisp(plant->limitTorques());
}

vpHomogeneousMatrix vpSimulatorMujocoArm::get_fMc() const
{
  return plant->sitePose(model.getCameraSiteId());
}

vpColVector vpSimulatorMujocoArm::getCameraVelocity()
{
  vpArmModel::Matrix6X cJc(6, n);
  model.computeCameraPose(plant->q(), &cJc);
  vpColVector v(6);
  Eigen::Map<vpArmModel::Vector6>(v.data) = cJc * plant->dq();
  return v;
}

void vpSimulatorMujocoArm::setTorque(const vpColVector &tau)
{
  checkVector("setTorque", "tau", tau, n);
  tau_cmd = Eigen::Map<const Eigen::VectorXd>(tau.data, n);
  mode = TORQUE_CONTROL;
  if (getRobotState() != vpRobot::STATE_FORCE_TORQUE_CONTROL) {
    vpRobot::setRobotState(vpRobot::STATE_FORCE_TORQUE_CONTROL);
  }
}

void vpSimulatorMujocoArm::setVelocity(const vpRobot::vpControlFrameType frame, const vpColVector &vel)
{
  if (frame == vpRobot::JOINT_STATE) {
    checkVector("setVelocity", "joint velocity", vel, n);
    loop.setJointVelocity(Eigen::Map<const Eigen::VectorXd>(vel.data, n));
    mode = JOINT_VELOCITY_CONTROL;
  } else if (frame == vpRobot::CAMERA_FRAME || frame == vpRobot::END_EFFECTOR_FRAME ||
             frame == vpRobot::REFERENCE_FRAME) {
    checkVector("setVelocity", "twist", vel, 6);
    vpColVector v_c = vel;
    if (frame == vpRobot::END_EFFECTOR_FRAME) {
      v_c = cVe_ * vel;
    } else if (frame == vpRobot::REFERENCE_FRAME) {
      // The camera twist expressed in the base frame, about the camera origin: rotate it into the camera frame.
      const vpRotationMatrix cRf = get_fMc().getRotationMatrix().inverse();
      v_c = vpVelocityTwistMatrix(vpTranslationVector(), cRf) * vel;
    }
    vpColVector v_max(6);
    for (unsigned int i = 0; i < 3; ++i) {
      v_max[i] = getMaxTranslationVelocity();
      v_max[i + 3] = getMaxRotationVelocity();
    }
    if (std::isfinite(getMaxTranslationVelocity()) || std::isfinite(getMaxRotationVelocity())) {
      v_c = vpRobot::saturateVelocities(v_c, v_max, verbose_);
    }
    loop.setCameraVelocity(Eigen::Map<const vpArmModel::Vector6>(v_c.data));
    mode = CAMERA_VELOCITY_CONTROL;
  } else {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setVelocity: frame %d not supported, use vpRobot::JOINT_STATE (%d), "
                      "CAMERA_FRAME (%d), END_EFFECTOR_FRAME (%d) or REFERENCE_FRAME (%d)",
                      static_cast<int>(frame), static_cast<int>(vpRobot::JOINT_STATE),
                      static_cast<int>(vpRobot::CAMERA_FRAME), static_cast<int>(vpRobot::END_EFFECTOR_FRAME),
                      static_cast<int>(vpRobot::REFERENCE_FRAME));
  }
  if (getRobotState() != vpRobot::STATE_VELOCITY_CONTROL) {
    vpRobot::setRobotState(vpRobot::STATE_VELOCITY_CONTROL);
  }
  setRobotFrame(frame);
  if (sampling_steps > 0) {
    step(static_cast<unsigned int>(sampling_steps));
  }
}

void vpSimulatorMujocoArm::getVelocity(const vpRobot::vpControlFrameType frame, vpColVector &vel)
{
  if (frame == vpRobot::JOINT_STATE) {
    vel = getJointVelocities();
    return;
  }
  const vpColVector v_c = getCameraVelocity();
  if (frame == vpRobot::CAMERA_FRAME) {
    vel = v_c;
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    vel = eVc_ * v_c;
  } else if (frame == vpRobot::REFERENCE_FRAME) {
    vel = vpVelocityTwistMatrix(vpTranslationVector(), get_fMc().getRotationMatrix()) * v_c;
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::getVelocity: frame %d not supported",
                      static_cast<int>(frame));
  }
}

vpColVector vpSimulatorMujocoArm::getVelocity(const vpRobot::vpControlFrameType frame)
{
  vpColVector vel;
  getVelocity(frame, vel);
  return vel;
}

vpColVector vpSimulatorMujocoArm::vectorFromPose(const vpHomogeneousMatrix &M) const
{
  const vpRxyzVector r(M.getRotationMatrix());
  vpColVector p(6);
  for (unsigned int i = 0; i < 3; ++i) {
    p[i] = M[i][3];
    p[i + 3] = r[i];
  }
  return p;
}

vpHomogeneousMatrix vpSimulatorMujocoArm::poseFromVector(const vpColVector &p) const
{
  checkVector("setPosition", "pose", p, 6);
  return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]), vpRotationMatrix(vpRxyzVector(p[3], p[4], p[5])));
}

void vpSimulatorMujocoArm::getPosition(const vpRobot::vpControlFrameType frame, vpColVector &position)
{
  if (frame == vpRobot::JOINT_STATE) {
    position = getJointPositions();
  } else if (frame == vpRobot::CAMERA_FRAME || frame == vpRobot::REFERENCE_FRAME) {
    position = vectorFromPose(get_fMc());
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    position = vectorFromPose(get_fMc() * eMc.inverse());
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::getPosition: frame %d not supported",
                      static_cast<int>(frame));
  }
}

void vpSimulatorMujocoArm::setPosition(const vpRobot::vpControlFrameType frame, const vpColVector &position)
{
  if (frame == vpRobot::JOINT_STATE) {
    setJointPositions(position);
  } else if (frame == vpRobot::CAMERA_FRAME || frame == vpRobot::REFERENCE_FRAME) {
    setCameraPose(poseFromVector(position), getJointPositions());
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    setCameraPose(poseFromVector(position) * eMc, getJointPositions());
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::setPosition: frame %d not supported",
                      static_cast<int>(frame));
  }
}

void vpSimulatorMujocoArm::getDisplacement(const vpRobot::vpControlFrameType frame, vpColVector &displacement)
{
  const vpColVector q_now = getJointPositions();
  const vpHomogeneousMatrix fMc_now = get_fMc();
  if (frame == vpRobot::JOINT_STATE) {
    displacement = q_now - q_last_displacement;
  } else if (frame == vpRobot::CAMERA_FRAME) {
    displacement = vpColVector(vpPoseVector(fMc_last_displacement.inverse() * fMc_now));
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    displacement = vpColVector(vpPoseVector(eMc * fMc_last_displacement.inverse() * fMc_now * eMc.inverse()));
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::getDisplacement: frame %d not supported",
                      static_cast<int>(frame));
  }
  q_last_displacement = q_now;
  fMc_last_displacement = fMc_now;
}

void vpSimulatorMujocoArm::get_eJe(vpMatrix &eJe_out)
{
  vpArmModel::Matrix6X cJc(6, n);
  model.computeCameraPose(plant->q(), &cJc);
  vpMatrix cJc_v(6, n);
  for (unsigned int r = 0; r < 6; ++r) {
    for (unsigned int c = 0; c < n; ++c) {
      cJc_v[r][c] = cJc(r, c);
    }
  }
  eJe_out = eVc_ * cJc_v;
}

void vpSimulatorMujocoArm::get_fJe(vpMatrix &fJe_out)
{
  vpMatrix eJe_v;
  get_eJe(eJe_v);
  const vpRotationMatrix fRe = (get_fMc() * eMc.inverse()).getRotationMatrix();
  fJe_out = vpVelocityTwistMatrix(vpTranslationVector(), fRe) * eJe_v;
}

void vpSimulatorMujocoArm::get_cVe(vpVelocityTwistMatrix &cVe_out) const
{
  cVe_out = cVe_;
}

void vpSimulatorMujocoArm::setSamplingTime(const double &T)
{
  const char *where = "vpSimulatorMujocoArm::setSamplingTime";
  if (!std::isfinite(T) || T < 0.0) {
    throw vpException(vpException::badValue, "%s: T = %g s must be finite and >= 0", where, T);
  }
  const unsigned long long steps = T > 0.0 ? samplingSteps(where, T, plant->timeStep(), max_sampling_steps) : 0;
  delta_t_ = T;
  sampling_steps = steps;
}

vpRobot::vpRobotStateType vpSimulatorMujocoArm::setRobotState(const vpRobot::vpRobotStateType state)
{
  const vpRobot::vpRobotStateType now = getRobotState();
  switch (state) {
  case vpRobot::STATE_STOP:
  case vpRobot::STATE_POSITION_CONTROL:
    // Both hold the arm where it is: the velocity loop with a zero joint velocity command.
    loop.setJointVelocity(Eigen::VectorXd::Zero(n));
    mode = JOINT_VELOCITY_CONTROL;
    break;
  case vpRobot::STATE_VELOCITY_CONTROL:
    if (now != vpRobot::STATE_VELOCITY_CONTROL) {
      // Entered from another state, the velocity loop holds the arm until the first setVelocity().
      loop.setJointVelocity(Eigen::VectorXd::Zero(n));
      mode = JOINT_VELOCITY_CONTROL;
    }
    break;
  case vpRobot::STATE_FORCE_TORQUE_CONTROL:
    if (now != vpRobot::STATE_FORCE_TORQUE_CONTROL) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setRobotState: STATE_FORCE_TORQUE_CONTROL (%d) is entered by "
                        "setTorque(), which gives the torque",
                        static_cast<int>(state));
    }
    break;
  default:
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setRobotState: state %d is not supported, use STATE_STOP (%d), "
                      "STATE_POSITION_CONTROL (%d), STATE_VELOCITY_CONTROL (%d), or setTorque()",
                      static_cast<int>(state), static_cast<int>(vpRobot::STATE_STOP),
                      static_cast<int>(vpRobot::STATE_POSITION_CONTROL),
                      static_cast<int>(vpRobot::STATE_VELOCITY_CONTROL));
  }
  return vpRobot::setRobotState(state);
}

void vpSimulatorMujocoArm::computeVelocityLoopTorque()
{
  vpLimitStatus &status = plant->status();
  loop.computeTorque(plant->q(), plant->dq(), tau_cmd);
  const Eigen::VectorXd &dq_d = loop.getDesiredVelocity(), &dq_max = loop.getVelocityLimits();
  for (unsigned int i = 0; i < n; ++i) {
    if (std::abs(dq_d(i)) / dq_max(i) > 1.0) {
      status.max_velocity_excess(i) = std::max(status.max_velocity_excess(i), std::abs(dq_d(i)) - dq_max(i));
    }
  }
  if (loop.getVelocityScale() < 1.0) {
    status.velocity_active = true;
  }
  if (loop.getTorqueScale() < 1.0) {
    status.torque_active = true;
  }
}

void vpSimulatorMujocoArm::step(unsigned int steps)
{
  for (unsigned int s = 0; s < steps; ++s) {
    vpLimitStatus &status = plant->status();
    status.torque_active = status.velocity_active = status.joint_limit_active = false;
    if (mode != TORQUE_CONTROL) {
      computeVelocityLoopTorque();
    }
    plant->step(tau_cmd);
  }
}

void vpSimulatorMujocoArm::setTorqueLimits(const vpColVector &tau_max_)
{
  checkVector("setTorqueLimits", "tau_max", tau_max_, n);
  checkPositive("vpSimulatorMujocoArm::setTorqueLimits", "tau_max", "N·m", tau_max_);
  loop.setTorqueLimits(Eigen::Map<const Eigen::VectorXd>(tau_max_.data, n));
  plant->setTorqueLimits(loop.getTorqueLimits());
}

void vpSimulatorMujocoArm::setVelocityLimits(const vpColVector &dq_max_)
{
  checkVector("setVelocityLimits", "dq_max", dq_max_, n);
  checkPositive("vpSimulatorMujocoArm::setVelocityLimits", "dq_max", "rad/s", dq_max_);
  loop.setVelocityLimits(Eigen::Map<const Eigen::VectorXd>(dq_max_.data, n));
  plant->setVelocityLimits(loop.getVelocityLimits());
}

vpColVector vpSimulatorMujocoArm::getTorqueLimits() const
{
  return toVisp(plant->torqueLimits());
}

vpColVector vpSimulatorMujocoArm::getVelocityLimits() const
{
  return toVisp(plant->velocityLimits());
}

void vpSimulatorMujocoArm::setVelocityLoopGain(double kv_)
{
  if (!std::isfinite(kv_) || kv_ <= 0.0 || kv_ * plant->timeStep() >= 1.0) {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setVelocityLoopGain: kv = %g 1/s must be > 0 with kv dt < 1 (dt = %g s)",
                      kv_, plant->timeStep());
  }
  loop.setGain(kv_);
}

void vpSimulatorMujocoArm::setCameraVelocityDamping(double lambda)
{
  if (!std::isfinite(lambda) || lambda < 0.0) {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setCameraVelocityDamping: lambda = %g must be finite and >= 0", lambda);
  }
  loop.setCameraVelocityDamping(lambda);
}

void vpSimulatorMujocoArm::setFrictionMode(vpFrictionMode friction_mode_)
{
  plant->setFrictionMode(friction_mode_);
}

void vpSimulatorMujocoArm::setFriction(const vpColVector &Fv_, const vpColVector &Fc_)
{
  checkVector("setFriction", "Fv", Fv_, n);
  checkVector("setFriction", "Fc", Fc_, n);
  for (unsigned int i = 0; i < n; ++i) {
    if (Fv_[i] < 0.0 || Fc_[i] < 0.0) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setFriction: joint %u: Fv = %g N·m·s/rad, Fc = %g N·m must be >= 0", i,
                        Fv_[i], Fc_[i]);
    }
  }
  const Eigen::VectorXd Fv = Eigen::Map<const Eigen::VectorXd>(Fv_.data, n);
  const Eigen::VectorXd Fc = Eigen::Map<const Eigen::VectorXd>(Fc_.data, n);
  // The internal velocity loop compensates the plant's real friction, as a tuned robot controller would.
  model.setFriction(Fv, Fc);
  plant->setFriction(Fv, Fc);
}

void vpSimulatorMujocoArm::resetLimitStatus()
{
  plant->resetStatus();
}

vpColVector vpSimulatorMujocoArm::setCameraPose(const vpHomogeneousMatrix &fMc, const vpColVector &q_guess,
                                                const vpMujocoArmModel::IkParameters &params)
{
  const vpColVector q_sol = model.inverseKinematics(fMc, q_guess, params);
  setJointPositions(q_sol);
  return q_sol;
}
